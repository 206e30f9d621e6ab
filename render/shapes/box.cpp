#include "render/shapes/box.h"

namespace snell::render {

bool Box::Slabs(const Ray& r, double* tNear, double* tFar, std::uint32_t* nearPart,
                std::uint32_t* farPart) const {
    double t0 = -kInfinity, t1 = kInfinity;
    std::uint32_t p0 = 0, p1 = 0;
    bool constrained = false;
    for (int i = 0; i < 3; ++i) {
        if (r.d[i] == 0) {
            // Parallel to this slab: inside it everywhere or nowhere (no 0 * inf).
            if (r.o[i] < lo[i] || r.o[i] > hi[i]) return false;
            continue;
        }
        constrained = true;
        double inv = 1.0 / r.d[i];
        double ta = (lo[i] - r.o[i]) * inv, tb = (hi[i] - r.o[i]) * inv;
        std::uint32_t pa = 2 * i, pb = 2 * i + 1;
        if (ta > tb) {
            std::swap(ta, tb);
            std::swap(pa, pb);
        }
        if (ta > t0) {
            t0 = ta;
            p0 = pa;
        }
        if (tb < t1) {
            t1 = tb;
            p1 = pb;
        }
    }
    if (!constrained) return false;
    // Conservative comparison (pbrt: tFar grows by 2 gamma(3)) so rays along an edge or through
    // a zero-thickness box are not lost to rounding; the reported t values stay unpadded.
    if (t0 > t1 + 2 * Gamma(3) * std::abs(t1)) return false;
    if (t0 > t1) t0 = t1;
    *tNear = t0;
    *tFar = t1;
    *nearPart = p0;
    *farPart = p1;
    return true;
}

bool Box::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double t0, t1;
    std::uint32_t p0, p1;
    if (!Slabs(r, &t0, &t1, &p0, &p1)) return false;
    if (t0 > 0 && t0 < tMax) {
        *t = t0;
        *part = p0;
        return true;
    }
    if (t1 > 0 && t1 < tMax) {
        *t = t1;
        *part = p1;
        return true;
    }
    return false;
}

void Box::ObjectSpans(const Ray& r, SpanList* out) const {
    double t0, t1;
    std::uint32_t p0, p1;
    if (!Slabs(r, &t0, &t1, &p0, &p1)) return;
    out->push_back(Span{Boundary{t0, this, p0, false, true}, Boundary{t1, this, p1, false, true}});
}

bool Box::ObjectInside(const dvec3& p) const {
    return p.x > lo.x && p.x < hi.x && p.y > lo.y && p.y < hi.y && p.z > lo.z && p.z < hi.z;
}

void Box::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                         LocalGeometry* g) const {
    int axis = static_cast<int>(part / 2);
    bool maxSide = part % 2 == 1;
    dvec3 p = r(t);
    for (int i = 0; i < 3; ++i) p[i] = std::clamp(p[i], lo[i], hi[i]);
    p[axis] = maxSide ? hi[axis] : lo[axis];
    g->p = p;
    g->n = dvec3(0.0);
    g->n[axis] = maxSide ? 1.0 : -1.0;
    for (int i = 0; i < 3; ++i) g->pErr[i] = Gamma(5) * (std::abs(r.o[i]) + std::abs(t * r.d[i]));
    // The face coordinate is exact; one ULP keeps spawned origins strictly off the face.
    g->pErr[axis] = Gamma(1) * std::abs(p[axis]);
    if (derivatives) {
        g->dpdu = dvec3(0.0);
        g->dpdv = dvec3(0.0);
        g->dpdu[(axis + 1) % 3] = 1;
        g->dpdv[(axis + 2) % 3] = 1;
    }
}

}  // namespace snell::render
