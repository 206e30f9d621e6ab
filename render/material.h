#pragma once

#include "render/affine.h"
#include "render/interaction.h"
#include "render/math.h"
#include "render/texture/normal.h"
#include "render/texture/texture_evaluator.h"
#include "scene/scene.h"

#include <memory>
#include <optional>
#include <vector>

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
    /// Layered texture: the layers under this one (which is the top layer), top down, each
    /// a plain layer. `opaque` and `reflective` above then describe all the layers.
    std::vector<Material> below;
    /// Patterned texture (texture_map, a block pattern of textures): the texture holding the
    /// pattern and its map, where the pattern sits, and one material per map entry; the
    /// fields above describe no layer of their own then.
    const scene::Texture* patterned = nullptr;
    Affine worldFromPattern;
    std::vector<Material> entries;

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
    /// Patterned texture: the entries to blend at world point p.
    MapSpan EntriesAt(const dvec3& pWorld) const;
    /// Calls visit(const Material&) on every plain layer this material can shade with.
    template <class Visit>
    void ForEachLayer(Visit&& visit) const {
        if (patterned) {
            for (const Material& e : entries) e.ForEachLayer(visit);
            return;
        }
        visit(*this);
        for (const Material& b : below) visit(b);
    }
};

/// True when nothing the texture can show has filter or transmit: a layered texture lets
/// nothing through when one layer is opaque, a patterned one when all its entries are opaque.
bool TextureOpaque(const scene::Texture& texture);
/// True when the texture's look depends on the point: a non-solid pigment in some layer or
/// entry, or a patterned texture.
bool TextureVaries(const scene::Texture& texture);

/// Builds the material record of a texture placed by `worldFromTexture` with an interior.
Material MakeMaterial(std::shared_ptr<const scene::Texture> texture,
                      const scene::Transform& worldFromTexture,
                      std::shared_ptr<const scene::Interior> interior);

}  // namespace snell::render
