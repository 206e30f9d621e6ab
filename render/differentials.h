#pragma once

#include "render/interaction.h"
#include "render/math.h"
#include "render/ray.h"

/// Ray differentials after Igehy 1999 ("Tracing Ray Differentials"), kept as pbrt keeps them:
/// the two neighbouring rays (one sample step in x and in y) as offset origins and
/// directions. Transfer carries them to a hit's tangent plane (dP/dx = dP + dt/dx D with dt/dx
/// from the plane through the hit), reflection and refraction turn them with the surface's
/// normal derivative dN/dx = dN/du du/dx + dN/dv dv/dx. Every function is guarded as
/// numerics.md asks: a result that is not finite or exceeds the derivative limit is dropped
/// (the ray then carries no differentials, and lookups fall back to point sampling).
namespace snell::render {

/// Offsets larger than this (world units, or direction change per sample) are dropped.
inline constexpr double kMaxDifferential = 1e8;

/// Fills si->dpdx/dpdy from the ray's neighbours meeting the tangent plane at si (the hit
/// of `ray`). Returns false (and leaves dpdx/dpdy zero) when the ray has no differentials or
/// a neighbour runs parallel to the plane or the result explodes (grazing incidence).
bool TransferDifferentials(const RayDifferential& ray, SurfaceInteraction* si);

/// Differentials of the mirror ray `out` (origin and direction already set) off si with the
/// unit normal `n` facing the incoming ray, from the incoming `in` (si->dpdx/dpdy filled by
/// TransferDifferentials). Uses si's dndu/dndv (zero for flat faces). Leaves
/// out->hasDifferentials false when a guard trips.
void ReflectDifferentials(const RayDifferential& in, const SurfaceInteraction& si,
                          const dvec3& n, RayDifferential* out);

/// The same for the refracted ray `out` with eta = n_incident / n_transmitted.
void RefractDifferentials(const RayDifferential& in, const SurfaceInteraction& si,
                          const dvec3& n, double eta, RayDifferential* out);

/// The same for a ray that goes straight on through an interface of equal ior.
void ContinueDifferentials(const RayDifferential& in, const SurfaceInteraction& si,
                           RayDifferential* out);

}  // namespace snell::render
