#pragma once

#include "scene/scene.h"
#include "scene/transform.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string>

/// What a texture lookup knows about the point it colours: where it is in pattern space, how
/// big the pixel's footprint is there, and which filter the render asked for.
namespace snell::render {

/// Derivatives larger than this are clamped (numerics.md: clamp differentials to +-1e8).
inline constexpr double kMaxDerivative = 1e8;

/// The input of every pattern lookup. All vectors are in *pigment space*: the space in which a
/// checker cell is the unit cube and a planar image_map spans (0,0)-(1,1), i.e. world space
/// mapped through the inverse of worldFromObject * objectFromTexture * textureFromPigment.
struct TextureContext {
    /// The shaded point.
    glm::dvec3 p{0.0};
    /// Change of p from one pixel to the next in x and in y (ray differentials carried to the
    /// hit point, already scaled for the sampling rate). Zero when unavailable.
    glm::dvec3 dpdx{0.0};
    glm::dvec3 dpdy{0.0};
    /// Surface normal (any length; zero when unknown). Used by the distance filter to lay its
    /// isotropic footprint into the tangent plane: a footprint straddling the surface would
    /// average checker cells above and below it.
    glm::dvec3 n{0.0};
    /// The filter in force for this lookup (Default is treated as Differentials).
    scene::TextureFilter filter = scene::TextureFilter::None;
    /// TextureFilter::Distance only: footprint width in pigment-space units (ray length times
    /// the camera's pixel spread). Ignored when dpdx/dpdy are set.
    double distanceWidth = 0.0;

    /// Builds a pigment-space context from world-space quantities. `worldFromPigment` is the
    /// composed transform named above. For TextureFilter::Distance, `dpdx`/`dpdy` are ignored
    /// and replaced by two orthogonal vectors of length `distanceWidth` in the tangent plane
    /// of `n`, mapped into pigment space, so a non-uniformly scaled pattern sees the
    /// world-isotropic footprint correctly stretched. Non-finite inputs are dropped (zeroed).
    static TextureContext FromWorld(const scene::Transform& worldFromPigment, const glm::dvec3& p,
                                    const glm::dvec3& dpdx, const glm::dvec3& dpdy,
                                    const glm::dvec3& n, scene::TextureFilter filter,
                                    double distanceWidth);
    /// The same with the inverse map given as an affine matrix (for callers that keep their
    /// own transform type and can hand over its inverse).
    static TextureContext FromWorld(const glm::dmat4& pigmentFromWorld, const glm::dvec3& p,
                                    const glm::dvec3& dpdx, const glm::dvec3& dpdy,
                                    const glm::dvec3& n, scene::TextureFilter filter,
                                    double distanceWidth);

    std::string ToString() const;
};

/// A pixel footprint in pigment space after the stability guards: the parallelogram
/// p + a*dpdx + b*dpdy, |a|,|b| <= 1/2, plus an isotropic cube of edge `cube` for the
/// distance filter when no normal is known. All components finite and within +-kMaxDerivative.
struct Footprint {
    glm::dvec3 dpdx{0.0};
    glm::dvec3 dpdy{0.0};
    double cube = 0.0;

    /// True when the footprint has no extent: the lookup is a point sample.
    bool IsPoint() const;
};

/// The footprint the context's filter asks for: empty for None, the differentials for
/// Differentials (and Default), the distance width laid into the tangent plane for Distance.
Footprint FootprintOf(const TextureContext& ctx);

/// Zeroes non-finite components and clamps the rest to +-kMaxDerivative.
glm::dvec3 SanitizeDerivative(const glm::dvec3& v);

/// Two unit vectors orthogonal to each other and to `n` (n need not be normalised). Returns
/// false and leaves the outputs untouched when n is zero or not finite.
bool TangentFrame(const glm::dvec3& n, glm::dvec3* t1, glm::dvec3* t2);

}  // namespace snell::render
