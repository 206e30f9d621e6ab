#include "render/csg.h"

#include "render/bvh.h"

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
}

void CsgNode::Spans(const Ray& ray, double tMax, SpanList* out) const {
    out->clear();
    dvec3 invDir(1.0 / ray.d.x, 1.0 / ray.d.y, 1.0 / ray.d.z);
    // Children whose bounds the segment (0, tMax) misses contribute nothing on the segment.
    auto misses = [&](std::size_t i) {
        return childBounded[i] && !IntersectBounds(childBounds[i], ray, invDir, tMax);
    };
    SpanList acc, child, tmp;
    bool first = true;
    for (std::size_t i = 0; i < children.size(); ++i) {
        bool culled = misses(i);
        switch (kind) {
            case CsgKind::Merge:
                if (culled) continue;
                children[i]->Spans(ray, tMax, &child);
                SpanUnion(acc, child, &tmp);
                acc.swap(tmp);
                break;
            case CsgKind::Intersection:
                if (culled) {
                    acc.clear();
                    first = false;
                    i = children.size();  // empty on the segment: nothing can survive
                    continue;
                }
                children[i]->Spans(ray, tMax, &child);
                if (first) {
                    acc.swap(child);
                } else {
                    SpanIntersection(acc, child, &tmp);
                    acc.swap(tmp);
                }
                break;
            case CsgKind::Difference:
                if (i == 0) {
                    if (culled) {
                        i = children.size();
                        continue;
                    }
                    children[0]->Spans(ray, tMax, &acc);
                } else {
                    if (culled || acc.empty()) continue;
                    children[i]->Spans(ray, tMax, &child);
                    SpanComplement(child, &tmp);
                    SpanIntersection(acc, tmp, &child);
                    acc.swap(child);
                }
                break;
        }
        first = false;
        SpanRegularize(ray, &acc);
        if (acc.empty() && kind != CsgKind::Merge) break;
    }
    if (inverse)
        SpanComplement(acc, out);
    else
        out->swap(acc);
}

bool CsgNode::FirstSurface(const Ray& ray, double tMax, bool shadowQuery, Boundary* found) const {
    SpanList spans;
    Spans(ray, tMax, &spans);
    auto usable = [&](const Boundary& b) {
        return b.surface && b.t > 0 && b.t < tMax && !(shadowQuery && b.shape->noShadow);
    };
    for (const Span& s : spans) {
        if (s.in.t >= tMax) break;
        if (usable(s.in)) {
            *found = s.in;
            return true;
        }
        if (usable(s.out)) {
            *found = s.out;
            return true;
        }
    }
    return false;
}

bool CsgNode::Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const {
    Boundary b;
    if (!FirstSurface(ray, hit->t, shadowQuery, &b)) return false;
    hit->t = b.t;
    hit->shape = b.shape;
    hit->part = b.part;
    hit->flip = b.flip;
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
