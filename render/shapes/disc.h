#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's disc in a local frame: centre at the origin, normal +z, radius and hole radius.
/// As a CSG member its solid is the half-space z < 0 (POV-Ray's Inside()); only the annulus
/// is a surface.
class Disc final : public Shape {
  public:
    Disc(double radius, double hole)
        : radius2(radius * radius), hole2(hole * hole), radius(radius) {}

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override { return p.z < 0; }
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    bool OnAnnulus(const Ray& r, double t) const;
    double radius2, hole2, radius;
};

}  // namespace snell::render
