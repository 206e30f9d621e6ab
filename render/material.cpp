#include "render/material.h"

namespace snell::render {

namespace {

PigmentColour FromScene(const scene::Colour& c) { return {c.rgb, c.filter, c.transmit}; }

bool IsOpaque(const scene::Colour& c) { return c.filter == 0 && c.transmit == 0; }

}  // namespace

PigmentColour Material::Evaluate(const TextureEvaluator* textures, scene::TextureFilter filter,
                                 const SurfaceInteraction& si, double distanceWidth,
                                 TextureStats& stats) const {
    const scene::Pigment& pig = texture->pigment;
    if (pig.kind == scene::PigmentKind::Solid || !textures) return FromScene(pig.colour);
    TextureContext ctx;
    if (filter == scene::TextureFilter::None) {
        // Point sampling at the core's own pigment-space point keeps the pictures bit-identical
        // to POV-Ray-parity renders (no second, differently rounded transform of p).
        ctx.p = si.pTexture;
        ctx.filter = filter;
    } else {
        ctx = TextureContext::FromWorld(worldFromPigmentTransform, si.p, si.dpdx, si.dpdy, si.n,
                                        filter, distanceWidth);
        ctx.p = si.pTexture;
    }
    return FromScene(textures->Evaluate(pig, ctx, stats));
}

Material MakeMaterial(std::shared_ptr<const scene::Texture> texture,
                      const scene::Transform& worldFromTexture,
                      std::shared_ptr<const scene::Interior> interior) {
    Material m;
    m.texture = std::move(texture);
    m.interior = std::move(interior);
    m.ior = m.interior ? m.interior->ior : 1.0;
    const scene::Pigment& pig = m.texture->pigment;
    if (pig.kind != scene::PigmentKind::Solid) {
        scene::Transform worldFromPigment =
            worldFromTexture * m.texture->objectFromTexture * pig.textureFromPigment;
        m.worldFromPigment = Affine(worldFromPigment.Matrix(), worldFromPigment.Inverse());
        m.worldFromPigmentTransform = worldFromPigment;
    }
    if (const scene::Normal* n = m.texture->normal.get(); n && n->pattern) {
        scene::Transform worldFromNormal =
            worldFromTexture * m.texture->objectFromTexture * n->textureFromNormal;
        m.normal = n;
        m.normalPlacement =
            NormalPlacement::From(worldFromNormal.Matrix(), worldFromNormal.Inverse());
    }
    switch (pig.kind) {
        case scene::PigmentKind::Solid:
            m.opaque = IsOpaque(pig.colour);
            break;
        case scene::PigmentKind::Checker:
            m.opaque = IsOpaque(pig.checker[0]) && IsOpaque(pig.checker[1]);
            break;
        case scene::PigmentKind::ImageMap:
            m.opaque = false;
            break;
        case scene::PigmentKind::Pattern:
            m.opaque = PatternOpaque(pig);
            break;
    }
    const scene::Finish& f = m.texture->finish;
    auto nonZero = [](const glm::dvec3& c) { return c.x != 0 || c.y != 0 || c.z != 0; };
    m.reflective = nonZero(f.reflection.max) || nonZero(f.reflection.min);
    // POV-Ray stores 1/roughness and keeps 0 for roughness 0 (it warns).
    m.specularExponent = f.roughness != 0 ? 1.0 / f.roughness : 0.0;
    m.reflectExponent = f.reflection.exponent != 0 ? 1.0 / f.reflection.exponent : 1.0;
    return m;
}

}  // namespace snell::render
