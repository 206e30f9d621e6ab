#pragma once

#include <string>
#include <vector>

namespace snell::app {

/// Translates a POV-Ray style command line (`snell scene.pov +W640 +H480 +A0.3 +Oout.png -D`,
/// `Declare=N=V`, `+Lpath`, `Key=Value`, `.ini` files) into snell's own `render` arguments.
/// Arguments that are not POV-Ray style pass through unchanged. Returns false with `error` set
/// for a malformed switch, an unreadable .ini file or a missing [Section]. `notes` collects
/// messages that begin with their place and severity ("x.ini:3: warning: unknown POV-Ray
/// option 'Foo'", "note: ignored POV-Ray option '-D'"). Options are read left to right, .ini
/// files where they stand, and a later value wins, as in POV-Ray.
bool TranslatePovArguments(const std::vector<std::string>& in, std::vector<std::string>& out,
                           std::string& error, std::vector<std::string>& notes);

/// `snell render --ini FILE.ini[Section] ...`: replaces each --ini with the translation of the
/// file (as TranslatePovArguments reads it), where it stands. Other commands pass unchanged.
bool ExpandIniOptions(std::vector<std::string>& args, std::string& error,
                      std::vector<std::string>& notes);

/// True if the command line should be read POV-Ray style: the first argument is not one of
/// snell's subcommands and not an option of the bare `snell` command.
bool LooksLikePovCommandLine(const std::vector<std::string>& args,
                             const std::vector<std::string>& subcommands);

}  // namespace snell::app
