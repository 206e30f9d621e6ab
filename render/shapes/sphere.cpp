#include "render/shapes/sphere.h"

namespace snell::render {

void OrthonormalBasis(const dvec3& n, dvec3* a, dvec3* b) {
    double sign = std::copysign(1.0, n.z);
    double k = -1.0 / (sign + n.z);
    double m = n.x * n.y * k;
    *a = dvec3(1 + sign * n.x * n.x * k, sign * m, -sign * n.x);
    *b = dvec3(m, sign + n.y * n.y * k, -n.y);
}

bool Sphere::Roots(const Ray& r, double* t0, double* t1) const {
    dvec3 f = r.o - center;
    double dd = glm::dot(r.d, r.d), ff = glm::dot(f, f), fd = glm::dot(f, r.d);
    if (!(dd > 0) || !std::isfinite(dd)) return false;
    // Cheap rejection of lines that clearly miss (most tests in a BVH): the naive squared
    // distance of the line from the centre, with a margin well above its rounding; every
    // close call goes on to the stable solution.
    double naivePerp2 = ff - fd * fd / dd;
    if (naivePerp2 - radius * radius > 16 * kMachineEpsilon * ff) return false;
    double dl = std::sqrt(dd);
    dvec3 u = r.d / dl;
    double b = glm::dot(f, u);
    // r^2 - |f - b u|^2: the squared distance of the line from the centre, computed without
    // the cancellation of b^2 - c that loses everything for distant origins.
    dvec3 perp = f - b * u;
    double disc = DifferenceOfProducts(radius, radius, 1.0, glm::dot(perp, perp));
    if (disc < 0) return false;
    double c = std::fma(-radius, radius, ff);
    double q = b > 0 ? -(b + std::sqrt(disc)) : (std::sqrt(disc) - b);
    double s0, s1;
    if (q == 0) {
        s0 = s1 = 0;
    } else {
        s0 = c / q;
        s1 = q;
        if (s0 > s1) std::swap(s0, s1);
    }
    *t0 = s0 / dl;
    *t1 = s1 / dl;
    return true;
}

Bounds3 Sphere::ObjectBounds() const {
    return Bounds3(center - dvec3(radius), center + dvec3(radius)).Padded(Gamma(2));
}

bool Sphere::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double t0, t1;
    if (!Roots(r, &t0, &t1)) return false;
    if (t0 > 0 && t0 < tMax)
        *t = t0;
    else if (t1 > 0 && t1 < tMax)
        *t = t1;
    else
        return false;
    *part = 0;
    return true;
}

void Sphere::ObjectSpans(const Ray& r, SpanList* out) const {
    double t0, t1;
    if (!Roots(r, &t0, &t1)) return;
    out->push_back(Span{Boundary{t0, this, 0, false, true}, Boundary{t1, this, 0, false, true}});
}

bool Sphere::ObjectInside(const dvec3& p) const {
    dvec3 f = p - center;
    return glm::dot(f, f) < radius * radius;
}

void Sphere::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                            LocalGeometry* g) const {
    dvec3 v = r(t) - center;
    double len = glm::length(v);
    dvec3 n = len > 0 ? v / len : dvec3(0, 0, 1);
    g->p = center + radius * n;
    g->n = n;
    // Re-projection leaves only the rounding of centre + r n (pbrt's gamma(5) |p| bound,
    // with the centre's magnitude since our spheres are not centred at the origin).
    g->pErr = Gamma(6) * (Abs(center) + dvec3(radius));
    if (derivatives) {
        OrthonormalBasis(n, &g->dpdu, &g->dpdv);
        // The unit normal changes by dp / r along the surface (both curvatures 1/r).
        g->dndu = g->dpdu / radius;
        g->dndv = g->dpdv / radius;
    }
}

}  // namespace snell::render
