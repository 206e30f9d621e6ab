// The `snell` binary: subcommands, plus POV-Ray style command lines routed to `render`.

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/pov_args.h"
#include "app/trace_pixel_command.h"

int main(int argc, char** argv) {
    using namespace snell::app;
    std::vector<std::string> args(argv + 1, argv + argc);

    CLI::App app{"snell: a POV-Ray 3.7 style scene interpreter and Whitted ray tracer.\n"
                 "A POV-Ray command line (snell scene.pov +W640 +H480 +A0.3) renders."};
    app.require_subcommand(1);
    app.footer(
        "#include looks in the scene's folder, then each -L DIR, then the folders of\n"
        "$SNELL_INCLUDE and $POVRAY_INCLUDE (colon-separated), then snell's stdlib.\n"
        "For POV-Ray's own include files (Debian povray-includes):\n"
        "  export SNELL_INCLUDE=/usr/share/povray-3.7/include   (or -L that folder)");
    // Usage errors read like every other snell error.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return std::string("snell: error: ") + e.what() + "\nRun with --help for more information.\n";
    });
    CommandState state;
    RegisterCheckCommands(app, state);
    RegisterRenderCommand(app, state);
    RegisterMergeCommand(app, state);
    RegisterFarmCommand(app, state);
    RegisterCompareCommands(app, state);
    RegisterConvergeCommand(app, state);
    RegisterTracePixelCommand(app);
    RegisterHelpCommand(app, state);

    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    {
        std::string error;
        std::vector<std::string> notes;
        bool ok = true;
        if (LooksLikePovCommandLine(args, names)) {
            std::vector<std::string> translated{"render"};
            ok = TranslatePovArguments(args, translated, error, notes);
            args = std::move(translated);
        }
        ok = ok && ExpandIniOptions(args, error, notes);
        for (const std::string& n : notes) std::cerr << "snell: " << n << "\n";
        if (!ok) {
            std::cerr << "snell: error: " << error << "\n";
            return kUsageError;
        }
    }

    if (std::string error; !TranslateTracePixel(args, &error)) {
        std::cerr << "snell: error: " << error << "\n";
        return kUsageError;
    }
    if (std::string why = ExplainUsageMistake(args); !why.empty()) {
        std::cerr << "snell " << args[0] << ": " << why << "\n";
        return kUsageError;
    }

    std::reverse(args.begin(), args.end());  // CLI11 takes its argument vector reversed
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        int code = app.exit(e);
        return code == 0 ? kOk : kUsageError;
    }
    return state.exitCode;
}
