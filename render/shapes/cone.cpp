#include "render/shapes/cone.h"

#include <array>

namespace snell::render {

bool Cone::InsideSide(const dvec3& p) const {
    double rz = RadiusAt(p.z);
    return rz > 0 && p.x * p.x + p.y * p.y < rz * rz;
}

bool Cone::Solid(const Ray& r, Boundary* in, Boundary* out) const {
    // Slab of the caps.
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
    // Side: x^2 + y^2 = (h + k dz t)^2 with h the radius at the origin's height.
    double h = RadiusAt(r.o.z), k = slope;
    double a = r.d.x * r.d.x + r.d.y * r.d.y - k * k * r.d.z * r.d.z;
    double b = r.o.x * r.d.x + r.o.y * r.d.y - k * r.d.z * h;
    double c = r.o.x * r.o.x + r.o.y * r.o.y - h * h;
    std::array<double, 4> cuts;
    std::array<std::uint32_t, 4> parts;
    int n = 0;
    cuts[n] = tz0;
    parts[n++] = pz0;
    auto addRoot = [&](double t) {
        if (t > tz0 && t < tz1 && std::isfinite(t)) {
            cuts[n] = t;
            parts[n++] = 0;
        }
    };
    if (a != 0) {
        double disc = DifferenceOfProducts(b, b, a, c);
        if (disc >= 0) {
            double q = -(b + std::copysign(std::sqrt(disc), b));
            double ta = q / a, tb = q != 0 ? c / q : ta;
            if (ta > tb) std::swap(ta, tb);
            addRoot(ta);
            addRoot(tb);
        }
    } else if (b != 0) {
        addRoot(-c / (2 * b));
    }
    cuts[n] = tz1;
    parts[n++] = pz1;
    // The truncated cone is convex: exactly one run of sub-intervals is inside. Classify each
    // sub-interval by its midpoint, far from the boundaries where rounding decides.
    int first = -1, last = -1;
    for (int i = 0; i + 1 < n; ++i) {
        double lo = cuts[i], hi = cuts[i + 1];
        double mid;
        if (std::isfinite(lo) && std::isfinite(hi))
            mid = 0.5 * (lo + hi);
        else if (std::isfinite(lo))
            mid = lo + 1 + std::abs(lo);
        else if (std::isfinite(hi))
            mid = hi - 1 - std::abs(hi);
        else
            mid = 0;
        if (InsideSide(r(mid))) {
            if (first < 0) first = i;
            last = i + 1;
        } else if (first >= 0) {
            break;
        }
    }
    if (first < 0) return false;
    auto surface = [&](std::uint32_t part, double t) {
        if (!std::isfinite(t)) return false;
        if (part == 0) return true;
        return !open && (part == 1 ? r0 : r1) > 0;
    };
    *in = Boundary{cuts[first], this, parts[first], false, surface(parts[first], cuts[first])};
    *out = Boundary{cuts[last], this, parts[last], false, surface(parts[last], cuts[last])};
    return true;
}

Bounds3 Cone::ObjectBounds() const {
    double rm = std::max(r0, r1);
    return Bounds3(dvec3(-rm, -rm, 0), dvec3(rm, rm, length)).Padded(Gamma(2));
}

bool Cone::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    Boundary in, out;
    return Solid(r, &in, &out) && NearestSurface(in, out, tMax, t, part);
}

void Cone::ObjectSpans(const Ray& r, SpanList* out) const {
    Boundary in, o;
    if (Solid(r, &in, &o)) out->push_back(Span{in, o});
}

bool Cone::ObjectInside(const dvec3& p) const { return p.z > 0 && p.z < length && InsideSide(p); }

void Cone::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                          LocalGeometry* g) const {
    dvec3 p = r(t);
    double rm = std::max(r0, r1);
    if (part == 0) {
        p.z = std::clamp(p.z, 0.0, length);
        double rz = std::max(0.0, RadiusAt(p.z));
        double rr = std::sqrt(p.x * p.x + p.y * p.y);
        if (rr > 0) {
            p.x *= rz / rr;
            p.y *= rz / rr;
        }
        // Gradient of x^2 + y^2 - r(z)^2 (halved).
        g->n = dvec3(p.x, p.y, -slope * rz);
        g->pErr =
            Gamma(8) * dvec3(rm + std::abs(p.x), rm + std::abs(p.y), length + std::abs(r.o.z));
        if (derivatives && rz > 0) {
            dvec3 radial = rr > 0 ? dvec3(p.x, p.y, 0) / rz : dvec3(1, 0, 0);
            g->dpdu = dvec3(-radial.y, radial.x, 0);
            g->dndu = g->dpdu;  // the normal's xy part turns with the point
            dvec3 up(slope * radial.x, slope * radial.y, 1);
            double len = glm::length(up);
            g->dpdv = up / len;
            g->dndv = dvec3(slope * radial.x, slope * radial.y, -slope * slope) / len;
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
