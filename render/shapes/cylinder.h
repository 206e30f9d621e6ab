#pragma once

#include "render/shape.h"

namespace snell::render {

/// POV-Ray's cylinder in a local frame (the builder folds base, axis and the object transform
/// into worldFromObject): the axis is z from 0 to `length`. Parts: 0 side, 1 base cap, 2 top
/// cap; an open cylinder's caps are not surfaces, but its solid (for CSG) stays closed, as in
/// POV-Ray's Inside().
class Cylinder final : public Shape {
  public:
    Cylinder(double radius, double length, bool open)
        : radius(radius), length(length), open(open) {}

    /// The line's interval inside the closed solid; false if it misses.
    bool Solid(const Ray& r, Boundary* in, Boundary* out) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    double radius, length;
    bool open;
};

/// Roots of |o_xy + t d_xy| = radius for a line (t0 <= t1), by the stable geometric form
/// used for spheres; false if the line misses the infinite cylinder. A line parallel to the
/// axis yields (-inf, inf) when inside.
bool InfiniteCylinderRoots(const Ray& r, double radius, double* t0, double* t1);

}  // namespace snell::render
