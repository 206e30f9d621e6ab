#pragma once

#include "scene/scene.h"

namespace snell::render {

/// POV-Ray's sphere_sweep as a merge of spheres and the cones tangent to consecutive ones,
/// which the renderer intersects exactly (sphere and cone roots, CSG spans):
///   linear_spline  the spheres as given, joined by tangent cones: the exact envelope;
///   b_spline       the uniform cubic B-spline of centres and radii (segment i from spheres
///                  i..i+3), each segment sampled at kSweepSamples + 1 spheres;
///   cubic_spline   the Catmull-Rom spline through spheres 1..n-2, sampled the same way.
/// A sampled curve is the envelope of a polyline of spheres: within the chord error of the
/// curve (under 1e-4 of a segment's length for ordinary curvature), never with holes.
/// Spheres of radius 0 and cones inside one of their spheres are left out.
scene::Object SphereSweepSolid(const scene::SphereSweep& sweep);

inline constexpr int kSweepSamples = 32;

}  // namespace snell::render
