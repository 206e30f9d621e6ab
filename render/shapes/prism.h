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

/// Sorts crossings (t with their parts) in place; the lists are short.
void SortCrossings(double* t, std::uint32_t* part, int n);

/// The nearest crossing with t in (0, tMax) among those forEach(visit) reports as
/// visit(t, part, w) and `keep(t, part, w)` accepts.
template <class ForEach, class Keep>
bool NearestCrossing(ForEach&& forEach, double tMax, Keep&& keep, double* t,
                     std::uint32_t* part) {
    bool found = false;
    double best = tMax;
    forEach([&](double tt, std::uint32_t p, double w) {
        if (tt > 0 && tt < best && keep(tt, p, w)) {
            best = tt;
            *part = p;
            found = true;
        }
        return true;
    });
    if (found) *t = best;
    return found;
}

/// Up to `max` crossings that forEach(visit) reports, sorted; returns the count.
template <class ForEach>
int SortedCrossings(ForEach&& forEach, double* t, std::uint32_t* part, int max) {
    int n = 0;
    forEach([&](double tt, std::uint32_t p, double) {
        t[n] = tt;
        part[n] = p;
        return ++n < max;
    });
    SortCrossings(t, part, n);
    return n;
}

/// The spans of a solid along a line from its sorted crossings: each piece between two
/// crossings is inside or not by its midpoint, so a crossing found twice (the joint of two
/// pieces) or a grazing touch cannot break the parity. `surface(part)` says which boundaries
/// are visible (not the caps of an open prism).
template <class InsideFn, class SurfaceFn>
void SpansFromCrossings(const Ray& r, const double* t, const std::uint32_t* part, int n,
                        const Shape* shape, InsideFn&& inside, SurfaceFn&& surface,
                        SpanList* out) {
    for (int i = 0; i + 1 < n; ++i) {
        if (!(t[i + 1] > t[i])) continue;
        if (!inside(r(0.5 * (t[i] + t[i + 1])))) continue;
        Boundary in{t[i], shape, part[i], false, surface(part[i])};
        Boundary o{t[i + 1], shape, part[i + 1], false, surface(part[i + 1])};
        AppendSpan(out, in, o);
    }
}

/// The pieces of `points` as POV-Ray's prism and lathe read them: linear (consecutive points),
/// quadratic and cubic (one/two control points around each sub-profile, POV-Ray's
/// interpolating forms) and bezier (four points per piece). Sub-profiles end where a point
/// repeats the sub-profile's first on-curve point. Appends contours to `profile`.
enum class SplineKind { Linear, Quadratic, Cubic, Bezier };
void AddSplineContours(SplineKind kind, const std::vector<dvec2>& points, Profile* profile);

/// The pieces of `points` as POV-Ray's lathe reads them: one open chain (linear: consecutive
/// points; quadratic: a control point first; cubic: one at either end; bezier: four points
/// per piece), appended to `profile` as one contour.
void AddSplineChain(SplineKind kind, const std::vector<dvec2>& points, Profile* profile);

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

/// POV-Ray's polygon: a profile of straight pieces in the local z = 0 plane (even-odd, so
/// sub-polygons make holes). A surface, not a solid; in CSG it bounds the half-space below
/// its plane, as a disc does.
class Polygon final : public Shape {
  public:
    explicit Polygon(const Profile* profile) : profile(profile) {}

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3&) const override { return false; }
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    bool OnProfile(const Ray& r, double t) const {
        return profile->Inside(dvec2(r.o.x + t * r.d.x, r.o.y + t * r.d.y));
    }
    const Profile* profile;
};

}  // namespace snell::render
