#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's torus around the y axis (major radius in the xz plane, minor radius of the
/// tube). The quartic, set up around the point of the ray closest to the centre (small
/// coefficients), only splits the ray at its critical points; the crossings are bracketed and
/// refined on the well-conditioned distance to the tube, and hit points re-projected.
class Torus final : public Shape {
  public:
    Torus(double major, double minor) : major(major), minor(minor) {}

    /// All crossings of the line with the surface (world t of `r`, sorted); returns the count.
    int Roots(const Ray& r, double* t) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    /// Signed distance to the tube surface (negative inside).
    double Distance(const dvec3& p) const;
    /// Derivative of Distance along unit u at p (0 on the core circle or the axis).
    double Slope(const dvec3& p, const dvec3& u) const;
    double major, minor;
};

}  // namespace snell::render
