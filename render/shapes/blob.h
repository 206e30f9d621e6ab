#pragma once

#include "render/shape.h"
#include "scene/scene.h"

#include <vector>

namespace snell::render {

/// POV-Ray's blob: the solid where the summed field of the components exceeds the threshold.
/// A sphere component of radius r and strength s adds s (1 - d^2 / r^2)^2 within distance r
/// of its centre; a cylinder component the same with d the distance to its axis segment
/// (hemispherical ends). Along a ray each component's field is a quartic in t on a few
/// intervals (where the ray is inside its sphere, body or caps), so the field is a piecewise
/// quartic: on each piece between consecutive interval ends the active quartics are summed and
/// the real roots isolated (render/polynomial.h) — exact up to rounding, no stepping.
class Blob final : public Shape {
  public:
    explicit Blob(const scene::Blob& b);

    /// Crossings of the field with the threshold along the line (t of `r`), sorted; at most
    /// `max`.
    int Crossings(const Ray& r, double tMin, double tMax, double* t, int max) const;
    double Field(const dvec3& p) const;
    dvec3 FieldGradient(const dvec3& p) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    struct Component {
        bool cylinder;
        dvec3 a, axis;  ///< centre or base; unit axis (cylinder)
        double length;  ///< cylinder
        double radius, strength;
    };
    /// One interval of the line where a component's field is one quartic.
    struct Piece {
        double t0, t1;
        double q[5];
    };
    void Pieces(const Component& c, const Ray& r, std::vector<Piece>* out) const;
    std::vector<Component> components;
    double threshold;
    Bounds3 bounds;
};

}  // namespace snell::render
