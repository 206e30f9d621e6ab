#pragma once

#include <filesystem>
#include <string>
#include <vector>

/// Helpers for tests that run POV-Ray 3.7 itself.
namespace snell::app {

/// The POV-Ray executable: $SNELL_POVRAY, else the one CMake found, else `povray` on PATH.
/// Empty if none exists.
std::string PovrayExecutable();

/// A fresh folder for one test's files, under the build tree (kept after the test so a failure
/// can be inspected).
std::filesystem::path TestOutputDir(const std::string& name);

/// Renders `pov` to an 8-bit binary PPM (sRGB-encoded) without anti-aliasing, one thread.
/// False with POV-Ray's log in `log` if POV-Ray failed. PPM keeps these tests free of any image
/// library: they only ask where bright pixels are.
bool RunPovray(const std::string& povray, const std::string& pov, const std::string& ppm,
               int width, int height, std::string* log);

/// Reads a binary PPM (P6, maxval 255) of the given size: r, g, b bytes, row-major, top first.
bool ReadPpm(const std::string& path, int width, int height, std::vector<unsigned char>& rgb);

}  // namespace snell::app
