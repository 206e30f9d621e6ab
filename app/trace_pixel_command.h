#pragma once

#include "render/ray_tree.h"
#include "render/render_driver.h"
#include "render/tracer.h"
#include "scene/scene.h"
#include "support/source.h"

#include <string>
#include <vector>

namespace CLI {
class App;
}

/// `snell trace-pixel SCENE X Y` and `snell render --pixel X,Y`: the ray tree of one pixel,
/// recorded while the real render path traces it. trace-pixel is `render` with the pixel
/// given and no picture written, so every render option (size, --aa, --texture-filter...)
/// means the same in both and the recorded samples are the render's own.
namespace snell::app {

/// The render options that ask for a pixel's ray tree.
struct PixelTraceOptions {
    std::string pixel;    ///< "X,Y" (0-based, from the top-left corner); empty: no trace
    bool json = false;    ///< JSON on stdout instead of the text tree
    std::string dot;      ///< Graphviz file (and FILE.svg beside it when `dot` is installed)
    std::string overlay;  ///< the picture with the pixel's rays drawn over it
    bool only = false;    ///< trace-pixel: render what the pixel needs, write no picture

    bool Active() const { return !pixel.empty(); }
};

/// Adds --pixel, --trace-json, --trace-dot, --trace-overlay (and the hidden --trace-only) to
/// the render command.
void AddPixelTraceOptions(CLI::App& render, PixelTraceOptions& options);

/// Sets up the recording: parses --pixel against the image size (throws
/// CLI::ValidationError), points the settings at `recorder`, and with --trace-only and no
/// overlay renders just the tile of the pixel (tiles are independent: its samples, and so its
/// colour, are those of the full render).
void PreparePixelTrace(const PixelTraceOptions& options, render::RenderSettings* settings,
                       render::RayTreeRecorder* recorder);

/// Prints or writes the recorded tree after the render; returns false with `error`.
bool WritePixelTrace(const PixelTraceOptions& options, const render::RenderSettings& settings,
                     const render::RenderResult& result, render::RayTreeRecorder& recorder,
                     const scene::Camera& camera, const std::string& sceneFile,
                     const support::SourceManager& sources, const render::Tracer& tracer,
                     std::string* error);

/// `trace-pixel SCENE X Y [options]` as the render command line it means; false (with
/// `error`) for a malformed one. Leaves other command lines alone (returns true).
bool TranslateTracePixel(std::vector<std::string>& args, std::string* error);

/// Registers `trace-pixel` (for its --help and the command list; main translates it).
void RegisterTracePixelCommand(CLI::App& app);

}  // namespace snell::app
