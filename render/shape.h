#pragma once

#include "render/affine.h"
#include "render/inline_vector.h"
#include "render/interaction.h"
#include "render/math.h"
#include "render/ray.h"

#include <cstdint>

namespace snell::render {

class Shape;

/// The closest hit found so far: t bounds the search (hits must have t < hit.t).
struct Hit {
    double t = kInfinity;
    const Shape* shape = nullptr;
    std::uint32_t part = 0;  ///< which face/patch of the shape (box face, cylinder cap, ...)
    bool flip = false;       ///< the solid's outward normal is the shape's inward one
};

/// One end of an interval along a ray where a solid is inside. `surface` is false for ends
/// that are not a visible surface: infinite ends, the open ends of open cylinders, the parts
/// of a disc's plane outside the disc.
struct Boundary {
    double t = 0.0;
    const Shape* shape = nullptr;
    std::uint32_t part = 0;
    bool flip = false;
    bool surface = false;
};

/// An interval [in.t, out.t] of the ray inside a solid.
struct Span {
    Boundary in, out;
};

/// Sorted, disjoint spans along the whole line of a ray (t from -inf to +inf).
using SpanList = InlineVector<Span, 6>;

/// Appends [in, o] to spans found in order along the ray, joining it to the last one when they
/// touch (a root shared by two inside pieces is no boundary).
inline void AppendSpan(SpanList* out, const Boundary& in, const Boundary& o) {
    if (!out->empty() && out->back().out.t == in.t)
        out->back().out = o;
    else
        out->push_back(Span{in, o});
}

/// Anything the aggregate or a CSG node can hold: a leaf shape or a CSG node. All queries
/// take world-space rays; t is the world ray's parameter everywhere, so children of a CSG
/// node with different transforms produce comparable spans.
class Primitive {
  public:
    virtual ~Primitive() = default;
    /// World bounds of the solid (half-spaces of axis-aligned planes are half-infinite).
    virtual Bounds3 Bounds() const = 0;
    /// Closest hit with t in (0, hit->t); updates *hit. Shadow queries skip `no_shadow`.
    virtual bool Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const = 0;
    /// Any shadow-casting hit with t in (0, ray.tMax).
    virtual bool IntersectP(const Ray& ray) const = 0;
    /// Where along the ray's line the point is inside the solid. Exact on (0, tMax); parts of
    /// the line outside that segment may be left out (bounding-box culling of CSG children).
    virtual void Spans(const Ray& ray, double tMax, SpanList* out) const = 0;
    /// Whether a world point is strictly inside the solid (POV-Ray's Inside()).
    virtual bool Inside(const dvec3& p) const = 0;
};

/// A leaf primitive: an analytic shape in its own coordinates under an optional affine map.
/// Derived classes implement the object-space queries; this base maps rays, points, normals
/// and error bounds, and applies `inverse`.
class Shape : public Primitive {
  public:
    /// World from object; null for shapes whose transform was folded into their parameters.
    const Affine* worldFromObject = nullptr;
    std::uint32_t material = 0;    ///< index into the tracer's material table
    std::uint32_t interiorId = 0;  ///< identity of the object's interior (POV-Ray's stack)
    bool inverse = false;
    bool noShadow = false;
    /// no_image / no_reflection: the rays (Ray::hidden) that pass through this leaf.
    static constexpr std::uint8_t kHiddenFromCamera = 1, kHiddenFromReflection = 2;
    std::uint8_t hiddenFrom = 0;
    bool doubleIlluminate = false;  ///< lit from behind as well
    /// The top-level scene object (1-based, in scene order) this leaf belongs to: the object
    /// id AOV and trace-pixel name it. Fits the padding after the flags.
    std::uint32_t objectId = 0;

    Bounds3 Bounds() const final;
    bool Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const final;
    bool IntersectP(const Ray& ray) const final;
    void Spans(const Ray& ray, double tMax, SpanList* out) const final;
    bool Inside(const dvec3& p) const final;
    /// The world-space interaction of a hit found on this shape (hit.shape == this).
    SurfaceInteraction Interact(const Ray& ray, const Hit& hit, bool derivatives) const;

  protected:
    virtual Bounds3 ObjectBounds() const = 0;
    /// Closest hit with t in (0, tMax) of an object-space ray.
    virtual bool ObjectIntersect(const Ray& r, double tMax, double* t,
                                 std::uint32_t* part) const = 0;
    virtual bool ObjectIntersectP(const Ray& r, double tMax) const;
    /// The object-space solid's spans on the whole line (boundaries name `this`).
    virtual void ObjectSpans(const Ray& r, SpanList* out) const = 0;
    virtual bool ObjectInside(const dvec3& p) const = 0;
    virtual void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                                LocalGeometry* g) const = 0;

    Ray ToObject(const Ray& r) const {
        return worldFromObject ? worldFromObject->InverseRay(r) : r;
    }
};

/// The first boundary of sorted spans that a closest-hit (or shadow) query sees: a surface with
/// t in (0, tMax), casting shadows if `shadowQuery`, not hidden from this ray, and accepted by
/// `keep` (CSG and clipped_by share it).
template <class Keep>
bool FirstVisibleBoundary(const SpanList& spans, const Ray& ray, double tMax, bool shadowQuery,
                          Keep&& keep, Boundary* found) {
    auto usable = [&](const Boundary& b) {
        return b.surface && b.t > 0 && b.t < tMax && !(shadowQuery && b.shape->noShadow) &&
               !(b.shape->hiddenFrom & ray.hidden) && keep(b);
    };
    for (const Span& s : spans) {
        if (s.in.t >= tMax) break;
        for (const Boundary* b : {&s.in, &s.out}) {
            if (usable(*b)) {
                *found = *b;
                return true;
            }
        }
    }
    return false;
}

/// Flat surfaces in their local z = 0 plane (disc, polygon): the spans of the half-space
/// below, the face visible where onFace(t); and the geometry of a hit on the face.
template <class OnFace>
void FlatFaceSpans(const Ray& r, const Shape* shape, OnFace&& onFace, SpanList* out) {
    Boundary lo{-kInfinity, shape, 0, false, false}, hi{kInfinity, shape, 0, false, false};
    if (r.d.z == 0) {
        if (r.o.z < 0) out->push_back(Span{lo, hi});
        return;
    }
    double tHit = -r.o.z / r.d.z;
    Boundary face{tHit, shape, 0, false, onFace(tHit)};
    out->push_back(r.d.z > 0 ? Span{lo, face} : Span{face, hi});
}
void FlatFaceGeometry(const Ray& r, double t, bool derivatives, LocalGeometry* g);

/// The hit a boundary stands for.
inline void SetHit(const Boundary& b, Hit* hit) {
    hit->t = b.t;
    hit->shape = b.shape;
    hit->part = b.part;
    hit->flip = b.flip;
}

/// Span algebra for CSG, on sorted disjoint lists over the whole line.
/// The nearer of a solid's two boundaries that is a visible surface with 0 < t < tMax: the
/// closest hit of a convex solid (cylinder, cone) from its entry and exit. False if none.
bool NearestSurface(const Boundary& in, const Boundary& out, double tMax, double* t,
                    std::uint32_t* part);
void SpanUnion(const SpanList& a, const SpanList& b, SpanList* out);
void SpanIntersection(const SpanList& a, const SpanList& b, SpanList* out);
/// The complement; normals of all boundaries flip (the outside becomes the solid).
void SpanComplement(const SpanList& a, SpanList* out);
/// Regularised set operations: drops slivers and closes gaps no longer than the rounding
/// uncertainty of t along this ray (coincident faces of CSG members).
void SpanRegularize(const Ray& ray, SpanList* spans);

}  // namespace snell::render
