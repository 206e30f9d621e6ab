// Placeholder registration until the render driver lands: the commands exist and fail clearly.
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/commands.h"

namespace snell::app {

void RegisterRenderCommand(CLI::App& app, CommandState& state) {
    CLI::App* render = app.add_subcommand("render", "Render a scene (not built yet)");
    render->allow_extras();
    render->callback([&state] {
        std::cerr << "snell: error: rendering is not available in this build\n";
        state.exitCode = kSceneError;
    });
}

void RegisterCompareCommands(CLI::App&, CommandState&) {}

}  // namespace snell::app
