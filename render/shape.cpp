#include "render/shape.h"

namespace snell::render {

Bounds3 Shape::Bounds() const {
    if (inverse) return Bounds3::Infinite();
    Bounds3 b = ObjectBounds();
    return worldFromObject ? worldFromObject->MapBounds(b) : b;
}

bool Shape::Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const {
    if ((shadowQuery && noShadow) || (hiddenFrom & ray.hidden)) return false;
    double t;
    std::uint32_t part;
    // Most shapes have their transform folded in: no copy of the ray for them.
    bool found = worldFromObject
                     ? ObjectIntersect(worldFromObject->InverseRay(ray), hit->t, &t, &part)
                     : ObjectIntersect(ray, hit->t, &t, &part);
    if (!found) return false;
    hit->t = t;
    hit->shape = this;
    hit->part = part;
    hit->flip = inverse;
    return true;
}

bool Shape::IntersectP(const Ray& ray) const {
    if (noShadow) return false;
    return worldFromObject ? ObjectIntersectP(worldFromObject->InverseRay(ray), ray.tMax)
                           : ObjectIntersectP(ray, ray.tMax);
}

bool Shape::ObjectIntersectP(const Ray& r, double tMax) const {
    double t;
    std::uint32_t part;
    return ObjectIntersect(r, tMax, &t, &part);
}

void Shape::Spans(const Ray& ray, double /*tMax*/, SpanList* out) const {
    out->clear();
    if (!inverse) {
        ObjectSpans(ToObject(ray), out);
        return;
    }
    SpanList own;
    ObjectSpans(ToObject(ray), &own);
    SpanComplement(own, out);
}

bool Shape::Inside(const dvec3& p) const {
    dvec3 q = worldFromObject ? worldFromObject->InversePoint(p) : p;
    return ObjectInside(q) != inverse;
}

SurfaceInteraction Shape::Interact(const Ray& ray, const Hit& hit, bool derivatives) const {
    LocalGeometry g;
    ObjectGeometry(ToObject(ray), hit.t, hit.part, derivatives, &g);
    SurfaceInteraction si;
    dvec3 n;
    if (worldFromObject) {
        si.p = worldFromObject->Point(g.p);
        si.pErr = worldFromObject->PointError(g.p, g.pErr);
        n = worldFromObject->Normal(g.n);
        if (derivatives) {
            si.dpdu = worldFromObject->Vector(g.dpdu);
            si.dpdv = worldFromObject->Vector(g.dpdv);
            si.dndu = worldFromObject->Normal(g.dndu);
            si.dndv = worldFromObject->Normal(g.dndv);
        }
    } else {
        si.p = g.p;
        si.pErr = g.pErr;
        n = g.n;
        if (derivatives) {
            si.dpdu = g.dpdu;
            si.dpdv = g.dpdv;
            si.dndu = g.dndu;
            si.dndv = g.dndv;
        }
    }
    double len = glm::length(n);
    if (!(len > 0) || !std::isfinite(len)) {
        // Degenerate normal (cone apex, torus axis): face the ray, which shades sanely.
        double dl = glm::length(ray.d);
        n = dl > 0 ? -ray.d / dl : dvec3(0, 0, 1);
        len = 1.0;
    }
    si.n = n / len;
    if (derivatives) {
        // The unit normal's derivative: the unnormalised one minus its normal component.
        si.dndu = (si.dndu - glm::dot(si.dndu, si.n) * si.n) / len;
        si.dndv = (si.dndv - glm::dot(si.dndv, si.n) * si.n) / len;
        si.hasDerivatives = true;
    }
    if (hit.flip) {
        si.n = -si.n;
        si.dndu = -si.dndu;
        si.dndv = -si.dndv;
    }
    si.t = hit.t;
    si.shape = this;
    return si;
}

void FlatFaceGeometry(const Ray& r, double t, bool derivatives, LocalGeometry* g) {
    dvec3 p = r(t);
    p.z = 0;
    g->p = p;
    g->n = dvec3(0, 0, 1);
    g->pErr = dvec3(Gamma(5) * (std::abs(r.o.x) + std::abs(t * r.d.x)),
                    Gamma(5) * (std::abs(r.o.y) + std::abs(t * r.d.y)), 0.0);
    if (derivatives) {
        g->dpdu = dvec3(1, 0, 0);
        g->dpdv = dvec3(0, 1, 0);
    }
}

// ------------------------------------------------------------------------------ span algebra

void SpanUnion(const SpanList& a, const SpanList& b, SpanList* out) {
    out->clear();
    std::size_t i = 0, j = 0;
    bool open = false;
    Span cur;
    while (i < a.size() || j < b.size()) {
        const Span& s =
            (j >= b.size() || (i < a.size() && a[i].in.t <= b[j].in.t)) ? a[i++] : b[j++];
        if (!open) {
            cur = s;
            open = true;
        } else if (s.in.t <= cur.out.t) {
            if (s.out.t > cur.out.t) cur.out = s.out;
        } else {
            out->push_back(cur);
            cur = s;
        }
    }
    if (open) out->push_back(cur);
}

void SpanIntersection(const SpanList& a, const SpanList& b, SpanList* out) {
    out->clear();
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const Boundary& lo = a[i].in.t >= b[j].in.t ? a[i].in : b[j].in;
        const Boundary& hi = a[i].out.t <= b[j].out.t ? a[i].out : b[j].out;
        if (lo.t <= hi.t) out->push_back(Span{lo, hi});
        if (a[i].out.t <= b[j].out.t)
            ++i;
        else
            ++j;
    }
}

void SpanComplement(const SpanList& a, SpanList* out) {
    out->clear();
    Boundary prev;
    prev.t = -kInfinity;
    for (const Span& s : a) {
        Boundary in = s.in;
        in.flip = !in.flip;
        if (prev.t < in.t) out->push_back(Span{prev, in});
        prev = s.out;
        prev.flip = !prev.flip;
    }
    if (prev.t < kInfinity) {
        Boundary end;
        end.t = kInfinity;
        out->push_back(Span{prev, end});
    }
}

void SpanRegularize(const Ray& ray, SpanList* spans) {
    if (spans->empty()) return;
    double dirScale = MaxAbsComponent(ray.d);
    double originScale = dirScale > 0 ? MaxAbsComponent(ray.o) / dirScale : 0.0;
    // Rounding uncertainty of a hit's t: a few hundred ULPs of the hit point's magnitude.
    auto tolerance = [&](double t) { return 512 * kMachineEpsilon * (originScale + std::abs(t)); };
    SpanList& s = *spans;
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (n > 0 && std::isfinite(s[i].in.t) && std::isfinite(s[n - 1].out.t) &&
            s[i].in.t - s[n - 1].out.t <= tolerance(s[i].in.t)) {
            // A gap of rounding size between two members: close it, so coincident faces of
            // touching solids leave no seam.
            if (s[i].out.t > s[n - 1].out.t) s[n - 1].out = s[i].out;
            continue;
        }
        s[n++] = s[i];
    }
    std::size_t m = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Span& sp = s[i];
        bool finite = std::isfinite(sp.in.t) && std::isfinite(sp.out.t);
        // A sliver of rounding size (a face shared by a solid and the one cut from it).
        if (finite && sp.out.t - sp.in.t <= tolerance(sp.in.t)) continue;
        s[m++] = sp;
    }
    s.truncate(m);
}

bool NearestSurface(const Boundary& in, const Boundary& out, double tMax, double* t,
                    std::uint32_t* part) {
    for (const Boundary* b : {&in, &out}) {
        if (b->surface && b->t > 0 && b->t < tMax) {
            *t = b->t;
            *part = b->part;
            return true;
        }
    }
    return false;
}

}  // namespace snell::render
