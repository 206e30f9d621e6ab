#include "render/material.h"

namespace snell::render {

namespace {

PigmentColour FromScene(const scene::Colour& c) { return {c.rgb, c.filter, c.transmit}; }

}  // namespace

bool TextureOpaque(const scene::Texture& t) {
    if (t.pattern) {
        for (const scene::TextureMapEntry& e : t.map)
            if (e.texture && !TextureOpaque(*e.texture)) return false;
        return true;
    }
    if (!t.layers.empty()) {
        for (const auto& layer : t.layers)
            if (layer && TextureOpaque(*layer)) return true;
        return false;
    }
    return PigmentOpaque(t.pigment);
}

bool TextureVaries(const scene::Texture& t) {
    if (t.pattern) return true;
    for (const auto& layer : t.layers)
        if (layer && TextureVaries(*layer)) return true;
    return t.pigment.kind != scene::PigmentKind::Solid;
}

MapSpan Material::EntriesAt(const dvec3& pWorld) const {
    const scene::Pattern& pat = *patterned->pattern;
    return PatternSpan(pat.kind, patterned->map,
                       PatternValue(pat, worldFromPattern.InversePoint(pWorld)));
}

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
    if (texture->pattern && !texture->map.empty()) {
        Material m;
        m.interior = interior;
        m.ior = m.interior ? m.interior->ior : 1.0;
        scene::Transform worldFromPattern = worldFromTexture * texture->objectFromTexture;
        m.worldFromPattern = Affine(worldFromPattern.Matrix(), worldFromPattern.Inverse());
        for (const scene::TextureMapEntry& e : texture->map) {
            m.entries.push_back(MakeMaterial(e.texture ? e.texture : scene::DefaultTexture(),
                                             worldFromPattern, interior));
            m.reflective = m.reflective || m.entries.back().reflective;
        }
        m.opaque = TextureOpaque(*texture);
        m.patterned = texture.get();
        m.texture = std::move(texture);
        return m;
    }
    if (!texture->layers.empty()) {
        scene::Transform worldFromLayers = worldFromTexture * texture->objectFromTexture;
        const auto& layers = texture->layers;
        Material top = MakeMaterial(layers.back(), worldFromLayers, interior);
        for (std::size_t i = layers.size() - 1; i-- > 0;) {
            top.below.push_back(MakeMaterial(layers[i], worldFromLayers, interior));
            top.reflective = top.reflective || top.below.back().reflective;
        }
        top.opaque = TextureOpaque(*texture);
        return top;
    }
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
    m.opaque = PigmentOpaque(pig);
    const scene::Finish& f = m.texture->finish;
    auto nonZero = [](const glm::dvec3& c) { return c.x != 0 || c.y != 0 || c.z != 0; };
    m.reflective = nonZero(f.reflection.max) || nonZero(f.reflection.min);
    // POV-Ray stores 1/roughness and keeps 0 for roughness 0 (it warns).
    m.specularExponent = f.roughness != 0 ? 1.0 / f.roughness : 0.0;
    m.reflectExponent = f.reflection.exponent != 0 ? 1.0 / f.reflection.exponent : 1.0;
    return m;
}

}  // namespace snell::render
