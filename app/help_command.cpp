// `snell help [TOPIC]`, `snell --version` and the explanations of common command-line
// mistakes that CLI11 alone would answer with a bare error.

#include "app/commands.h"
#include "app/scene_input.h"
#include "interpreter/registry.h"
#include "support/spelling.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#ifndef SNELL_VERSION
#define SNELL_VERSION "unknown"
#endif

namespace snell::app {

std::string VersionText() {
    return std::string("snell ") + SNELL_VERSION +
           " (POV-Ray 3.7 scene language, Whitted ray tracer)\nstdlib: " + StdlibPath();
}

namespace {

/// Prints the help of `topic`: a subcommand's --help text, or a scene-language keyword's
/// rows from the interpreter's registry. Returns the exit code.
int PrintHelp(const CLI::App& app, const std::string& topic) {
    if (topic.empty()) {
        // App::help() would show the selected subcommand's (help's own) text.
        std::cout << app.get_formatter()->make_help(&app, "snell", CLI::AppFormatMode::Normal)
                  << "\nsnell help COMMAND   help of a command (also COMMAND --help)\n"
                  << "snell help KEYWORD   a scene-language keyword (sphere, fresnel, "
                     "max_trace_level...)\n";
        return kOk;
    }
    for (const CLI::App* sub : app.get_subcommands({}))
        if (sub->get_name() == topic && topic != "help") {
            std::cout << sub->help();
            return kOk;
        }
    std::string text = interp::KeywordHelp(topic);
    if (!text.empty()) {
        std::cout << text;
        return kOk;
    }
    std::vector<std::string_view> candidates;
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    for (const std::string& n : names) candidates.push_back(n);
    for (const interp::KeywordInfo& k : interp::Registry::Get().All()) candidates.push_back(k.name);
    std::string close = support::ClosestMatch(topic, candidates);
    std::cerr << "snell: error: no command or scene keyword '" << topic << "'"
              << (close.empty() ? std::string() : "; did you mean '" + close + "'?") << "\n";
    return kUsageError;
}

}  // namespace

void RegisterHelpCommand(CLI::App& app, CommandState& state) {
    app.set_version_flag("--version", VersionText());
    auto topic = std::make_shared<std::string>();
    CLI::App* help = app.add_subcommand(
        "help", "Help on a command (snell help render) or a scene-language keyword (snell help "
                "fresnel); without a topic, the list of commands");
    help->add_option("topic", *topic, "A command or a scene keyword");
    help->callback([&app, &state, topic] { state.exitCode = PrintHelp(app, *topic); });
}

std::string ExplainUsageMistake(const std::vector<std::string>& args) {
    if (args.empty() || args[0] != "render") return {};
    // -h is the image height (POV-Ray's +H), so CLI11 would only say a value is missing.
    for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i] != "-h") continue;
        bool valueFollows = i + 1 < args.size() && !args[i + 1].empty() &&
                            (args[i + 1][0] != '-' || args[i + 1].size() == 1);
        if (!valueFollows) return "-h is the height; help is --help";
    }
    return {};
}

}  // namespace snell::app
