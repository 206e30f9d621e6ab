#pragma once

#include "render/render_driver.h"

#include <glm/vec3.hpp>

#include <string>

/// Text and simple marks drawn into linear-RGB images for teaching pictures: captions of
/// compare's side-by-side image and of sweep contact sheets, AOV legends, ray overlays.
/// Glyphs come from FreeType with DejaVu Sans (Debian fonts-dejavu-core; POV-Ray's
/// cyrvetic.ttf as a fallback). Without a font, text is left out and Available() says so.
namespace snell::app {

/// True when a font was found (text drawing is a no-op otherwise).
bool TextAvailable();

/// Width in pixels of `text` at `pixelHeight` (the font's em height).
int TextWidth(const std::string& text, int pixelHeight);

/// Draws `text` with its top-left corner at (x, y), anti-aliased over the image (linear
/// colours, clipped to the image).
void DrawText(render::Image& image, int x, int y, const std::string& text, int pixelHeight,
              const glm::vec3& colour);

/// Fills the rectangle [x0, x1) x [y0, y1) (clipped).
void FillRect(render::Image& image, int x0, int y0, int x1, int y1, const glm::vec3& colour);

/// A one-pixel line from (x0, y0) to (x1, y1) in image coordinates (clipped).
void DrawLine(render::Image& image, double x0, double y0, double x1, double y1,
              const glm::vec3& colour);

/// `image` with a band of `bandHeight` pixels added below it holding `caption` (left aligned,
/// white on dark grey); the band is the caption's height when `bandHeight` is 0.
render::Image WithCaption(const render::Image& image, const std::string& caption,
                          int bandHeight = 0);

}  // namespace snell::app
