// Moved out of app/compare_command.cpp so that `snell converge` runs POV-Ray the same way.

#include "app/os_util.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace snell::app {

namespace fs = std::filesystem;

bool ParseNumber(const std::string& text, double* value) {
    try {
        std::size_t used = 0;
        *value = std::stod(text, &used);
        return used == text.size();
    } catch (const std::exception&) {
        return false;
    }
}

bool ParseInt(const std::string& text, int* value) {
    try {
        std::size_t used = 0;
        *value = std::stoi(text, &used);
        return used == text.size();
    } catch (const std::exception&) {
        return false;
    }
}

bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error) {
    std::string temp = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.close();
        if (!out) {
            *error = "cannot write '" + path + "'";
            std::remove(temp.c_str());
            return false;
        }
    }
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) {
        *error = "cannot write '" + path + "': " + ec.message();
        std::remove(temp.c_str());
        return false;
    }
    return true;
}

std::string FindOnPath(const std::string& name) {
    if (name.find('/') != std::string::npos) return name;
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/local/bin:/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty()) dir = ".";
        std::string candidate = dir + "/" + name;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return {};
}

int RunProcess(const std::vector<std::string>& argv, const std::string& cwd,
               const std::string& logPath) {
    int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0) return -1;
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = ::fork();
    if (pid < 0) {
        ::close(log);
        return -1;
    }
    if (pid == 0) {
        // Only async-signal-safe calls between fork and exec.
        if (::chdir(cwd.c_str()) != 0) ::_exit(127);
        ::dup2(log, 1);
        ::dup2(log, 2);
        int devnull = ::open("/dev/null", O_RDONLY);
        if (devnull >= 0) ::dup2(devnull, 0);
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    ::close(log);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) return -1;
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string LastLines(const std::string& path, std::size_t count) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    std::string out;
    std::size_t start = lines.size() > count ? lines.size() - count : 0;
    for (std::size_t i = start; i < lines.size(); ++i) out += "  | " + lines[i] + "\n";
    return out;
}

}  // namespace snell::app
