#include "render/shapes/blob.h"

#include "render/polynomial.h"
#include "render/shapes/isosurface.h"
#include "render/shapes/sphere.h"

#include <algorithm>

namespace snell::render {

namespace {

/// Where a s^2 + b s + c < 0 (a >= 0): false if nowhere; [-inf, inf] when a = 0 and c < 0.
bool NegativeQuadratic(double a, double b, double c, double* s0, double* s1) {
    if (a == 0) {
        if (b == 0) {
            if (!(c < 0)) return false;
            *s0 = -kInfinity, *s1 = kInfinity;
            return true;
        }
        double s = -c / b;
        *s0 = b > 0 ? -kInfinity : s;
        *s1 = b > 0 ? s : kInfinity;
        return true;
    }
    double disc = b * b - 4 * a * c;
    if (!(disc > 0)) return false;
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double r0 = q / a, r1 = q != 0 ? c / q : 0.0;
    *s0 = std::min(r0, r1);
    *s1 = std::max(r0, r1);
    return true;
}

/// s (1 - (u2 s^2 + u1 s + u0 as d^2) / r^2)^2 as quartic coefficients.
void FieldQuartic(double strength, double radius, double d0, double d1, double d2, double* q) {
    double r2 = radius * radius;
    double u0 = 1 - d0 / r2, u1 = -d1 / r2, u2 = -d2 / r2;
    q[0] = strength * u0 * u0;
    q[1] = strength * 2 * u0 * u1;
    q[2] = strength * (u1 * u1 + 2 * u0 * u2);
    q[3] = strength * 2 * u1 * u2;
    q[4] = strength * u2 * u2;
}

constexpr int kMaxCrossings = 64;

}  // namespace

Blob::Blob(const scene::Blob& b) : threshold(b.threshold) {
    bounds = Bounds3();
    for (const scene::BlobComponent& c : b.components) {
        Component k{};
        k.cylinder = c.cylinder;
        k.a = c.a;
        k.radius = c.radius;
        k.strength = c.strength;
        dvec3 r(c.radius);
        bounds = Union(bounds, Bounds3(c.a - r, c.a + r));
        if (c.cylinder) {
            dvec3 axis = c.b - c.a;
            k.length = glm::length(axis);
            if (!(k.length > 0)) continue;
            k.axis = axis / k.length;
            bounds = Union(bounds, Bounds3(c.b - r, c.b + r));
        }
        components.push_back(k);
    }
    bounds = bounds.Padded(Gamma(4));
}

void Blob::Pieces(const Component& c, const Ray& r, std::vector<Piece>* out) const {
    double dd = glm::dot(r.d, r.d);
    auto sphere = [&](const dvec3& centre, double lo, double hi) {
        dvec3 w = r.o - centre;
        double d0 = glm::dot(w, w), d1 = 2 * glm::dot(w, r.d);
        double s0, s1;
        if (!NegativeQuadratic(dd, d1, d0 - c.radius * c.radius, &s0, &s1)) return;
        Piece p{std::max(s0, lo), std::min(s1, hi), {}};
        if (!(p.t0 < p.t1)) return;
        FieldQuartic(c.strength, c.radius, d0, d1, dd, p.q);
        out->push_back(p);
    };
    if (!c.cylinder) {
        sphere(c.a, -kInfinity, kInfinity);
        return;
    }
    // Along the axis h(s) = h0 + h1 s; the body is 0 <= h <= length, the caps beyond.
    dvec3 w = r.o - c.a;
    double h0 = glm::dot(w, c.axis), h1 = glm::dot(r.d, c.axis);
    double inLo = -kInfinity, inHi = kInfinity;  // where 0 <= h <= length
    if (h1 == 0) {
        if (h0 < 0 || h0 > c.length) inLo = kInfinity, inHi = -kInfinity;
    } else {
        double a = -h0 / h1, b = (c.length - h0) / h1;
        inLo = std::min(a, b), inHi = std::max(a, b);
    }
    double d0 = glm::dot(w, w) - h0 * h0, d1 = 2 * (glm::dot(w, r.d) - h0 * h1),
           d2 = std::max(0.0, dd - h1 * h1);
    double s0, s1;
    if (inLo < inHi && NegativeQuadratic(d2, d1, d0 - c.radius * c.radius, &s0, &s1)) {
        Piece p{std::max(s0, inLo), std::min(s1, inHi), {}};
        if (p.t0 < p.t1) {
            FieldQuartic(c.strength, c.radius, d0, d1, d2, p.q);
            out->push_back(p);
        }
    }
    // The caps: the base sphere where h < 0, the end sphere where h > length.
    double baseLo = -kInfinity, baseHi = kInfinity, endLo = -kInfinity, endHi = kInfinity;
    if (h1 > 0) {
        baseHi = inLo, endLo = inHi;
    } else if (h1 < 0) {
        baseLo = inHi, endHi = inLo;
    } else {
        if (!(h0 < 0)) baseLo = kInfinity;
        if (!(h0 > c.length)) endLo = kInfinity;
    }
    sphere(c.a, baseLo, baseHi);
    sphere(c.a + c.length * c.axis, endLo, endHi);
}

int Blob::Crossings(const Ray& ray, double tMin, double tMax, double* out, int max) const {
    // Re-centre the parameter in the middle of the blob's stretch of the line so the
    // quartics' coefficients stay small for distant origins.
    double b0 = -kInfinity, b1 = kInfinity;
    if (!ClipLineToBox(ray, bounds.min, bounds.max, &b0, &b1)) return 0;
    double tRef = 0.5 * (b0 + b1);
    Ray r(ray(tRef), ray.d);
    std::vector<Piece> pieces;
    for (const Component& c : components) Pieces(c, r, &pieces);
    if (pieces.empty()) return 0;
    std::vector<double> cuts;
    for (const Piece& p : pieces) {
        cuts.push_back(p.t0);
        cuts.push_back(p.t1);
    }
    std::sort(cuts.begin(), cuts.end());
    double lo = tMin - tRef, hi = tMax - tRef;
    int n = 0;
    for (std::size_t i = 0; i + 1 < cuts.size() && n < max; ++i) {
        double a = std::max(cuts[i], lo), b = std::min(cuts[i + 1], hi);
        if (!(a < b) || !std::isfinite(a) || !std::isfinite(b)) continue;
        double m = 0.5 * (a + b);
        double q[5] = {-threshold, 0, 0, 0, 0};
        bool any = false;
        for (const Piece& p : pieces) {
            if (!(p.t0 <= m && m <= p.t1)) continue;
            for (int k = 0; k < 5; ++k) q[k] += p.q[k];
            any = true;
        }
        if (!any) continue;
        double roots[4];
        int k = RealRoots(q, 4, a, b, roots);
        for (int j = 0; j < k && n < max; ++j) {
            double t = roots[j] + tRef;
            // A root on a cut between two pieces is found by both: keep it once.
            if (n > 0 && t - out[n - 1] <= 1e-12 * (std::abs(t) + (b - a))) continue;
            out[n++] = t;
        }
    }
    return n;
}

double Blob::Field(const dvec3& p) const {
    double f = 0;
    for (const Component& c : components) {
        dvec3 w = p - c.a;
        double d2;
        if (c.cylinder) {
            double h = glm::clamp(glm::dot(w, c.axis), 0.0, c.length);
            dvec3 v = w - h * c.axis;
            d2 = glm::dot(v, v);
        } else {
            d2 = glm::dot(w, w);
        }
        double r2 = c.radius * c.radius;
        if (d2 < r2) {
            double u = 1 - d2 / r2;
            f += c.strength * u * u;
        }
    }
    return f;
}

dvec3 Blob::FieldGradient(const dvec3& p) const {
    dvec3 g(0.0);
    for (const Component& c : components) {
        dvec3 w = p - c.a;
        dvec3 v = w;
        if (c.cylinder) v = w - glm::clamp(glm::dot(w, c.axis), 0.0, c.length) * c.axis;
        double d2 = glm::dot(v, v), r2 = c.radius * c.radius;
        if (d2 < r2) g += c.strength * 2 * (1 - d2 / r2) * (-2.0 / r2) * v;
    }
    return g;
}

Bounds3 Blob::ObjectBounds() const { return bounds; }

bool Blob::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double roots[kMaxCrossings];
    int n = Crossings(r, 0.0, tMax, roots, kMaxCrossings);
    // A root within the rounding window of the origin is the surface a spawned ray starts
    // on: it lies ahead only if the ray heads into that surface (g = threshold - field).
    double scale = std::abs(threshold);
    for (const Component& c : components) scale += std::abs(c.strength);
    double dl = glm::length(r.d);
    double g0 = threshold - Field(r.o);
    double slope = -glm::dot(FieldGradient(r.o), r.d) / dl;
    double band = 256 * Gamma(24) * scale;  // the field's rounding and the roots'
    double window = std::abs(g0) > band ? 0.0
                                        : band / std::max(std::abs(slope), 1e-300) +
                                              64 * kMachineEpsilon * MaxAbsComponent(r.o);
    bool away = g0 == 0 || (g0 > 0) == (slope >= 0);
    for (int i = 0; i < n; ++i) {
        if (!(roots[i] > 0 && roots[i] < tMax)) continue;
        if (roots[i] * dl <= window && away) continue;
        *t = roots[i];
        *part = 0;
        return true;
    }
    return false;
}

void Blob::ObjectSpans(const Ray& r, SpanList* out) const {
    double roots[kMaxCrossings];
    int n = Crossings(r, -kInfinity, kInfinity, roots, kMaxCrossings);
    for (int i = 0; i + 1 < n; ++i) {
        if (!ObjectInside(r(0.5 * (roots[i] + roots[i + 1])))) continue;
        Boundary in{roots[i], this, 0, false, true}, o{roots[i + 1], this, 0, false, true};
        AppendSpan(out, in, o);
    }
}

bool Blob::ObjectInside(const dvec3& p) const { return Field(p) > threshold; }

void Blob::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                          LocalGeometry* g) const {
    dvec3 p = r(t);
    g->p = p;
    dvec3 n = -FieldGradient(p);  // the field grows inwards
    double len = glm::length(n);
    double scale = std::abs(threshold);
    for (const Component& c : components) scale += std::abs(c.strength);
    double along = len > 0 ? std::min(64 * Gamma(24) * scale / len,
                                      1e-6 * (MaxComponent(bounds.Diagonal()) + 1))
                           : 0.0;
    g->pErr = dvec3(along + Gamma(8) * (MaxAbsComponent(p) + 1e-300));
    g->n = len > 0 && std::isfinite(len) ? n / len : -r.d;
    if (derivatives) {
        OrthonormalBasis(g->n, &g->dpdu, &g->dpdv);
        g->dndu = g->dndv = dvec3(0.0);
    }
}

}  // namespace snell::render
