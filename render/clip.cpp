#include "render/clip.h"

#include "render/slab_test.h"

namespace snell::render {

ClippedPrimitive::ClippedPrimitive(const Primitive* inner, const Primitive* clip)
    : inner(inner), clip(clip) {
    bounds = Intersection(inner->Bounds(), clip->Bounds());
    bounded = bounds.IsFinite();
}

bool ClippedPrimitive::FirstSurface(const Ray& ray, double tMax, bool shadowQuery,
                                    Boundary* found) const {
    if (bounded && !SlabTest(ray).Hits(bounds, tMax)) return false;
    SpanList own, kept;
    inner->Spans(ray, tMax, &own);
    if (own.empty()) return false;
    clip->Spans(ray, tMax, &kept);
    auto insideClip = [&](double t) {
        for (const Span& s : kept)
            if (s.in.t <= t && t <= s.out.t) return true;
        return false;
    };
    return FirstVisibleBoundary(own, ray, tMax, shadowQuery,
                                [&](const Boundary& b) { return insideClip(b.t); }, found);
}

bool ClippedPrimitive::Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const {
    Boundary b;
    if (!FirstSurface(ray, hit->t, shadowQuery, &b)) return false;
    SetHit(b, hit);
    return true;
}

bool ClippedPrimitive::IntersectP(const Ray& ray) const {
    Boundary b;
    return FirstSurface(ray, ray.tMax, true, &b);
}

void ClippedPrimitive::Spans(const Ray& ray, double tMax, SpanList* out) const {
    out->clear();
    SpanList own, kept;
    inner->Spans(ray, tMax, &own);
    if (own.empty()) return;
    clip->Spans(ray, tMax, &kept);
    // The clip's own faces are where the solid is cut open, not surfaces.
    for (Span& s : kept) s.in.surface = s.out.surface = false;
    SpanIntersection(own, kept, out);
}

bool ClippedPrimitive::Inside(const dvec3& p) const { return inner->Inside(p) && clip->Inside(p); }

}  // namespace snell::render
