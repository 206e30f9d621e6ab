#pragma once

#include "render/affine.h"
#include "render/interaction.h"
#include "render/math.h"
#include "render/texture/normal.h"
#include "render/texture/texture_evaluator.h"
#include "scene/scene.h"

#include <memory>
#include <optional>

namespace snell::render {

/// A pigment value: POV-Ray's five-channel colour.
struct PigmentColour {
    dvec3 rgb{0.0};
    double filter = 0.0;
    double transmit = 0.0;

    /// POV-Ray's rgbTransm(): the light a layer lets through, per channel.
    dvec3 Transmitted() const { return rgb * filter + dvec3(transmit); }
};

/// POV-Ray's greyscale weights (colour.h RED/GREEN/BLUE_INTENSITY).
inline double Greyscale(const dvec3& c) { return 0.297 * c.x + 0.589 * c.y + 0.114 * c.z; }

/// What the integrator needs of an object's texture and interior, resolved once at build
/// time: the texture (inherited through CSG), where its pigment sits in the world, and the
/// interior's ior. Shared by every shape with the same texture, placement and interior.
struct Material {
    std::shared_ptr<const scene::Texture> texture;
    std::shared_ptr<const scene::Interior> interior;
    /// World from pigment space; empty for solid pigments (position-independent).
    std::optional<Affine> worldFromPigment;
    /// The same map as a scene transform, for the texture module's TextureContext.
    scene::Transform worldFromPigmentTransform;
    /// The texture's normal pattern (null: the geometric normal) and where it sits.
    const scene::Normal* normal = nullptr;
    NormalPlacement normalPlacement;
    double ior = 1.0;
    bool opaque = true;              ///< the pigment never has filter or transmit
    bool reflective = false;         ///< some reflection colour is non-zero
    double specularExponent = 20.0;  ///< POV-Ray's 1 / roughness
    double reflectExponent = 1.0;    ///< POV-Ray's 1 / exponent

    const scene::Finish& Finish() const { return texture->finish; }
    const scene::Pigment& Pigment() const { return texture->pigment; }
    bool HasPattern() const { return texture->pigment.kind != scene::PigmentKind::Solid; }
    /// A world point in pigment space (where a checker cell is the unit cube).
    dvec3 PigmentPoint(const dvec3& pWorld) const {
        return worldFromPigment ? worldFromPigment->InversePoint(pWorld) : pWorld;
    }
    /// The pigment at a hit (si.pTexture already filled): solid colours directly, patterns
    /// through the texture module, point-sampled under TextureFilter::None (POV-Ray) and
    /// filtered over si.dpdx/si.dpdy or `distanceWidth` otherwise.
    PigmentColour Evaluate(const TextureEvaluator* textures, scene::TextureFilter filter,
                           const SurfaceInteraction& si, double distanceWidth,
                           TextureStats& stats) const;
};

/// Builds the material record of a texture placed by `worldFromTexture` with an interior.
Material MakeMaterial(std::shared_ptr<const scene::Texture> texture,
                      const scene::Transform& worldFromTexture,
                      std::shared_ptr<const scene::Interior> interior);

}  // namespace snell::render
