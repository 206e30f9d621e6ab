#include "render/material.h"

namespace snell::render {

namespace {

PigmentColour FromScene(const scene::Colour& c) { return {c.rgb, c.filter, c.transmit}; }

bool IsOpaque(const scene::Colour& c) { return c.filter == 0 && c.transmit == 0; }

}  // namespace

int CheckerIndex(const dvec3& p) {
    // POV-Ray 3.7 adds EPSILON (1e-10) before flooring (checked against the povray binary:
    // a plane at y = -1e-11 shows the first colour, one at y = -1e-10 the second).
    constexpr double kTolerance = 1e-10;
    double sum =
        std::floor(p.x + kTolerance) + std::floor(p.y + kTolerance) + std::floor(p.z + kTolerance);
    // fmod keeps huge coordinates (no int overflow); parity of a negative sum as POV's & 1.
    double parity = std::fmod(std::abs(sum), 2.0);
    return parity >= 1.0 ? 1 : 0;
}

PigmentColour Material::Evaluate(const dvec3& pPigment) const {
    const scene::Pigment& pig = texture->pigment;
    switch (pig.kind) {
        case scene::PigmentKind::Solid:
            return FromScene(pig.colour);
        case scene::PigmentKind::Checker:
            return FromScene(pig.checker[CheckerIndex(pPigment)]);
        case scene::PigmentKind::ImageMap:
            // Stub until issue 4 renders image maps: fully clear, so the surface is visible
            // only where its finish adds light.
            return PigmentColour{dvec3(1.0), 0.0, 1.0};
    }
    return {};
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
