#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's cone in a local frame: the axis is z from 0 (radius r0) to `length` (radius r1).
/// Parts: 0 side, 1 base cap, 2 top cap (not surfaces when open).
class Cone final : public Shape {
  public:
    Cone(double r0, double r1, double length, bool open)
        : r0(r0), r1(r1), length(length), slope((r1 - r0) / length), open(open) {}

    /// The line's interval inside the closed truncated cone (convex); false if it misses.
    bool Solid(const Ray& r, Boundary* in, Boundary* out) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    double RadiusAt(double z) const { return r0 + slope * z; }
    /// Inside the infinite cone's nappe that holds the truncated cone, ignoring the caps.
    bool InsideSide(const dvec3& p) const;

    double r0, r1, length, slope;
    bool open;
};

}  // namespace snell::render
