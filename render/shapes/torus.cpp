#include "render/shapes/torus.h"

#include "render/polynomial.h"

#include <array>

namespace snell::render {

double Torus::Distance(const dvec3& p) const {
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    return std::hypot(rho - major, p.y) - minor;
}

double Torus::Slope(const dvec3& p, const dvec3& u) const {
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    double dist = std::hypot(rho - major, p.y);
    if (!(rho > 0) || !(dist > 0)) return 0;
    double scale = (rho - major) / (rho * dist);
    return glm::dot(dvec3(scale * p.x, p.y / dist, scale * p.z), u);
}

int Torus::Roots(const Ray& r, double* out) const {
    double dl = glm::length(r.d);
    if (!(dl > 0) || !std::isfinite(dl)) return 0;
    dvec3 u = r.d / dl;
    // Bounding box of the torus in the unit parameter s = t |d|.
    double outer = major + minor;
    dvec3 boxLo(-outer, -minor, -outer), boxHi(outer, minor, outer);
    double s0 = -kInfinity, s1 = kInfinity;
    for (int i = 0; i < 3; ++i) {
        if (u[i] == 0) {
            if (r.o[i] < boxLo[i] || r.o[i] > boxHi[i]) return 0;
            continue;
        }
        double a = (boxLo[i] - r.o[i]) / u[i], b = (boxHi[i] - r.o[i]) / u[i];
        if (a > b) std::swap(a, b);
        s0 = std::max(s0, a);
        s1 = std::min(s1, b);
    }
    if (s0 > s1) return 0;
    // Pad the range so roots on the box faces are not lost.
    double pad = 4 * Gamma(3) * (std::abs(s0) + std::abs(s1)) + Gamma(3) * outer;
    s0 -= pad;
    s1 += pad;
    // Re-centre at the point closest to the torus centre: small, well-scaled coefficients.
    double sRef = std::clamp(-glm::dot(r.o, u), s0, s1);
    dvec3 o = r.o + sRef * u;
    double R2 = major * major;
    double k = glm::dot(o, u);
    double m = glm::dot(o, o) + R2 - minor * minor;
    double a = u.x * u.x + u.z * u.z;
    double b = o.x * u.x + o.z * u.z;
    double c = o.x * o.x + o.z * o.z;
    double coeffs[5] = {DifferenceOfProducts(m, m, 4 * R2, c), 4 * k * m - 8 * R2 * b,
                        4 * k * k + 2 * m - 4 * R2 * a, 4 * k, 1.0};
    double sLo = s0 - sRef, sHi = s1 - sRef;
    auto distance = [&](double s) { return Distance(o + s * u); };

    // Brackets of the crossings. The quartic factors as (dist^2 - r^2)((rho + R)^2 + y^2 - r^2)
    // and for R > r the second factor is positive: between consecutive critical points of the
    // quartic (its derivative is well conditioned there) there is at most one crossing, and
    // the accurate distance to the tube has the exact sign at the ends. So the quartic only
    // splits the range, the distance decides: a grazing dip that the rounded quartic cannot
    // resolve is still found, and a sign change that is only rounding (the surface a spawned
    // ray just left) is not. A spindle torus (R <= r) falls back to the quartic's own roots.
    double cuts[6], brackets[8];
    int nBrackets = 0;
    if (major > minor) {
        double dc[4] = {coeffs[1], 2 * coeffs[2], 3 * coeffs[3], 4 * coeffs[4]};
        double crit[3];
        int nCrit = RealRoots(dc, 3, sLo, sHi, crit);
        int nCuts = 0;
        cuts[nCuts++] = sLo;
        for (int i = 0; i < nCrit; ++i)
            if (crit[i] > cuts[nCuts - 1] && crit[i] < sHi) cuts[nCuts++] = crit[i];
        cuts[nCuts++] = sHi;
        double gPrev = distance(cuts[0]);
        for (int i = 0; i + 1 < nCuts; ++i) {
            double gNext = distance(cuts[i + 1]);
            if ((gPrev < 0) != (gNext < 0) || gNext == 0) {
                brackets[2 * nBrackets] = cuts[i];
                brackets[2 * nBrackets + 1] = cuts[i + 1];
                ++nBrackets;
            }
            gPrev = gNext;
        }
    } else {
        // The two factors nearly coincide for a thin spindle (R << r): the quartic's roots
        // come in close pairs, each only good to about sqrt(epsilon), which is far more than
        // the window that tells a spawned ray's own surface (acne). Polish each root with
        // Newton on the factor it belongs to (the one nearer zero there): both are
        // distances, well conditioned.
        double roots[4];
        int n = RealRoots(coeffs, 4, sLo, sHi, roots, brackets);
        nBrackets = n;
        for (int i = 0; i < n; ++i) {
            double s = roots[i];
            for (int iter = 0; iter < 8; ++iter) {
                dvec3 p = o + s * u;
                double rho = std::sqrt(p.x * p.x + p.z * p.z);
                double d1 = std::hypot(rho - major, p.y), d2 = std::hypot(rho + major, p.y);
                bool first = std::abs(d1 - minor) <= std::abs(d2 - minor);
                double g = first ? d1 - minor : d2 - minor;
                double d = first ? d1 : d2, off = first ? rho - major : rho + major;
                if (!(rho > 0) || !(d > 0)) break;
                double slope = (off / (rho * d)) * (p.x * u.x + p.z * u.z) + p.y * u.y / d;
                if (!(std::abs(slope) > 1e-6)) break;
                double next = s - g / slope;
                if (!(std::abs(next - s) < 1e-3 * (minor + major)) || next == s) break;
                s = next;
            }
            brackets[2 * i] = brackets[2 * i + 1] = s;
        }
    }

    double originDistance = Distance(r.o), originSlope = Slope(r.o, u);
    double window = 64 * kMachineEpsilon * (MaxAbsComponent(r.o) + major + minor) /
                    std::max(std::abs(originSlope), 1e-12);
    int count = 0;
    for (int i = 0; i < nBrackets; ++i) {
        double lo = brackets[2 * i], hi = brackets[2 * i + 1];
        double s = 0.5 * (lo + hi);
        if (hi > lo) {
            // Safeguarded Newton-bisection on the distance: Newton while it halves the
            // bracket, bisection otherwise, until the bracket is a few ULPs wide.
            double gLo = distance(lo);
            double width = hi - lo;
            for (int iter = 0; iter < 200; ++iter) {
                dvec3 p = o + s * u;
                double g = Distance(p);
                if (g == 0) break;
                if ((g < 0) == (gLo < 0)) {
                    lo = s;
                    gLo = g;
                } else {
                    hi = s;
                }
                if (hi - lo <= 2 * kMachineEpsilon * (std::abs(lo) + std::abs(hi) + outer)) {
                    s = 0.5 * (lo + hi);
                    break;
                }
                double next = 0.5 * (lo + hi);
                bool halved = hi - lo <= 0.5 * width;
                width = hi - lo;
                double df = Slope(p, u);
                if (halved && df != 0) {
                    double newton = s - g / df;
                    if (newton > lo && newton < hi) next = newton;
                }
                if (next == s) break;
                s = next;
            }
        }
        double along = s + sRef;  // from the ray origin, in object units
        // A crossing indistinguishable from the origin is the surface the ray starts on (a
        // spawned ray): it lies ahead only if the ray heads into that surface.
        if (std::abs(along) <= window && originDistance != 0) {
            bool away = (originDistance > 0) == (originSlope >= 0);
            if (away) continue;
        }
        out[count++] = along / dl;
    }
    std::sort(out, out + count);
    return count;
}

Bounds3 Torus::ObjectBounds() const {
    double outer = major + minor;
    return Bounds3(dvec3(-outer, -minor, -outer), dvec3(outer, minor, outer)).Padded(Gamma(2));
}

bool Torus::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double roots[4];
    int n = Roots(r, roots);
    for (int i = 0; i < n; ++i) {
        if (roots[i] > 0 && roots[i] < tMax) {
            *t = roots[i];
            *part = 0;
            return true;
        }
    }
    return false;
}

void Torus::ObjectSpans(const Ray& r, SpanList* out) const {
    double roots[4];
    int n = Roots(r, roots);
    // Classify the pieces between roots by their midpoints: an odd root count from a grazing
    // touch cannot break the parity.
    for (int i = 0; i + 1 < n; ++i) {
        if (!ObjectInside(r(0.5 * (roots[i] + roots[i + 1])))) continue;
        Boundary in{roots[i], this, 0, false, true}, o{roots[i + 1], this, 0, false, true};
        AppendSpan(out, in, o);
    }
}

bool Torus::ObjectInside(const dvec3& p) const { return Distance(p) < 0; }

void Torus::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                           LocalGeometry* g) const {
    dvec3 p = r(t);
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    dvec3 radial = rho > 0 ? dvec3(p.x / rho, 0, p.z / rho) : dvec3(1, 0, 0);
    dvec3 centre = major * radial;  // nearest point of the tube's core circle
    dvec3 v = p - centre;
    double len = glm::length(v);
    dvec3 n = len > 0 ? v / len : dvec3(0, 1, 0);
    g->p = centre + minor * n;
    g->n = minor * n;
    g->pErr = Gamma(10) * dvec3(major + minor);
    if (derivatives) {
        dvec3 toroidal(-radial.z, 0, radial.x);
        dvec3 poloidal = glm::cross(n, toroidal);
        g->dpdu = toroidal;
        g->dpdv = poloidal;
        double rhoHit = std::sqrt(g->p.x * g->p.x + g->p.z * g->p.z);
        g->dndu = rhoHit > 0 ? (1 - major / rhoHit) * toroidal : dvec3(0.0);
        g->dndv = poloidal;
    }
}

}  // namespace snell::render
