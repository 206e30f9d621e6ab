#pragma once

#include <string>
#include <vector>

namespace snell::app {

/// Translates a POV-Ray style command line (`snell scene.pov +W640 +H480 +A0.3 +Oout.png -D`,
/// `Declare=N=V`, `+Lpath`, `Key=Value`, `.ini` files) into snell's own `render` arguments.
/// Arguments that are not POV-Ray style pass through unchanged. Returns false with `error` set
/// for a malformed switch or an unreadable .ini file. `notes` collects ignored switches.
bool TranslatePovArguments(const std::vector<std::string>& in, std::vector<std::string>& out,
                           std::string& error, std::vector<std::string>& notes);

/// True if the command line should be read POV-Ray style: the first argument is not one of
/// snell's subcommands and not an option of the bare `snell` command.
bool LooksLikePovCommandLine(const std::vector<std::string>& args,
                             const std::vector<std::string>& subcommands);

}  // namespace snell::app
