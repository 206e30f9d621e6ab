#pragma once

#include <string>

namespace CLI {
class App;
}

/// Subcommands of the `snell` binary. Each command file registers its subcommand on the CLI11
/// app and sets `exitCode` from its callback; main() parses and returns it.
namespace snell::app {

/// Exit codes shared by every command (architecture.md).
enum ExitCode : int { kOk = 0, kSceneError = 1, kUsageError = 2, kInterrupted = 130 };

struct CommandState {
    int exitCode = kOk;
};

/// `snell check`, `snell dump-ast`, `snell dump-scene`.
void RegisterCheckCommands(CLI::App& app, CommandState& state);
/// `snell render` (the render driver).
void RegisterRenderCommand(CLI::App& app, CommandState& state);
/// `snell compare` (snell against POV-Ray 3.7) and `snell export-pov`.
void RegisterCompareCommands(CLI::App& app, CommandState& state);
/// `snell converge` (error against run time of the sampling and texture-filter settings).
void RegisterConvergeCommand(CLI::App& app, CommandState& state);

}  // namespace snell::app
