#include "interp_test_util.h"

#include <atomic>
#include <fstream>
#include <random>
#include <unistd.h>

namespace snell::interp::testing {

Eval::Eval(std::string_view text, Options options) {
    options.debugOut = &debug;
    support::FileId file = sources.AddBuffer("test.pov", std::string(text));
    scene = Evaluate(sources, file, diags, options);
}

Eval::Eval(const OnDisk& file, Options options) {
    options.debugOut = &debug;
    std::string error;
    support::FileId id = sources.Load(file.path.string(), {}, &error);
    if (id) scene = Evaluate(sources, id, diags, options);
}

std::string Eval::Messages() const {
    std::string out;
    for (const support::Diagnostic& d : diags.All()) out += diags.Format(d);
    return out;
}

std::string Eval::Headlines() const {
    std::string out;
    for (const support::Diagnostic& d : diags.All()) {
        std::string text = diags.Format(d);
        out += text.substr(0, text.find('\n') + 1);
    }
    return out;
}

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    path = std::filesystem::temp_directory_path() /
           ("snell-interp-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
}

std::filesystem::path TempDir::Write(const std::string& name, const std::string& text) const {
    std::filesystem::path p = path / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

std::string Print(std::string_view text) {
    Eval e("#debug " + std::string(text) + "\n");
    if (!e.Ok()) return "ERROR: " + e.Headlines();
    return e.Debug();
}

std::string Num(std::string_view expr) { return Print("str(" + std::string(expr) + ", 0, 6)"); }

std::string Vec(std::string_view expr, int n) {
    return Print("vstr(" + std::to_string(n) + ", " + std::string(expr) + ", \", \", 0, 3)");
}

}  // namespace snell::interp::testing
