#pragma once

#include "render/ray_tree.h"
#include "render/render_driver.h"
#include "render/tracer.h"
#include "scene/scene.h"
#include "support/source.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

/// `snell trace-pixel` / `render --pixel`: the recorded ray tree of one pixel as an indented
/// text tree, JSON, Graphviz DOT, and drawn over the rendered image.
namespace snell::app {

/// What a printed tree needs besides the recorder.
struct RayTreeContext {
    int x = 0, y = 0;           ///< the pixel
    int width = 0, height = 0;  ///< the image
    glm::dvec3 pixel{0.0};      ///< the pixel's colour in the render (linear)
    std::string sceneFile;
    const support::SourceManager* sources = nullptr;
    const render::PrimitiveSources* primitives = nullptr;
};

/// "sphere at whitted.pov:31:1" for a primitive of the render (its keyword and source
/// location); "object #N" when its source was not kept; "" for null.
std::string DescribePrimitive(const render::Primitive* p, const RayTreeContext& ctx);

/// The tree as indented text: one block per ray, children indented under their parent, the
/// pixel's colour and the sum of the contributions at the top.
std::string RayTreeText(const render::RayTreeRecorder& rec, const RayTreeContext& ctx);

/// The tree as JSON: {"pixel", "image", "colour", "sum", "samples": [{..., "tree": node}]},
/// each node with its "children".
nlohmann::json RayTreeJson(const render::RayTreeRecorder& rec, const RayTreeContext& ctx);

/// The tree as a Graphviz digraph (one box per ray, edges labelled with the child's weight).
std::string RayTreeDot(const render::RayTreeRecorder& rec, const RayTreeContext& ctx);

/// Draws every recorded ray into `image` as the camera projects it (a polyline per ray,
/// coloured by kind, the pixel marked). Returns false for a camera it cannot project.
bool DrawRayTreeOverlay(render::Image& image, const scene::Camera& camera,
                        const render::RayTreeRecorder& rec);

}  // namespace snell::app
