#pragma once

#include <string>
#include <vector>

/// Operating-system helpers the commands share: finding and running external programs (POV-Ray
/// for `snell compare` and `snell converge`) and writing output files atomically.
namespace snell::app {

/// `name` if it contains a '/', else the first executable `name` on $PATH; empty if none.
std::string FindOnPath(const std::string& name);

/// Runs `argv` in `cwd` with stdout and stderr written to `logPath`. Returns the exit status,
/// or -1 if the program could not be started (127 from the child means exec failed).
int RunProcess(const std::vector<std::string>& argv, const std::string& cwd,
               const std::string& logPath);

/// The last `count` lines of a text file, each indented with "  | " (for quoting logs).
std::string LastLines(const std::string& path, std::size_t count);

/// Writes `text` to a temporary name next to `path`, then renames it over `path`, so a failed
/// write never leaves a truncated file. False + `error` on failure.
bool WriteFileAtomically(const std::string& path, const std::string& text, std::string* error);

}  // namespace snell::app
