#include "render/shapes/poly.h"

#include "render/polynomial.h"
#include "render/shapes/sphere.h"

#include <algorithm>
#include <array>

namespace snell::render {

int PolyTermCount(int order) { return (order + 1) * (order + 2) * (order + 3) / 6; }

void PolyTermPowers(int order, int index, int* pi, int* pj, int* pk) {
    int n = 0;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k)
                if (n++ == index) {
                    *pi = i, *pj = j, *pk = k;
                    return;
                }
    *pi = *pj = *pk = 0;
}

Poly::Poly(int order, const std::vector<double>& coefficients) : order(order) {
    int n = std::min<int>(PolyTermCount(order), static_cast<int>(coefficients.size()));
    for (int index = 0; index < n; ++index) {
        if (coefficients[static_cast<std::size_t>(index)] == 0) continue;
        Term t{0, 0, 0, coefficients[static_cast<std::size_t>(index)]};
        PolyTermPowers(order, index, &t.i, &t.j, &t.k);
        terms.push_back(t);
    }
}

namespace {

constexpr int kMax = kMaxPolynomialDegree;

/// Powers 0..n of the linear polynomial a + b s, as coefficient rows.
void LinearPowers(double a, double b, int n,
                  std::array<std::array<double, kMax + 1>, kMax + 1>& p) {
    p[0].fill(0.0);
    p[0][0] = 1.0;
    for (int e = 1; e <= n; ++e) {
        p[e].fill(0.0);
        for (int d = 0; d < e; ++d) {
            p[e][d] += a * p[e - 1][d];
            p[e][d + 1] += b * p[e - 1][d];
        }
    }
}

double IntPow(double x, int n) {
    double r = 1.0;
    for (int i = 0; i < n; ++i) r *= x;
    return r;
}

}  // namespace

double Poly::Value(const dvec3& p) const {
    double v = 0.0;
    for (const Term& t : terms) v += t.c * IntPow(p.x, t.i) * IntPow(p.y, t.j) * IntPow(p.z, t.k);
    return v;
}

double Poly::Magnitude(const dvec3& p) const {
    dvec3 a = glm::abs(p);
    double v = 0.0;
    for (const Term& t : terms)
        v += std::abs(t.c) * IntPow(a.x, t.i) * IntPow(a.y, t.j) * IntPow(a.z, t.k);
    return v;
}

dvec3 Poly::Gradient(const dvec3& p) const {
    dvec3 g(0.0);
    for (const Term& t : terms) {
        double px = IntPow(p.x, t.i), py = IntPow(p.y, t.j), pz = IntPow(p.z, t.k);
        if (t.i) g.x += t.c * t.i * IntPow(p.x, t.i - 1) * py * pz;
        if (t.j) g.y += t.c * t.j * px * IntPow(p.y, t.j - 1) * pz;
        if (t.k) g.z += t.c * t.k * px * py * IntPow(p.z, t.k - 1);
    }
    return g;
}

int Poly::Roots(const Ray& r, double* out) const {
    double dl = glm::length(r.d);
    if (!(dl > 0) || !std::isfinite(dl) || terms.empty()) return 0;
    dvec3 u = r.d / dl;
    // Around the point of the line closest to the origin: p = o + s u.
    double sRef = -glm::dot(r.o, u);
    dvec3 o = r.o + sRef * u;
    std::array<std::array<double, kMax + 1>, kMax + 1> px, py, pz;
    LinearPowers(o.x, u.x, order, px);
    LinearPowers(o.y, u.y, order, py);
    LinearPowers(o.z, u.z, order, pz);
    double q[kMax + 1] = {};
    double xy[kMax + 1];
    for (const Term& t : terms) {
        // (o.x + s u.x)^i (o.y + s u.y)^j (o.z + s u.z)^k, times c.
        int dij = t.i + t.j;
        std::fill(xy, xy + dij + 1, 0.0);
        for (int a = 0; a <= t.i; ++a)
            for (int b = 0; b <= t.j; ++b) xy[a + b] += px[t.i][a] * py[t.j][b];
        for (int a = 0; a <= dij; ++a)
            for (int b = 0; b <= t.k; ++b) q[a + b] += t.c * xy[a] * pz[t.k][b];
    }
    int degree = order;
    // Cauchy's bound on the roots' size; leading coefficients that are rounding noise
    // against the rest (a ray along an asymptotic direction) lower the degree.
    double scale = 0;
    for (int i = 0; i <= degree; ++i) scale = std::max(scale, std::abs(q[i]));
    if (!(scale > 0)) return 0;
    while (degree > 0 && std::abs(q[degree]) <= 1e-14 * scale) --degree;
    if (degree == 0) return 0;
    double bound = 0;
    for (int i = 0; i < degree; ++i) bound = std::max(bound, std::abs(q[i] / q[degree]));
    bound = std::min(1 + bound, 1e30);
    double roots[kMax];
    int n = RealRoots(q, degree, -bound, bound, roots);
    for (int i = 0; i < n; ++i) out[i] = (roots[i] + sRef) / dl;
    return n;
}

Bounds3 Poly::ObjectBounds() const { return Bounds3::Infinite(); }

bool Poly::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double roots[kMax];
    int n = Roots(r, roots);
    // A root within the rounding window of the origin is the surface a spawned ray starts
    // on (P's error there over its slope along the ray): it lies ahead only if the ray heads
    // into that surface.
    double dl = glm::length(r.d);
    double p0 = Value(r.o);
    double slope = glm::dot(Gradient(r.o), r.d) / dl;
    // P's rounding at the origin, with room for the root's own (the re-centred polynomial).
    double band = 256 * Gamma(2 * order + 4) * Magnitude(r.o);
    double window = std::abs(p0) > band ? 0.0
                                        : band / std::max(std::abs(slope), 1e-300) +
                                              64 * kMachineEpsilon * MaxAbsComponent(r.o);
    bool away = p0 == 0 || (p0 > 0) == (slope >= 0);
    for (int i = 0; i < n; ++i) {
        if (!(roots[i] > 0 && roots[i] < tMax)) continue;
        if (roots[i] * dl <= window && away) continue;
        *t = roots[i];
        *part = 0;
        return true;
    }
    return false;
}

void Poly::ObjectSpans(const Ray& r, SpanList* out) const {
    double roots[kMax + 2];
    int n = Roots(r, roots + 1);
    roots[0] = -kInfinity;
    roots[n + 1] = kInfinity;
    for (int i = 0; i <= n; ++i) {
        double a = roots[i], b = roots[i + 1];
        double m = std::isfinite(a) && std::isfinite(b) ? 0.5 * (a + b)
                   : std::isfinite(a)                   ? a + 1 + std::abs(a)
                   : std::isfinite(b)                   ? b - 1 - std::abs(b)
                                                        : 0.0;
        if (!ObjectInside(r(m))) continue;
        Boundary in{a, this, 0, false, std::isfinite(a)}, o{b, this, 0, false, std::isfinite(b)};
        AppendSpan(out, in, o);
    }
}

bool Poly::ObjectInside(const dvec3& p) const { return Value(p) < 0; }

void Poly::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                          LocalGeometry* g) const {
    dvec3 p = r(t);
    g->p = p;
    dvec3 n = Gradient(p);
    double len = glm::length(n);
    // Where P's rounding and the root's lets the surface be: a bound on both over the
    // gradient (ObjectIntersect's window around a spawned ray's origin is 4 times wider).
    double err = 64 * Gamma(2 * order + 4) * Magnitude(p);
    double along = len > 0 ? err / len : 0.0;
    g->pErr = dvec3(along + Gamma(4) * (MaxAbsComponent(p) + 1e-300));
    g->n = len > 0 && std::isfinite(len) ? n / len : -r.d;
    if (derivatives) {
        OrthonormalBasis(glm::normalize(g->n), &g->dpdu, &g->dpdv);
        g->dndu = g->dndv = dvec3(0.0);
    }
}

}  // namespace snell::render
