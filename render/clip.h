#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's clipped_by: the surfaces of `inner` that lie inside `clip` (a solid; several
/// clipping objects are their intersection). The result is no longer a closed solid: rays
/// see through the cut into the inside. In CSG its solid is inner and clip together, with
/// the clip's own boundaries not visible surfaces.
class ClippedPrimitive final : public Primitive {
  public:
    ClippedPrimitive(const Primitive* inner, const Primitive* clip);

    Bounds3 Bounds() const override { return bounds; }
    bool Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const override;
    bool IntersectP(const Ray& ray) const override;
    void Spans(const Ray& ray, double tMax, SpanList* out) const override;
    bool Inside(const dvec3& p) const override;

  private:
    /// The first visible boundary of inner with t in (0, tMax) inside the clip.
    bool FirstSurface(const Ray& ray, double tMax, bool shadowQuery, Boundary* found) const;

    const Primitive* inner;
    const Primitive* clip;
    Bounds3 bounds;
    bool bounded = false;
};

}  // namespace snell::render
