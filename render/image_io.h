#pragma once

#include "render/render_driver.h"

#include <string>

/// Helpers around WriteImage/ReadImage (declared in render_driver.h): format names, the sRGB
/// transfer curve POV-Ray encodes 8/16-bit files with, and quantisation. No OpenImageIO here, so
/// the command and tests can include it freely.
namespace snell::render {

/// "png", "exr", "ppm", "tiff" (also "tif", "pnm", "pbm"...); FromExtension for anything else.
ImageFormat ParseImageFormat(const std::string& name);
/// The format a path's extension names (case-insensitive); FromExtension if none matches.
ImageFormat FormatOfPath(const std::string& path);
/// Canonical extension without the dot ("png", "exr", "ppm", "tiff").
const char* FormatExtension(ImageFormat format);

/// The sRGB encoding curve (IEC 61966-2-1), clamped to [0, 1]: linear 0.5 -> 0.7354.
double EncodeSrgb(double linear);
/// Its inverse.
double DecodeSrgb(double encoded);
/// The integer POV-Ray 3.7 stores for a linear value: sRGB-encoded, rounded to nearest, with
/// `maxValue` 255 or 65535 (linear 0.5 -> 188 of 255).
unsigned QuantizeSrgb(double linear, unsigned maxValue);

}  // namespace snell::render
