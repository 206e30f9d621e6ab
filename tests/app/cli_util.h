#pragma once

// Helpers of the end-to-end tests: run the built `snell` binary in a fresh folder, read what it
// wrote.

#include "render/render_driver.h"

#include <gtest/gtest.h>

#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#ifndef SNELL_BINARY
#error "SNELL_BINARY must name the snell executable"
#endif
#ifndef SNELL_TEST_DATA
#error "SNELL_TEST_DATA must name tests/app/data"
#endif

namespace snell::app::testing_cli {

namespace fs = std::filesystem;

struct Outcome {
    int exitCode = -1;
    bool signalled = false;
    std::string out;
    std::string err;
};

inline std::string Slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

/// Starts snell with `args` in folder `cwd`, stdout and stderr to files; returns its pid.
inline pid_t Start(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& out,
            const fs::path& err) {
    pid_t pid = fork();
    if (pid == 0) {
        if (chdir(cwd.c_str()) != 0) _exit(127);
        int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (o < 0 || e < 0) _exit(127);
        dup2(o, 1);
        dup2(e, 2);
        std::vector<char*> argv;
        std::string binary = SNELL_BINARY;
        argv.push_back(binary.data());
        std::vector<std::string> copy = args;
        for (std::string& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv(binary.c_str(), argv.data());
        _exit(127);
    }
    return pid;
}

inline Outcome Wait(pid_t pid, const fs::path& out, const fs::path& err) {
    Outcome r;
    int status = 0;
    waitpid(pid, &status, 0);
    r.signalled = WIFSIGNALED(status);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = Slurp(out);
    r.err = Slurp(err);
    return r;
}

/// User + system CPU time of a running process, from /proc/PID/stat (0 if unreadable).
inline double CpuSeconds(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    std::size_t close = text.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) return 0.0;
    std::istringstream fields(text.substr(close + 2));
    std::string field;
    double ticks = 0.0;
    for (int i = 3; i <= 15 && fields >> field; ++i)
        if (i == 14 || i == 15) ticks += std::stod(field);  // utime, stime
    return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

class Cli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("snell-cli-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }

    Outcome Run(const std::vector<std::string>& args) {
        pid_t pid = Start(args, dir, dir / "stdout", dir / "stderr");
        return Wait(pid, dir / "stdout", dir / "stderr");
    }
    static std::string Data(const std::string& name) {
        return (fs::path(SNELL_TEST_DATA) / name).string();
    }
    std::string At(const std::string& name) const { return (dir / name).string(); }

    fs::path dir;
};

inline render::Image Load(const std::string& path) {
    render::Image image;
    std::string error;
    EXPECT_TRUE(render::ReadImage(path, image, &error)) << error;
    return image;
}

}  // namespace snell::app::testing_cli
