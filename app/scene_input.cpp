#include "app/scene_input.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#ifndef SNELL_STDLIB_DIR
#define SNELL_STDLIB_DIR ""
#endif

namespace snell::app {

void SceneInput::AddOptions(CLI::App& command) {
    command.add_option("file", file, "Scene file (.scene or .pov)")->required();
    command.add_option("-L,--library-path", libraryPaths,
                       "Directory searched by #include (after the scene's own folder)");
    command.add_option("--declare", declares, "Declare NAME=VALUE before the scene is read")
        ->type_name("NAME=VALUE");
    command.add_option("--clock", clock, "Value of the built-in `clock`");
    command.add_option("--max-steps", budget.steps, "Evaluation step budget")
        ->capture_default_str();
    command.add_option("--max-depth", budget.macroDepth, "Macro recursion depth budget")
        ->capture_default_str();
    command.add_option("--max-objects", budget.objects, "Object count budget")
        ->capture_default_str();
    command.add_option("--max-memory", budget.memoryBytes, "Memory budget in bytes")
        ->capture_default_str();
    command.add_option("--error-limit", errorLimit, "Stop after this many errors")
        ->capture_default_str();
    command.add_flag("-q,--quiet", quiet, "Do not print warnings");
}

std::string StdlibPath() {
    if (const char* env = std::getenv("SNELL_STDLIB"); env && *env) return env;
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        fs::path installed = exe.parent_path().parent_path() / "share" / "snell" / "stdlib";
        if (fs::is_directory(installed, ec)) return installed.string();
    }
    return SNELL_STDLIB_DIR;
}

std::vector<std::string> SceneInput::PovrayArgs() const {
    std::vector<std::string> args;
    std::error_code ec;
    args.push_back(
        "+L" + std::filesystem::absolute(std::filesystem::path(file), ec).parent_path().string());
    for (const std::string& dir : libraryPaths)
        args.push_back("+L" + std::filesystem::absolute(dir, ec).string());
    if (clock != 0) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "+K%.17g", clock);
        args.push_back(buf);
    }
    return args;
}

interp::Options SceneInput::InterpreterOptions() const {
    interp::Options options;
    options.libraryPaths = libraryPaths;
    options.stdlibPath = StdlibPath();
    for (const std::string& d : declares) {
        auto eq = d.find('=');
        if (eq == std::string::npos)
            options.declares.emplace_back(d, "1");
        else
            options.declares.emplace_back(d.substr(0, eq), d.substr(eq + 1));
    }
    options.clock = clock;
    options.budget = budget;
    options.debugOut = &std::cout;
    return options;
}

namespace {

std::optional<scene::Scene> Load(const SceneInput& input, const interp::Options& options,
                                 support::SourceManager& sources, support::Diagnostics& diags) {
    diags.SetErrorLimit(static_cast<std::size_t>(std::max(1, input.errorLimit)));
    diags.SetWarningsSuppressed(input.quiet);
    std::string error;
    support::FileId file = sources.Load(input.file, {}, &error);
    if (file == 0) {
        diags.Error({}, error);
        return std::nullopt;
    }
    return interp::Evaluate(sources, file, diags, options);
}

}  // namespace

std::optional<scene::Scene> LoadScene(const SceneInput& input, support::SourceManager& sources,
                                      support::Diagnostics& diags) {
    return Load(input, input.InterpreterOptions(), sources, diags);
}

std::optional<scene::Scene> LoadSceneAtSize(const SceneInput& input, int width, int height,
                                            support::SourceManager& sources,
                                            support::Diagnostics& diags) {
    interp::Options options = input.InterpreterOptions();
    options.imageWidth = width;
    options.imageHeight = height;
    return Load(input, options, sources, diags);
}

}  // namespace snell::app
