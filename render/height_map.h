#pragma once

#include "scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace snell::render {

/// The heights of a height_field as POV-Ray 3.7 reads them, 0..65535 per grid point, row by
/// row from z = 0 (an image's bottom row; its top row lies at z = 1):
///   8-bit grey (PNG, PGM, TGA)   value * 257
///   16-bit grey (PNG, PGM)       value
///   palette (PNG, TGA)           index * 256
///   8-bit colour (PNG, PPM, TGA) red * 256 + green (POV-Ray's 16-bit storage convention)
///   16-bit colour (PNG, PPM)     the luminance of the colour
///   function W, H { f }          f(i / (W - 1), j / (H - 1), 0) for image row j (the top
///                                row first), times 65535, wrapped to 16 bits as POV-Ray's
///                                conversion does (1.5 and -0.5 both give half height)
/// All of these were measured with POV-Ray's trace() on small images.
struct HeightGrid {
    int width = 0, depth = 0;
    std::vector<std::uint16_t> values;
};

/// Reads the image or samples the function of `hf`. False with a message in *error.
bool LoadHeightGrid(const scene::HeightField& hf, HeightGrid* grid, std::string* error);

}  // namespace snell::render
