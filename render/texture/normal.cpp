#include "render/texture/normal.h"

#include "function/noise.h"
#include "render/texture/pattern.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <numbers>

namespace snell::render {

namespace {

using scene::PatternKind;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// The corners of a regular tetrahedron around the origin (unit distance), where POV-Ray
/// samples a pattern's height to find its gradient.
constexpr glm::dvec3 kTetrahedron[4] = {{0.942809041, -0.333333333, 0.0},
                                        {-0.471404521, -0.333333333, 0.816496581},
                                        {-0.471404521, -0.333333333, -0.816496581},
                                        {0.0, 1.0, 0.0}};

/// POV-Ray's scale of the sampled gradient (its "fudge factor").
constexpr double kGradientFactor = -5.0;

glm::dvec3 SafeUnit(const glm::dvec3& v, const glm::dvec3& fallback) {
    double len = glm::length(v);
    return len > 0 && std::isfinite(len) ? v / len : fallback;
}

/// The bump vector of the five patterns with a formula of their own, at pattern point q.
glm::dvec3 OwnBump(const scene::Normal& normal, const scene::Pattern& pat, const glm::dvec3& q) {
    double a = normal.amount;
    switch (pat.kind) {
        case PatternKind::Bumps:
            return a * fn::DNoise(q);
        case PatternKind::Dents: {
            double n = fn::Noise(q, fn::NoiseGeneratorFrom(pat.noiseGenerator));
            return a * n * n * n * fn::DNoise(q);
        }
        case PatternKind::Wrinkles: {
            glm::dvec3 sum(0.0);
            double scale = 1.0;
            for (int i = 0; i < 10; ++i, scale *= 2.0) sum += glm::abs(fn::DNoise(scale * q) / scale);
            return a * sum;
        }
        case PatternKind::Ripples:
        case PatternKind::Waves: {
            bool waves = pat.kind == PatternKind::Waves;
            const WaveSource* src = WaveSources();
            glm::dvec3 sum(0.0);
            for (int i = 0; i < kWaveSourceCount; ++i) {
                glm::dvec3 v = q - src[i].centre;
                double len = glm::length(v);
                if (len == 0.0) len = 1.0;
                double f = waves ? src[i].frequency : 1.0;
                double s = std::sin(kTwoPi * (len * pat.frequency * f + pat.phase)) * a;
                sum += (s / (len * f * kWaveSourceCount)) * v;
            }
            return sum;
        }
        default:
            return glm::dvec3(0.0);
    }
}

}  // namespace

NormalPlacement NormalPlacement::From(const glm::dmat4& worldFromPattern,
                                      const glm::dmat4& patternFromWorld) {
    NormalPlacement p;
    p.patternFromWorld = patternFromWorld;
    p.worldFromPatternLinear = glm::dmat3(worldFromPattern);
    p.patternFromWorldLinear = glm::dmat3(patternFromWorld);
    return p;
}

bool HasOwnBumpFormula(PatternKind kind) {
    return kind == PatternKind::Bumps || kind == PatternKind::Dents ||
           kind == PatternKind::Wrinkles || kind == PatternKind::Ripples ||
           kind == PatternKind::Waves;
}

double SlopeMapHeight(const std::vector<scene::SlopeEntry>& map, double value) {
    if (map.empty()) return value;
    if (value <= map.front().value) return map.front().height;
    for (std::size_t i = 1; i < map.size(); ++i) {
        if (value > map[i].value) continue;
        const scene::SlopeEntry& a = map[i - 1];
        const scene::SlopeEntry& b = map[i];
        double span = b.value - a.value;
        if (span <= 0.0) return b.height;
        // Hermite with the slopes as the end tangents (per unit of t, as POV-Ray).
        double t = (value - a.value) / span, t2 = t * t, t3 = t2 * t;
        return (2 * t3 - 3 * t2 + 1) * a.height + (t3 - 2 * t2 + t) * a.slope +
               (3 * t2 - 2 * t3) * b.height + (t3 - t2) * b.slope;
    }
    return map.back().height;
}

NormalPlacement NormalPlacement::Inner(const scene::Transform& outerFromInner) const {
    if (outerFromInner.IsIdentity()) return *this;
    NormalPlacement p;
    const glm::dmat4& inv = outerFromInner.Inverse();
    p.patternFromWorld = inv * patternFromWorld;
    p.worldFromPatternLinear = worldFromPatternLinear * glm::dmat3(outerFromInner.Matrix());
    p.patternFromWorldLinear = glm::dmat3(inv) * patternFromWorldLinear;
    return p;
}

namespace {

/// A normal_map or a block pattern of normals: the entries' perturbed normals around the
/// pattern's value, blended and normalised.
glm::dvec3 MapNormal(const scene::Normal& normal, const NormalPlacement& placement,
                     const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& q) {
    const auto& entries = normal.normalMap->entries;
    const scene::Pattern& pat = *normal.pattern;
    auto at = [&](std::size_t i) {
        const scene::Normal& e = entries[i].normal;
        return PerturbNormal(e, placement.Inner(e.textureFromNormal), p, n);
    };
    if (pat.kind == PatternKind::Average) {
        glm::dvec3 sum(0.0);
        AverageEntries(entries, [&](std::size_t i, double w) { sum += w * at(i); });
        return SafeUnit(sum, n);
    }
    MapSpan span = PatternSpan(pat.kind, entries, PatternValue(pat, q));
    glm::dvec3 a = at(span.lo);
    if (span.lo == span.hi) return a;
    return SafeUnit(a + (at(span.hi) - a) * span.t, n);
}

}  // namespace

glm::dvec3 PerturbNormal(const scene::Normal& normal, const NormalPlacement& placement,
                         const glm::dvec3& p, const glm::dvec3& n) {
    if (!normal.pattern) return n;
    const scene::Pattern& pat = *normal.pattern;
    // Normals map by the inverse transpose: into pattern space by A^T, back by A^-T.
    glm::dvec3 q(placement.patternFromWorld * glm::dvec4(p, 1.0));
    if (normal.normalMap && !normal.normalMap->entries.empty())
        return MapNormal(normal, placement, p, n, q);
    glm::dvec3 np = SafeUnit(glm::transpose(placement.worldFromPatternLinear) * n, n);
    glm::dvec3 bump(0.0);
    if (HasOwnBumpFormula(pat.kind)) {
        bump = OwnBump(normal, pat, WarpedPoint(pat, q));
    } else {
        // A height field: its gradient from samples at a tetrahedron's corners.
        for (const glm::dvec3& corner : kTetrahedron) {
            double v = PatternValue(pat, q + normal.accuracy * corner);
            bump += SlopeMapHeight(normal.slopeMap, v) * corner;
        }
        bump *= kGradientFactor * normal.amount;
    }
    np = SafeUnit(np + bump, np);
    glm::dvec3 result = glm::transpose(placement.patternFromWorldLinear) * np;
    return SafeUnit(result, n);
}

}  // namespace snell::render
