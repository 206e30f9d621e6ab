#pragma once

#include "render/shapes/prism.h"

#include <vector>

namespace snell::render {

/// POV-Ray's lathe: a profile in the (r, y) half-plane (u = r, v = y) turned around the y
/// axis; the solid is where (distance from the axis, y) is inside the profile by the
/// even-odd rule, as POV-Ray decides it. Each piece meets the ray in a polynomial of twice
/// its degree (up to 6), solved on monotone parts with the signs at shared end points taken
/// from the exact points.
class Lathe final : public Shape {
  public:
    explicit Lathe(const Profile* profile) : profile(profile) {}

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    template <class Visit>
    void ForEachCrossing(const Ray& r, Visit&& visit) const;
    const Profile* profile;
};

/// One piece of a surface of revolution: r^2 = f(s) for y = y1 + s (y2 - y1), s in [0, 1].
struct SorSegment {
    double y1 = 0, y2 = 1;
    double c[4] = {0, 0, 0, 0};  ///< f(s) = c0 + c1 s + c2 s^2 + c3 s^3
    double f1 = 0, f2 = 0;       ///< r^2 at y1 and y2, from the points themselves
};

/// POV-Ray's sor: r^2 a cubic in y between consecutive points (Hermite, with slopes from the
/// neighbouring points), closed by a base and a cap disc unless open.
class Sor final : public Shape {
  public:
    /// `points` as written (the first and last only shape the end slopes); y increasing.
    Sor(const std::vector<dvec2>& points, bool open);

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    template <class Visit>
    void ForEachCrossing(const Ray& r, Visit&& visit) const;
    std::vector<SorSegment> segments;
    double rMax = 0, baseR2 = 0, capR2 = 0;
    bool open;
};

}  // namespace snell::render
