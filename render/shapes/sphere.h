#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's sphere { center, radius }. Roots by the geometric discriminant of numerics.md
/// (no cancellation of b^2 against |f|^2 - r^2) and hit points re-projected onto the surface.
class Sphere final : public Shape {
  public:
    Sphere(const dvec3& center, double radius) : center(center), radius(radius) {}

    /// Both roots of the line (t0 <= t1, world parameter of `r`); false if it misses.
    bool Roots(const Ray& r, double* t0, double* t1) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    dvec3 center;
    double radius;
};

/// Any two unit vectors completing n to an orthonormal frame (Duff et al. 2017).
void OrthonormalBasis(const dvec3& n, dvec3* a, dvec3* b);

}  // namespace snell::render
