#include "render/atmosphere.h"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace snell::render {

namespace {

/// The ground fog's mean density between two heights along its up vector. The density is 1
/// up to the offset and 1 / (1 + ((h - offset) / alt)^2) above (measured: the manual writes
/// the square outside the bracket, but the reference binary integrates this one, alt * atan).
double GroundFogMean(const scene::Fog& f, double h0, double h1) {
    auto integral = [&](double h) {
        double y = h - f.offset;
        return y <= 0 ? y : f.alt * std::atan(y / f.alt);
    };
    auto density = [&](double h) {
        double y = (h - f.offset) / f.alt;
        return h <= f.offset ? 1.0 : 1.0 / (1.0 + y * y);
    };
    double dh = h1 - h0;
    if (std::abs(dh) < 1e-12 * std::max(1.0, std::abs(h0))) return density(h0);
    return (integral(h1) - integral(h0)) / dh;
}

}  // namespace

RenderSky RenderSky::From(const scene::SkySphere& sky) {
    RenderSky r;
    r.emission = sky.emission;
    const glm::dmat4& skyFromWorld = sky.worldFromSky.Inverse();
    for (auto it = sky.pigments.rbegin(); it != sky.pigments.rend(); ++it) {
        r.layers.push_back(*it);
        r.pigmentFromDirection.push_back(it->textureFromPigment.Inverse() * skyFromWorld);
    }
    return r;
}

dvec3 RenderSky::Colour(const dvec3& d, const dvec3& background, const TextureEvaluator* textures,
                        TextureStats& stats) const {
    dvec3 sum(0.0), through(1.0);
    for (std::size_t i = 0; i < layers.size(); ++i) {
        const scene::Pigment& pig = layers[i];
        scene::Colour c = pig.colour;
        if (pig.kind != scene::PigmentKind::Solid && textures) {
            TextureContext ctx;
            ctx.p = dvec3(pigmentFromDirection[i] * glm::dvec4(d, 1.0));
            ctx.filter = scene::TextureFilter::None;
            c = textures->Evaluate(pig, ctx, stats);
        }
        sum += through * c.rgb * (1.0 - c.filter - c.transmit);
        through *= c.rgb * c.filter + dvec3(c.transmit);
        if (through.x <= 0 && through.y <= 0 && through.z <= 0) break;
    }
    return sum * emission + through * background;
}

dvec3 ApplyFogs(const std::vector<scene::Fog>& fogs, const dvec3& colour, const dvec3& o,
                const dvec3& d, double depth) {
    // Each fog adds its own colour by its own depth; the object's colour shows through all of
    // them at once (measured with two fogs: the fogs do not veil each other).
    dvec3 added(0.0), through(1.0);
    for (const scene::Fog& f : fogs) {
        double optical = depth;
        if (f.type == 2) {
            double h0 = glm::dot(o, f.up), h1 = glm::dot(o + depth * d, f.up);
            optical = depth * GroundFogMean(f, h0, h1);
        }
        double k = std::exp(-optical / f.distance);
        // The fog's transmit is the least share of the colour that shows through.
        k = std::max(k, f.colour.transmit);
        // Its filter tints what shows through by the fog's colour (measured).
        through *= k * (dvec3(1.0 - f.colour.filter) + f.colour.filter * f.colour.rgb);
        added += (1.0 - k) * f.colour.rgb;
    }
    return added + through * colour;
}

}  // namespace snell::render
