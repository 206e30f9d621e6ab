#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's box between two corners. Slab test with `<=` so zero-thickness boxes are hit,
/// direction components that are exactly 0 handled without 0 * inf, and the face coordinate
/// of a hit point snapped to the slab (exact).
class Box final : public Shape {
  public:
    Box(const dvec3& a, const dvec3& b) : lo(glm::min(a, b)), hi(glm::max(a, b)) {}

    /// The line's interval inside the box; false if it misses. Parts name the faces
    /// (2 axis + 1 for the max side).
    bool Slabs(const Ray& r, double* tNear, double* tFar, std::uint32_t* nearPart,
               std::uint32_t* farPart) const;

  protected:
    Bounds3 ObjectBounds() const override { return Bounds3(lo, hi); }
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    dvec3 lo, hi;
};

}  // namespace snell::render
