#pragma once

#include "render/math.h"
#include "render/ray.h"

namespace snell::render {

/// A ray prepared for many box tests (BVH nodes, CSG members): the reciprocal direction and
/// the sign of each component are computed once, so a test picks each slab's near and far
/// plane directly instead of ordering the two hits. Inline: a BVH traversal runs one test
/// per node, and the call itself cost as much as the arithmetic.
class SlabTest {
  public:
    explicit SlabTest(const Ray& ray)
        : o(ray.o), invDir(1.0 / ray.d.x, 1.0 / ray.d.y, 1.0 / ray.d.z) {
        for (int i = 0; i < 3; ++i) negative[i] = invDir[i] < 0;
    }

    /// Whether the segment (0, tMax) may meet b. Conservative as numerics.md asks: tFar grows
    /// by 2 gamma(3), `<=` keeps zero-thickness boxes, and NaN (0 * inf: the origin on a slab
    /// plane, the direction parallel to it) never rejects.
    bool Hits(const Bounds3& b, double tMax) const {
        double t0 = 0, t1 = tMax;
        for (int i = 0; i < 3; ++i) {
            double nearPlane = negative[i] ? b.max[i] : b.min[i];
            double farPlane = negative[i] ? b.min[i] : b.max[i];
            double tNear = (nearPlane - o[i]) * invDir[i];
            double tFar = (farPlane - o[i]) * invDir[i] * (1 + 2 * Gamma(3));
            t0 = tNear > t0 ? tNear : t0;
            t1 = tFar < t1 ? tFar : t1;
        }
        return t0 <= t1;
    }

    /// Per-axis signs of the direction (true: negative, including -0), for front-to-back
    /// traversal.
    bool Negative(int axis) const { return negative[axis]; }

  private:
    dvec3 o;
    dvec3 invDir;
    bool negative[3];
};

}  // namespace snell::render
