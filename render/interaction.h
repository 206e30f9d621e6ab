#pragma once

#include "render/math.h"
#include "render/ray.h"

#include <cstdint>

namespace snell::render {

class Shape;

/// What a shape reports about a hit in its own coordinates: a point on the analytic surface
/// (re-projected), the outward normal of the solid (not necessarily unit), the absolute error
/// bound of the point, and the surface derivatives issue 4's ray differentials need.
struct LocalGeometry {
    dvec3 p{0.0};
    dvec3 n{0, 0, 1};
    dvec3 pErr{0.0};
    /// Derivative of the unnormalised normal along the two tangent directions dpdu, dpdv
    /// (Weingarten data); zero for flat faces. Filled only when asked for.
    dvec3 dpdu{0.0}, dpdv{0.0}, dndu{0.0}, dndv{0.0};
};

/// A ray-surface hit in world space, as the integrator uses it.
struct SurfaceInteraction {
    dvec3 p{0.0};         ///< hit point (on the analytic surface, mapped to the world)
    dvec3 pErr{0.0};      ///< conservative absolute error bound of p, per component
    dvec3 n{0, 0, 1};     ///< unit geometric normal, outward of the (CSG) solid
    double t = 0.0;       ///< ray parameter of the hit
    dvec3 pTexture{0.0};  ///< the point in pigment space (filled by the integrator)
    /// Surface derivatives in the world (for ray differentials, issue 4); valid only when
    /// hasDerivatives is set.
    bool hasDerivatives = false;
    dvec3 dpdu{0.0}, dpdv{0.0}, dndu{0.0}, dndv{0.0};
    /// Screen-space derivatives of p, filled by ray-differential transfer.
    dvec3 dpdx{0.0}, dpdy{0.0};
    const Shape* shape = nullptr;  ///< the leaf primitive that was hit
};

/// pbrt-v4's OffsetRayOrigin: moves p off the surface along n, to the side w points to, by
/// the error bound projected on the normal, then one ULP further away. A ray leaving from the
/// result can never re-hit the surface it left because of rounding.
inline dvec3 OffsetRayOrigin(const dvec3& p, const dvec3& pErr, const dvec3& n, const dvec3& w) {
    double d = glm::dot(Abs(n), pErr);
    dvec3 offset = d * n;
    if (glm::dot(w, n) < 0) offset = -offset;
    dvec3 po = p + offset;
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0)
            po[i] = NextUp(po[i]);
        else if (offset[i] < 0)
            po[i] = NextDown(po[i]);
    }
    return po;
}

/// How spawned rays leave a surface: snell's error-bound offset, or the naive fixed offset of
/// textbook ray tracers (epsilon 0 means none at all, to show self-shadowing acne).
struct RayOffset {
    bool robust = true;
    double epsilon = 0.0;

    dvec3 Origin(const SurfaceInteraction& si, const dvec3& w) const {
        if (robust) return OffsetRayOrigin(si.p, si.pErr, si.n, w);
        dvec3 n = glm::dot(w, si.n) < 0 ? -si.n : si.n;
        return si.p + epsilon * n;
    }
};

}  // namespace snell::render
