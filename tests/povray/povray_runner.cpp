#include "povray_runner.h"

#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#ifndef SNELL_TEST_POVRAY
#define SNELL_TEST_POVRAY ""
#endif
#ifndef SNELL_TEST_OUTPUT_DIR
#define SNELL_TEST_OUTPUT_DIR "."
#endif

namespace snell::app {

namespace fs = std::filesystem;

std::string PovrayExecutable() {
    if (const char* env = std::getenv("SNELL_POVRAY"); env && *env) return env;
    if (*SNELL_TEST_POVRAY && ::access(SNELL_TEST_POVRAY, X_OK) == 0) return SNELL_TEST_POVRAY;
    std::stringstream dirs(std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        std::string candidate = dir + "/povray";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return {};
}

fs::path TestOutputDir(const std::string& name) {
    fs::path dir = fs::path(SNELL_TEST_OUTPUT_DIR) / name;
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir, ec);
    return dir;
}

namespace {
std::string Quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
}  // namespace

bool RunPovray(const std::string& povray, const std::string& pov, const std::string& ppm,
               int width, int height, std::string* log) {
    std::string logPath = ppm + ".log";
    std::string command = Quote(povray) + " " + Quote("+I" + pov) + " " + Quote("+O" + ppm) +
                          " +FP +W" + std::to_string(width) + " +H" + std::to_string(height) +
                          " -D -V -GD -GR -GS -A +WT1 >" + Quote(logPath) + " 2>&1 </dev/null";
    int status = std::system(command.c_str());
    std::ifstream in(logPath);
    std::stringstream text;
    text << in.rdbuf();
    *log = command + "\n" + text.str();
    return status == 0 && fs::exists(ppm);
}

namespace {
/// The next header token of a PPM, skipping whitespace and '#' comments (POV-Ray writes one).
std::string PpmToken(std::istream& in) {
    std::string token;
    int c;
    while ((c = in.get()) != EOF) {
        if (c == '#' && token.empty()) {
            while ((c = in.get()) != EOF && c != '\n') {
            }
            continue;
        }
        if (std::isspace(c)) {
            if (!token.empty()) break;  // the one whitespace byte after maxval is consumed here
            continue;
        }
        token += static_cast<char>(c);
    }
    return token;
}
}  // namespace

bool ReadPpm(const std::string& path, int width, int height, std::vector<unsigned char>& rgb) {
    std::ifstream in(path, std::ios::binary);
    if (PpmToken(in) != "P6") return false;
    if (PpmToken(in) != std::to_string(width) || PpmToken(in) != std::to_string(height) ||
        PpmToken(in) != "255")
        return false;
    rgb.resize(static_cast<std::size_t>(width) * height * 3);
    in.read(reinterpret_cast<char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
    return static_cast<std::size_t>(in.gcount()) == rgb.size();
}

}  // namespace snell::app
