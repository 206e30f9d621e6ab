#pragma once

#include "render/aov.h"

#include <string>
#include <vector>

/// `snell render --aov NAME[=FILE]`: which AOV images to compute and where they go.
namespace snell::app {

/// One AOV image set to write: the float image (EXR) and its false-colour picture (PNG).
struct AovOutput {
    std::string name;        ///< "footprint"
    std::string floatPath;   ///< linear float values, OpenEXR
    std::string colourPath;  ///< false colour, log scale, PNG
};

/// The AOV names `--aov` accepts, for help texts and diagnostics.
const std::vector<std::string>& AovNames();

/// Parses the `--aov` values (each `NAME` or `NAME=FILE`; a comma separates several). Without
/// FILE the images go beside `imagePath` as <stem>.<name>.exr and <stem>.<name>.png; with FILE
/// (its .exr or .png extension dropped) as FILE.exr and FILE.png. Throws CLI::ValidationError
/// for an unknown name, an empty FILE or an AOV given twice.
std::vector<AovOutput> ParseAovOutputs(const std::vector<std::string>& values,
                                       const std::string& imagePath, render::AovSet* set);

/// Writes the AOV images of a render (temporary file, then rename, like the image). Returns
/// false with `error` at the first failure; `notes` gets a line per image set written.
bool WriteAovOutputs(const std::vector<AovOutput>& outputs, const render::AovImages& images,
                     std::string* error, std::vector<std::string>* notes);

}  // namespace snell::app
