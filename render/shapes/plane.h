#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's plane: points with dot(n, p) = d for unit n; the solid is dot(n, p) < d.
class Plane final : public Shape {
  public:
    Plane(const dvec3& unitNormal, double distance) : normal(unitNormal), distance(distance) {}

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    dvec3 normal;
    double distance;
};

}  // namespace snell::render
