// Placeholder until `snell compare` / `snell export-pov` land in app/compare_command.cpp:
// render_sources.cmake compiles this file only while that one does not exist.
#include "app/commands.h"

namespace snell::app {

void RegisterCompareCommands(CLI::App&, CommandState&) {}

}  // namespace snell::app
