#include "render/shapes/lathe.h"

#include "render/polynomial.h"

#include <algorithm>

namespace snell::render {

namespace {

/// p * q for polynomials of degree 3 (coefficients from the constant term up).
void Multiply3(const double* p, const double* q, double* out) {
    for (int i = 0; i < 7; ++i) out[i] = 0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out[i + j] += p[i] * q[j];
}

/// t of the crossings of the line o + t d with the circle of radius^2 r2 around the y axis
/// in the plane of the ray (a horizontal ray). Returns the count (0 to 2).
int CircleCrossings(const Ray& r, double r2, double* t) {
    double a = r.d.x * r.d.x + r.d.z * r.d.z;
    if (!(a > 0) || r2 < 0) return 0;
    double b = r.o.x * r.d.x + r.o.z * r.d.z;
    // Distance of the line from the axis, computed without cancellation.
    double cross = r.o.x * r.d.z - r.o.z * r.d.x;
    double disc = r2 * a - cross * cross;
    if (disc < 0) return 0;
    double q = -(b + std::copysign(std::sqrt(disc), b));
    if (q == 0) {
        t[0] = -b / a;
        return 1;
    }
    t[0] = q / a;
    t[1] = (r.o.x * r.o.x + r.o.z * r.o.z - r2) / q;
    if (t[0] > t[1]) std::swap(t[0], t[1]);
    return 2;
}

}  // namespace

// ------------------------------------------------------------------------------ lathe

Bounds3 Lathe::ObjectBounds() const {
    double r = std::max(std::abs(profile->Lo().x), std::abs(profile->Hi().x));
    return Bounds3(dvec3(-r, profile->Lo().y, -r), dvec3(r, profile->Hi().y, r)).Padded(Gamma(4));
}

template <class Visit>
void Lathe::ForEachCrossing(const Ray& r, Visit&& visit) const {
    const auto& segs = profile->Segments();
    double dl = glm::length(r.d);
    if (!(dl > 0)) return;
    // Nearly horizontal rays: the height along the ray is constant (to 1e-9 of the ray).
    bool horizontal = std::abs(r.d.y) <= 1e-9 * dl;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const ProfileSegment& s = segs[i];
        auto part = static_cast<std::uint32_t>(i);
        double roots[6];
        if (horizontal) {
            if (r.o.y < s.lo.y || r.o.y > s.hi.y) continue;
            double e[4] = {s.d.y - r.o.y, s.c.y, s.b.y, s.a.y};
            int n = SignChangeRoots(e, 3, 0.0, 1.0, s.start.y - r.o.y, s.end.y - r.o.y, roots);
            for (int j = 0; j < n; ++j) {
                double radius = s.At(roots[j]).x, t[2];
                int m = CircleCrossings(r, radius * radius, t);
                for (int k = 0; k < m; ++k)
                    if (!visit(t[k], part, roots[j])) return;
            }
            continue;
        }
        // (o + t d) at the height y(w): t = (y(w) - oy) / dy; the squared distance from the
        // axis against r(w)^2, all times dy^2.
        double yc[4] = {s.d.y - r.o.y, s.c.y, s.b.y, s.a.y};
        double xc[4], zc[4], rc[4];
        for (int k = 0; k < 4; ++k) {
            xc[k] = yc[k] * r.d.x;
            zc[k] = yc[k] * r.d.z;
        }
        xc[0] += r.o.x * r.d.y;
        zc[0] += r.o.z * r.d.y;
        rc[0] = s.d.x * r.d.y;
        rc[1] = s.c.x * r.d.y;
        rc[2] = s.b.x * r.d.y;
        rc[3] = s.a.x * r.d.y;
        double xx[7], zz[7], rr[7], g[7];
        Multiply3(xc, xc, xx);
        Multiply3(zc, zc, zz);
        Multiply3(rc, rc, rr);
        for (int k = 0; k < 7; ++k) g[k] = xx[k] + zz[k] - rr[k];
        auto endValue = [&](const dvec2& q) {
            double x = r.o.x * r.d.y + (q.y - r.o.y) * r.d.x;
            double z = r.o.z * r.d.y + (q.y - r.o.y) * r.d.z;
            double rad = q.x * r.d.y;
            return x * x + z * z - rad * rad;
        };
        int n = SignChangeRoots(g, 6, 0.0, 1.0, endValue(s.start), endValue(s.end), roots);
        for (int j = 0; j < n; ++j) {
            dvec2 q = s.At(roots[j]);
            // t from the height is ill-conditioned for flat rays; from the distance to the
            // axis for rays that graze the circle. Take the better of the two.
            double t = (q.y - r.o.y) / r.d.y, tc[2];
            int m = CircleCrossings(r, q.x * q.x, tc);
            if (m > 0) {
                double near = m == 2 && std::abs(tc[1] - t) < std::abs(tc[0] - t) ? tc[1] : tc[0];
                double x = r.o.x + near * r.d.x, z = r.o.z + near * r.d.z;
                double rho = std::sqrt(x * x + z * z);
                double radialRate = rho > 0 ? std::abs(x * r.d.x + z * r.d.z) / rho : 0.0;
                if (radialRate > std::abs(r.d.y)) t = near;
            }
            if (!visit(t, part, roots[j])) return;
        }
    }
}

bool Lathe::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double dl = glm::length(r.d);
    auto keep = [&](double tt, std::uint32_t p, double w) {
        // A grazing ray leaving the surface it starts on meets it again in a near-double root
        // that rounding can put just ahead. Within the rounding window of the origin, a
        // crossing counts only if the ray heads into the surface there (as the torus does).
        const ProfileSegment& s = profile->Segments()[p];
        dvec2 q = s.At(w), tan = s.Tangent(w);
        dvec3 hit = r(tt);
        double rho = std::sqrt(hit.x * hit.x + hit.z * hit.z);
        dvec3 radial = rho > 0 ? dvec3(hit.x / rho, 0, hit.z / rho) : dvec3(1, 0, 0);
        dvec3 n = (q.x < 0 ? -1.0 : 1.0) * tan.y * radial + dvec3(0, -tan.x, 0);
        double nl = glm::length(n);
        if (nl > 0 && dl > 0) {
            double cosine = glm::dot(r.d, n) / (dl * nl);
            // Near-double roots move by far more than an ULP: a relative 1e-9 on top.
            double window = (64 * kMachineEpsilon / std::max(std::abs(cosine), 1e-12) + 1e-9) *
                            (MaxAbsComponent(r.o) + profile->Scale());
            dvec3 point = radial * std::abs(q.x) + dvec3(0, q.y, 0);
            double side = glm::dot(r.o - point, n);
            if (tt * dl <= window && side != 0 && (side > 0) == (cosine > 0)) return false;
        }
        return true;
    };
    return NearestCrossing([&](auto&& visit) { ForEachCrossing(r, visit); }, tMax, keep, t, part);
}

void Lathe::ObjectSpans(const Ray& r, SpanList* out) const {
    constexpr int kMax = 256;
    double t[kMax];
    std::uint32_t part[kMax];
    int n = SortedCrossings([&](auto&& visit) { ForEachCrossing(r, visit); }, t, part, kMax);
    SpansFromCrossings(r, t, part, n, this, [&](const dvec3& p) { return ObjectInside(p); },
                       [](std::uint32_t) { return true; }, out);
}

bool Lathe::ObjectInside(const dvec3& p) const {
    return profile->Inside(dvec2(std::sqrt(p.x * p.x + p.z * p.z), p.y));
}

void Lathe::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                           LocalGeometry* g) const {
    const ProfileSegment& s = profile->Segments()[part];
    double w = 0.5, bestDiff = kInfinity;
    ForEachCrossing(r, [&](double tt, std::uint32_t p, double ww) {
        if (p == part && std::abs(tt - t) < bestDiff) {
            bestDiff = std::abs(tt - t);
            w = ww;
        }
        return true;
    });
    dvec2 q = s.At(w), tan = s.Tangent(w);
    dvec2 n2 = s.outward * dvec2(tan.y, -tan.x);
    dvec3 hit = r(t);
    double rho = std::sqrt(hit.x * hit.x + hit.z * hit.z);
    dvec3 radial = rho > 0 ? dvec3(hit.x / rho, 0, hit.z / rho) : dvec3(1, 0, 0);
    double side = q.x < 0 ? -1.0 : 1.0;  // a profile left of the axis is mirrored
    g->p = radial * std::abs(q.x) + dvec3(0, q.y, 0);
    g->n = side * n2.x * radial + dvec3(0, n2.y, 0);
    g->pErr = dvec3(Gamma(16) * (profile->Scale() + MaxAbsComponent(Abs(g->p))));
    if (derivatives) {
        dvec3 around(-radial.z, 0, radial.x);
        g->dpdu = std::abs(q.x) * around;
        g->dpdv = side * tan.x * radial + dvec3(0, tan.y, 0);
        g->dndu = side * n2.x * around;
        g->dndv = dvec3(0.0);
    }
}

// ------------------------------------------------------------------------------ sor

Sor::Sor(const std::vector<dvec2>& p, bool open) : open(open) {
    // POV-Ray's construction: r^2 matches the points' squared radii at both ends of each
    // piece, its slope 2 r dr/dy with dr/dy from the neighbours on either side.
    for (std::size_t i = 0; i + 3 < p.size(); ++i) {
        SorSegment s;
        s.y1 = p[i + 1].y;
        s.y2 = p[i + 2].y;
        double h = s.y2 - s.y1;
        s.f1 = p[i + 1].x * p[i + 1].x;
        s.f2 = p[i + 2].x * p[i + 2].x;
        double k1 = 2 * p[i + 1].x * (p[i + 2].x - p[i].x) / (p[i + 2].y - p[i].y) * h;
        double k2 = 2 * p[i + 2].x * (p[i + 3].x - p[i + 1].x) / (p[i + 3].y - p[i + 1].y) * h;
        // Hermite form in s = (y - y1) / h.
        s.c[0] = s.f1;
        s.c[1] = k1;
        s.c[2] = 3 * (s.f2 - s.f1) - 2 * k1 - k2;
        s.c[3] = 2 * (s.f1 - s.f2) + k1 + k2;
        for (int k = 0; k <= 8; ++k) {
            double f = EvaluatePolynomial(s.c, 3, k / 8.0);
            rMax = std::max(rMax, std::sqrt(std::max(0.0, f)));
        }
        segments.push_back(s);
    }
    if (!segments.empty()) {
        baseR2 = segments.front().f1;
        capR2 = segments.back().f2;
    }
    // The sampled maximum may miss a peak between samples: pad generously.
    rMax *= 1.25;
}

Bounds3 Sor::ObjectBounds() const {
    if (segments.empty()) return Bounds3();
    return Bounds3(dvec3(-rMax, segments.front().y1, -rMax),
                   dvec3(rMax, segments.back().y2, rMax))
        .Padded(Gamma(4));
}

template <class Visit>
void Sor::ForEachCrossing(const Ray& r, Visit&& visit) const {
    if (segments.empty()) return;
    const std::uint32_t capPart = static_cast<std::uint32_t>(segments.size());
    double dd = r.d.x * r.d.x + r.d.z * r.d.z, od = r.o.x * r.d.x + r.o.z * r.d.z,
           oo = r.o.x * r.o.x + r.o.z * r.o.z;
    auto distance2 = [&](double t) {
        double x = r.o.x + t * r.d.x, z = r.o.z + t * r.d.z;
        return x * x + z * z;
    };
    if (!open && r.d.y != 0) {
        for (int cap = 0; cap < 2; ++cap) {
            double y = cap == 0 ? segments.front().y1 : segments.back().y2;
            double r2 = cap == 0 ? baseR2 : capR2;
            double t = (y - r.o.y) / r.d.y;
            if (r2 > 0 && distance2(t) <= r2 && !visit(t, capPart + cap, 0.0)) return;
        }
    }
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const SorSegment& s = segments[i];
        auto part = static_cast<std::uint32_t>(i);
        double h = s.y2 - s.y1;
        if (r.d.y == 0) {
            double sv = (r.o.y - s.y1) / h;
            if (!(sv >= 0 && sv < 1)) continue;
            double t[2];
            int m = CircleCrossings(r, EvaluatePolynomial(s.c, 3, sv), t);
            for (int k = 0; k < m; ++k)
                if (!visit(t[k], part, sv)) return;
            continue;
        }
        // s(t) = s0 + s1 t; g(t) = f(s(t)) - distance^2 along the ray.
        double s0 = (r.o.y - s.y1) / h, s1 = r.d.y / h;
        double d1[3] = {s.c[1], 2 * s.c[2], 3 * s.c[3]}, d2[2] = {2 * s.c[2], 6 * s.c[3]};
        double g[4] = {EvaluatePolynomial(s.c, 3, s0) - oo,
                       s1 * EvaluatePolynomial(d1, 2, s0) - 2 * od,
                       s1 * s1 * 0.5 * EvaluatePolynomial(d2, 1, s0) - dd, s1 * s1 * s1 * s.c[3]};
        double ta = (s.y1 - r.o.y) / r.d.y, tb = (s.y2 - r.o.y) / r.d.y;
        double ga = s.f1 - distance2(ta), gb = s.f2 - distance2(tb);
        if (ta > tb) {
            std::swap(ta, tb);
            std::swap(ga, gb);
        }
        double roots[3];
        int n = SignChangeRoots(g, 3, ta, tb, ga, gb, roots);
        for (int j = 0; j < n; ++j)
            if (!visit(roots[j], part, 0.0)) return;
    }
}

bool Sor::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    return NearestCrossing([&](auto&& visit) { ForEachCrossing(r, visit); }, tMax,
                           [](double, std::uint32_t, double) { return true; }, t, part);
}

void Sor::ObjectSpans(const Ray& r, SpanList* out) const {
    constexpr int kMax = 256;
    double t[kMax];
    std::uint32_t part[kMax];
    int n = SortedCrossings([&](auto&& visit) { ForEachCrossing(r, visit); }, t, part, kMax);
    SpansFromCrossings(r, t, part, n, this, [&](const dvec3& p) { return ObjectInside(p); },
                       [](std::uint32_t) { return true; }, out);
}

bool Sor::ObjectInside(const dvec3& p) const {
    if (segments.empty() || !(p.y > segments.front().y1 && p.y < segments.back().y2)) return false;
    for (const SorSegment& s : segments) {
        if (p.y < s.y1 || p.y > s.y2) continue;
        double f = EvaluatePolynomial(s.c, 3, (p.y - s.y1) / (s.y2 - s.y1));
        return p.x * p.x + p.z * p.z < f;
    }
    return false;
}

void Sor::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                         LocalGeometry* g) const {
    dvec3 p = r(t);
    g->pErr = dvec3(Gamma(16) * (rMax + MaxAbsComponent(Abs(p))));
    if (part >= segments.size()) {
        bool cap = part > segments.size();
        p.y = cap ? segments.back().y2 : segments.front().y1;
        g->p = p;
        g->n = dvec3(0, cap ? 1.0 : -1.0, 0);
        g->pErr.y = Gamma(1) * std::abs(p.y);
        if (derivatives) {
            g->dpdu = dvec3(1, 0, 0);
            g->dpdv = dvec3(0, 0, 1);
            g->dndu = g->dndv = dvec3(0.0);
        }
        return;
    }
    const SorSegment& s = segments[part];
    double h = s.y2 - s.y1;
    double sv = std::clamp((p.y - s.y1) / h, 0.0, 1.0);
    double d1[3] = {s.c[1], 2 * s.c[2], 3 * s.c[3]};
    double slope = EvaluatePolynomial(d1, 2, sv) / h;  // d(r^2)/dy
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    double radius = std::sqrt(std::max(0.0, EvaluatePolynomial(s.c, 3, sv)));
    dvec3 radial = rho > 0 ? dvec3(p.x / rho, 0, p.z / rho) : dvec3(1, 0, 0);
    g->p = radial * radius + dvec3(0, p.y, 0);
    g->n = radius * radial + dvec3(0, -0.5 * slope, 0);
    if (derivatives) {
        dvec3 around(-radial.z, 0, radial.x);
        g->dpdu = radius * around;
        g->dpdv = radius > 0 ? dvec3(0, 1, 0) + (0.5 * slope / radius) * radial : dvec3(0, 1, 0);
        g->dndu = radius * around;
        g->dndv = dvec3(0.0);
    }
}

}  // namespace snell::render
