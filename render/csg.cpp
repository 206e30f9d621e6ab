#include "render/csg.h"

#include "render/slab_test.h"

namespace snell::render {

CsgNode::CsgNode(CsgKind kind, std::vector<const Primitive*> kids, bool inverse)
    : kind(kind), inverse(inverse), children(std::move(kids)) {
    childBounds.reserve(children.size());
    for (const Primitive* c : children) {
        childBounds.push_back(c->Bounds());
        childBounded.push_back(childBounds.back().IsFinite());
    }
    Bounds3 b;
    switch (kind) {
        case CsgKind::Merge:
            for (const Bounds3& cb : childBounds) b.Extend(cb);
            break;
        case CsgKind::Intersection:
            b = Bounds3::Infinite();
            for (const Bounds3& cb : childBounds) b = Intersection(b, cb);
            break;
        case CsgKind::Difference:
            if (!childBounds.empty()) b = childBounds[0];
            break;
    }
    bounds = inverse ? Bounds3::Infinite() : b;
    bounded = bounds.IsFinite();
}

void CsgNode::Spans(const Ray& ray, double tMax, SpanList* out) const {
    out->clear();
    SlabTest slabs(ray);
    // Children whose bounds the segment (0, tMax) misses contribute nothing on the segment.
    auto misses = [&](std::size_t i) {
        return childBounded[i] && !slabs.Hits(childBounds[i], tMax);
    };
    // The accumulated spans and two scratch lists, exchanged by pointer.
    SpanList lists[3];
    SpanList* acc = &lists[0];
    SpanList* child = &lists[1];
    SpanList* tmp = &lists[2];
    bool first = true;
    for (std::size_t i = 0; i < children.size(); ++i) {
        bool culled = misses(i);
        switch (kind) {
            case CsgKind::Merge:
                if (culled) continue;
                children[i]->Spans(ray, tMax, child);
                if (acc->empty()) {
                    std::swap(acc, child);
                } else {
                    SpanUnion(*acc, *child, tmp);
                    std::swap(acc, tmp);
                }
                break;
            case CsgKind::Intersection:
                if (culled) {
                    acc->clear();
                    first = false;
                    i = children.size();  // empty on the segment: nothing can survive
                    continue;
                }
                children[i]->Spans(ray, tMax, child);
                if (first) {
                    std::swap(acc, child);
                } else {
                    SpanIntersection(*acc, *child, tmp);
                    std::swap(acc, tmp);
                }
                break;
            case CsgKind::Difference:
                if (i == 0) {
                    if (culled) {
                        i = children.size();
                        continue;
                    }
                    children[0]->Spans(ray, tMax, acc);
                } else {
                    if (culled || acc->empty()) continue;
                    children[i]->Spans(ray, tMax, child);
                    SpanComplement(*child, tmp);
                    SpanIntersection(*acc, *tmp, child);
                    std::swap(acc, child);
                }
                break;
        }
        first = false;
        SpanRegularize(ray, acc);
        if (acc->empty() && kind != CsgKind::Merge) break;
    }
    if (inverse)
        SpanComplement(*acc, out);
    else
        out->swap(*acc);
}

bool CsgNode::FirstSurface(const Ray& ray, double tMax, bool shadowQuery, Boundary* found) const {
    // The aggregate tests its primitives without their bounds (a BVH leaf holds several):
    // a ray that misses the node's conservative bounds on (0, tMax) meets none of its
    // surfaces there, so it skips the span algebra altogether.
    if (bounded && !SlabTest(ray).Hits(bounds, tMax)) return false;
    SpanList spans;
    Spans(ray, tMax, &spans);
    return FirstVisibleBoundary(spans, ray, tMax, shadowQuery, [](const Boundary&) { return true; },
                                found);
}

bool CsgNode::Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const {
    Boundary b;
    if (!FirstSurface(ray, hit->t, shadowQuery, &b)) return false;
    SetHit(b, hit);
    return true;
}

bool CsgNode::IntersectP(const Ray& ray) const {
    Boundary b;
    return FirstSurface(ray, ray.tMax, true, &b);
}

bool CsgNode::Inside(const dvec3& p) const {
    bool in = false;
    switch (kind) {
        case CsgKind::Merge:
            for (const Primitive* c : children)
                if (c->Inside(p)) {
                    in = true;
                    break;
                }
            break;
        case CsgKind::Intersection:
            in = !children.empty();
            for (const Primitive* c : children)
                if (!c->Inside(p)) {
                    in = false;
                    break;
                }
            break;
        case CsgKind::Difference:
            in = !children.empty() && children[0]->Inside(p);
            for (std::size_t i = 1; in && i < children.size(); ++i)
                if (children[i]->Inside(p)) in = false;
            break;
    }
    return in != inverse;
}

}  // namespace snell::render
