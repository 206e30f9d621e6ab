#pragma once

#include <string>
#include <vector>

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
/// `snell merge` (pieces of `render --tile K/N` into images).
void RegisterMergeCommand(CLI::App& app, CommandState& state);
/// `snell farm slurm` (batch scripts rendering pieces on a cluster, then merging them).
void RegisterFarmCommand(CLI::App& app, CommandState& state);
/// `snell compare` (snell against POV-Ray 3.7) and `snell export-pov`.
void RegisterCompareCommands(CLI::App& app, CommandState& state);
/// `snell converge` (error against run time of the sampling and texture-filter settings).
void RegisterConvergeCommand(CLI::App& app, CommandState& state);

/// `snell help [TOPIC]` (a command's help or a scene keyword's doc) and `snell --version`.
void RegisterHelpCommand(CLI::App& app, CommandState& state);
/// "snell 0.1.0 (...)": what --version prints.
std::string VersionText();
/// A friendly message for a command line CLI11 would reject with a bare error (e.g. `render
/// -h` without a value: -h is the height); empty when there is nothing to explain.
std::string ExplainUsageMistake(const std::vector<std::string>& args);

}  // namespace snell::app
