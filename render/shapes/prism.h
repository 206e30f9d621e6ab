#pragma once

#include "render/shape.h"

#include <glm/vec2.hpp>

#include <vector>

namespace snell::render {

using glm::dvec2;

/// One piece of a closed profile: p(w) = ((a w + b) w + c) w + d for w in [0, 1], from `start`
/// (= d) to `end`. The exact end points are kept apart from the coefficients so that
/// neighbouring pieces classify their shared point identically (no crack between them).
struct ProfileSegment {
    dvec2 a{0.0}, b{0.0}, c{0.0}, d{0.0};
    dvec2 start{0.0}, end{0.0};
    dvec2 lo{0.0}, hi{0.0};  ///< bounding rectangle of the piece
    int degree = 1;
    /// +1 or -1: turns (p'_v, -p'_u) into the solid's outward normal (contour orientation
    /// and hole nesting, worked out when the profile is made).
    double outward = 1.0;

    /// The piece from `start` to `end` with the given cubic, quadratic and linear terms.
    static ProfileSegment Make(dvec2 a, dvec2 b, dvec2 c, dvec2 start, dvec2 end) {
        ProfileSegment s;
        s.a = a;
        s.b = b;
        s.c = c;
        s.d = s.start = start;
        s.end = end;
        return s;
    }

    dvec2 At(double w) const { return ((a * w + b) * w + c) * w + d; }
    dvec2 Tangent(double w) const { return (3.0 * a * w + 2.0 * b) * w + c; }
};

/// A closed planar profile made of polynomial pieces, with the even-odd rule for its inside
/// (POV-Ray's prism and TrueType glyph rule: nested contours make holes).
class Profile {
  public:
    /// Adds one closed contour (its pieces in order, the last ending where the first starts).
    void AddContour(std::vector<ProfileSegment> pieces);
    /// Works out each contour's outward side; call once after the last AddContour.
    void Finish();

    /// Whether (u, v) is inside by the even-odd rule.
    bool Inside(const dvec2& q) const;
    const std::vector<ProfileSegment>& Segments() const { return segments; }
    dvec2 Lo() const { return lo; }
    dvec2 Hi() const { return hi; }
    bool Empty() const { return segments.empty(); }
    /// Largest coordinate magnitude of the profile (for error bounds).
    double Scale() const { return scale; }

  private:
    std::vector<ProfileSegment> segments;
    std::vector<std::size_t> contourStarts;
    dvec2 lo{kInfinity}, hi{-kInfinity};
    double scale = 0.0;
};

/// The pieces of `points` as POV-Ray's prism and lathe read them: linear (consecutive points),
/// quadratic and cubic (one/two control points around each sub-profile, POV-Ray's
/// interpolating forms) and bezier (four points per piece). Sub-profiles end where a point
/// repeats the sub-profile's first on-curve point. Appends contours to `profile`.
enum class SplineKind { Linear, Quadratic, Cubic, Bezier };
void AddSplineContours(SplineKind kind, const std::vector<dvec2>& points, Profile* profile);

/// POV-Ray's prism: a profile in the xz plane (u = x, v = z) swept along y between two
/// heights, either straight (linear sweep) or scaled by y towards the apex at the origin
/// (conic sweep). Open prisms have no caps. Also the solid of one TrueType glyph (under a
/// map that swaps y and z). Crossings of the ray's line with each piece are found on its
/// monotone parts, with the sign at the shared end points computed from the exact points,
/// so rays through the joint of two pieces never slip between them.
class Prism final : public Shape {
  public:
    Prism(const Profile* profile, double height1, double height2, bool conic, bool open);

    /// Every crossing of the line with the surface (t sorted, parts: 0 bottom cap, 1 top
    /// cap, 2 + i piece i). Returns the count written (at most `max`).
    int Crossings(const Ray& r, double* t, std::uint32_t* part, int max) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    /// Visits each crossing (t, part, w) of the line with the surface; stops if visit
    /// returns false.
    template <class Visit>
    void ForEachCrossing(const Ray& r, Visit&& visit) const;
    /// Whether the profile point of a height-y ray point at t lies within the heights.
    bool WithinHeights(double y) const;

    const Profile* profile;
    double yLo, yHi;  ///< the heights, ordered
    bool conic, open;
};

}  // namespace snell::render
