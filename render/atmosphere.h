#pragma once

#include "render/math.h"
#include "render/texture/texture_evaluator.h"
#include "scene/scene.h"

#include <glm/mat4x4.hpp>

#include <vector>

/// POV-Ray 3.7's sky_sphere and fog, as the renderer evaluates them for every ray (measured
/// against the reference binary: tests/povray sky_* and fog_* scenes, docs/pov-semantics-notes).
namespace snell::render {

/// A sky_sphere ready to evaluate: its layers from the top down, each with the map from a ray
/// direction (taken as a point, as POV-Ray does, so a translated sky shifts) to pigment space.
struct RenderSky {
    std::vector<scene::Pigment> layers;           ///< the last pigment written first
    std::vector<glm::dmat4> pigmentFromDirection;  ///< one per layer
    dvec3 emission{1.0};

    static RenderSky From(const scene::SkySphere& sky);
    /// The colour seen along unit direction `d`: the layers over each other (filter and
    /// transmit let the lower ones through), times the emission, and the background through
    /// whatever all the layers transmit.
    dvec3 Colour(const dvec3& d, const dvec3& background, const TextureEvaluator* textures,
                 TextureStats& stats) const;
};

/// Fog over a ray's colour: `depth` is the distance along the unit direction `d` from `o` to
/// the hit (POV-Ray's 1e7 for rays that hit nothing). Several fogs each add their colour by
/// their own depth, and the colour behind shows through the product of their transmittances.
dvec3 ApplyFogs(const std::vector<scene::Fog>& fogs, const dvec3& colour, const dvec3& o,
                const dvec3& d, double depth);

/// POV-Ray's depth of a ray that hits nothing, for fog.
constexpr double kFogMissDepth = 1e7;

}  // namespace snell::render
