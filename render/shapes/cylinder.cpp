#include "render/shapes/cylinder.h"

namespace snell::render {

bool InfiniteCylinderRoots(const Ray& r, double radius, double* t0, double* t1) {
    double a = r.d.x * r.d.x + r.d.y * r.d.y;
    double c = std::fma(-radius, radius, r.o.x * r.o.x + r.o.y * r.o.y);
    if (!(a > 0)) {
        if (c >= 0) return false;
        *t0 = -kInfinity;
        *t1 = kInfinity;
        return true;
    }
    double dl = std::sqrt(a);
    double ux = r.d.x / dl, uy = r.d.y / dl;
    double b = r.o.x * ux + r.o.y * uy;
    double px = r.o.x - b * ux, py = r.o.y - b * uy;
    double disc = DifferenceOfProducts(radius, radius, 1.0, px * px + py * py);
    if (disc < 0) return false;
    double q = b > 0 ? -(b + std::sqrt(disc)) : (std::sqrt(disc) - b);
    double s0 = 0, s1 = 0;
    if (q != 0) {
        s0 = c / q;
        s1 = q;
        if (s0 > s1) std::swap(s0, s1);
    }
    *t0 = s0 / dl;
    *t1 = s1 / dl;
    return true;
}

bool Cylinder::Solid(const Ray& r, Boundary* in, Boundary* out) const {
    double ts0, ts1;
    if (!InfiniteCylinderRoots(r, radius, &ts0, &ts1)) return false;
    double tz0, tz1;
    std::uint32_t pz0 = 1, pz1 = 2;
    if (r.d.z == 0) {
        if (r.o.z < 0 || r.o.z > length) return false;
        tz0 = -kInfinity;
        tz1 = kInfinity;
    } else {
        tz0 = -r.o.z / r.d.z;
        tz1 = (length - r.o.z) / r.d.z;
        if (tz0 > tz1) {
            std::swap(tz0, tz1);
            std::swap(pz0, pz1);
        }
    }
    bool sideIn = ts0 >= tz0, sideOut = ts1 <= tz1;
    double tIn = sideIn ? ts0 : tz0, tOut = sideOut ? ts1 : tz1;
    if (tIn > tOut) return false;
    std::uint32_t partIn = sideIn ? 0 : pz0, partOut = sideOut ? 0 : pz1;
    auto isSurface = [&](std::uint32_t part, double t) {
        return std::isfinite(t) && (part == 0 || !open);
    };
    *in = Boundary{tIn, this, partIn, false, isSurface(partIn, tIn)};
    *out = Boundary{tOut, this, partOut, false, isSurface(partOut, tOut)};
    return true;
}

Bounds3 Cylinder::ObjectBounds() const {
    return Bounds3(dvec3(-radius, -radius, 0), dvec3(radius, radius, length)).Padded(Gamma(2));
}

bool Cylinder::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    Boundary in, out;
    return Solid(r, &in, &out) && NearestSurface(in, out, tMax, t, part);
}

void Cylinder::ObjectSpans(const Ray& r, SpanList* out) const {
    Boundary in, o;
    if (Solid(r, &in, &o)) out->push_back(Span{in, o});
}

bool Cylinder::ObjectInside(const dvec3& p) const {
    return p.x * p.x + p.y * p.y < radius * radius && p.z > 0 && p.z < length;
}

void Cylinder::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                              LocalGeometry* g) const {
    dvec3 p = r(t);
    if (part == 0) {
        double rr = std::sqrt(p.x * p.x + p.y * p.y);
        if (rr > 0) {
            p.x *= radius / rr;
            p.y *= radius / rr;
        }
        p.z = std::clamp(p.z, 0.0, length);
        g->n = dvec3(p.x, p.y, 0) / radius;
        g->pErr = Gamma(6) * dvec3(radius, radius, std::abs(p.z) + std::abs(r.o.z));
        if (derivatives) {
            g->dpdu = dvec3(-g->n.y, g->n.x, 0);
            g->dpdv = dvec3(0, 0, 1);
            g->dndu = g->dpdu / radius;
            g->dndv = dvec3(0.0);
        }
    } else {
        p.z = part == 1 ? 0.0 : length;
        g->n = dvec3(0, 0, part == 1 ? -1.0 : 1.0);
        g->pErr =
            dvec3(Gamma(5) * (std::abs(r.o.x) + std::abs(t * r.d.x)),
                  Gamma(5) * (std::abs(r.o.y) + std::abs(t * r.d.y)), Gamma(1) * std::abs(p.z));
        if (derivatives) {
            g->dpdu = dvec3(1, 0, 0);
            g->dpdv = dvec3(0, 1, 0);
        }
    }
    g->p = p;
}

}  // namespace snell::render
