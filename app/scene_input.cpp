#include "app/scene_input.h"

#include "render/geometry_query.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string_view>

#ifndef SNELL_STDLIB_DIR
#define SNELL_STDLIB_DIR ""
#endif

namespace snell::app {

void SceneInput::AddOptions(CLI::App& command) {
    command.add_option("file", file, "Scene file (.scene or .pov)")->required();
    // One directory per -L (repeat it for more), so `render -L DIR scene.pov` keeps the scene.
    command
        .add_option("-L,--library-path", libraryPaths,
                    "Directory searched by #include after the scene's own folder (repeatable)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    command.add_option("--declare", declares, "Declare NAME=VALUE before the scene is read")
        ->type_name("NAME=VALUE");
    command
        .add_option("--clock", animation.clock,
                    "Value of the built-in `clock` (POV-Ray's +K; sets clock_on)")
        ->each([this](const std::string&) { animation.clockOn = true; });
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
    command.add_flag("--pov-strict", povStrict,
                     "Warn where snell accepts what POV-Ray 3.7 rejects (compare always does)");
    command
        .add_option("--allow-write", allowWrite,
                    "Folder #fopen may write into besides the current and the scene's (repeatable)")
        ->expected(1)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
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

std::vector<std::string> IncludePathsFromEnvironment() {
    std::vector<std::string> dirs;
    for (const char* name : {"SNELL_INCLUDE", "POVRAY_INCLUDE"}) {
        const char* value = std::getenv(name);
        if (!value) continue;
        std::string_view rest(value);
        while (!rest.empty()) {
            std::size_t colon = rest.find(':');
            std::string_view dir = rest.substr(0, colon);
            if (!dir.empty()) dirs.emplace_back(dir);
            if (colon == std::string_view::npos) break;
            rest.remove_prefix(colon + 1);
        }
    }
    return dirs;
}

std::vector<std::string> SceneInput::LibraryPaths() const {
    std::vector<std::string> dirs = libraryPaths;
    for (std::string& dir : IncludePathsFromEnvironment()) dirs.push_back(std::move(dir));
    return dirs;
}

std::vector<std::string> SceneInput::PovrayArgs() const {
    std::vector<std::string> args;
    std::error_code ec;
    args.push_back(
        "+L" + std::filesystem::absolute(std::filesystem::path(file), ec).parent_path().string());
    for (const std::string& dir : LibraryPaths())
        args.push_back("+L" + std::filesystem::absolute(dir, ec).string());
    if (animation.clockOn) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "+K%.17g", animation.clock);
        args.push_back(buf);
    }
    return args;
}

interp::Options SceneInput::InterpreterOptions() const {
    interp::Options options;
    options.libraryPaths = LibraryPaths();
    options.stdlibPath = StdlibPath();
    for (const std::string& d : declares) {
        auto eq = d.find('=');
        if (eq == std::string::npos)
            options.declares.emplace_back(d, "1");
        else
            options.declares.emplace_back(d.substr(0, eq), d.substr(eq + 1));
    }
    options.animation = animation;
    options.budget = budget;
    options.allowWrite = allowWrite;
    options.povStrict = povStrict;
    options.debugOut = &std::cout;
    options.geometry = &render::RenderGeometryQuery();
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
