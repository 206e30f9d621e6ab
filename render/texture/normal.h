#pragma once

#include "scene/scene.h"

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

/// POV-Ray 3.7's normal perturbation (`normal { bumps 0.5 }`), reproduced from the manual's
/// description and checked against the reference binary's pictures (tests/povray).
///
/// Everything happens in the normal's pattern space: the unit surface normal is mapped there,
/// a bump vector is added, and the result is mapped back and normalised, so a uniformly scaled
/// normal keeps the depth of its bumps (a non-uniform scale changes it). bumps, dents, ripples,
/// waves and wrinkles have bump vectors of their own (times the bump size); every other pattern
/// is a height field: its value (through the slope_map, if any) is sampled at the four corners
/// of a regular tetrahedron of size `accuracy` around the point, and the bump is that sampled
/// gradient times the bump size and POV-Ray's factor -5 (measured: a slope of 1 tilts the
/// normal by 0.133 per unit of bump size).
namespace snell::render {

/// Where a normal's pattern sits: the world-from-pattern map and what the perturbation needs
/// of it, computed once per material.
struct NormalPlacement {
    glm::dmat4 patternFromWorld{1.0};
    glm::dmat3 worldFromPatternLinear{1.0};  ///< A: world normals map into pattern space by A^T
    glm::dmat3 patternFromWorldLinear{1.0};  ///< A^-1: and back by A^-T

    static NormalPlacement From(const glm::dmat4& worldFromPattern,
                                const glm::dmat4& patternFromWorld);
    /// The placement of a normal nested in this one (a normal_map entry) by its own
    /// transform `outerFromInner`.
    NormalPlacement Inner(const scene::Transform& outerFromInner) const;
};

/// The normal `n` (unit, world space, facing the viewer) perturbed by `normal` at the world
/// point `p`; unit length. A normal without a pattern, or a non-finite result, gives `n`.
glm::dvec3 PerturbNormal(const scene::Normal& normal, const NormalPlacement& placement,
                         const glm::dvec3& p, const glm::dvec3& n);

/// True for the patterns with a bump formula of their own (no slope_map, no wave types).
bool HasOwnBumpFormula(scene::PatternKind kind);

/// A slope_map's height at `value` (POV-Ray's cubic Hermite between entries, constant outside).
double SlopeMapHeight(const std::vector<scene::SlopeEntry>& map, double value);

}  // namespace snell::render
