#pragma once

#include <chrono>
#include <string>
#include <vector>

/// Operating-system helpers the commands share: finding and running external programs (POV-Ray
/// for `snell compare` and `snell converge`), writing output files atomically, timing stages.
namespace snell::app {

/// The clock the commands time their stages with (steady: a clock change cannot skew it).
using Clock = std::chrono::steady_clock;

/// Seconds from `start` until now.
inline double SecondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The whole of `text` as a number (no trailing characters). False if it is not one.
bool ParseNumber(const std::string& text, double* value);
/// The whole of `text` as an int. False if it is not one.
bool ParseInt(const std::string& text, int* value);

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
