#include "render/shapes/isosurface.h"

#include "render/shapes/sphere.h"

#include <algorithm>

namespace snell::render {

namespace {

constexpr std::uint32_t kSurface = 0, kContainer = 1;
constexpr int kMaxRoots = 64;

/// The box swept by the segment [a, b] of the ray, enclosing every point o + t d.
void SegmentBox(const Ray& r, double a, double b, fn::Interval box[3]) {
    fn::Interval t(a, b);
    for (int i = 0; i < 3; ++i) box[i] = fn::Interval(r.o[i]) + t * fn::Interval(r.d[i]);
}

bool Negative(double g) { return g < 0; }  // NaN counts as outside

}  // namespace

scene::Isosurface SuperellipsoidSurface(const scene::Superellipsoid& s) {
    auto p = std::make_shared<fn::Program>();
    p->params = {"x", "y", "z"};
    p->constants = {s.e, s.n};
    p->args = {0, 1, 2, 3, 4};
    p->code = {{fn::Op::Const, 0, 0},
               {fn::Op::Const, 0, 1},
               {fn::Op::Internal, 5, 0, 68},
               {fn::Op::Neg, 0, 5}};
    p->result = 6;
    scene::Isosurface iso;
    iso.function = p;
    iso.corner1 = dvec3(-1 - 1e-6);
    iso.corner2 = dvec3(1 + 1e-6);
    iso.accuracy = 1e-5;
    return iso;
}

Isosurface::Isosurface(const scene::Isosurface& s, scene::IsosurfaceMethod method)
    : fn(s.function),
      threshold(s.threshold),
      accuracy(s.accuracy),
      maxGradient(s.maxGradient),
      sphere(s.sphereContainer),
      open(s.open),
      lo(glm::min(s.corner1, s.corner2)),
      hi(glm::max(s.corner1, s.corner2)),
      center(s.center),
      radius(s.radius),
      method(method) {}

Bounds3 Isosurface::ObjectBounds() const {
    if (sphere) return Bounds3(center - dvec3(radius), center + dvec3(radius)).Padded(Gamma(2));
    return Bounds3(lo, hi).Padded(Gamma(2));
}

bool Isosurface::InContainer(const dvec3& p) const {
    if (sphere) return glm::dot(p - center, p - center) <= radius * radius;
    return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
}

bool ClipLineToBox(const Ray& r, const dvec3& lo, const dvec3& hi, double* t0, double* t1) {
    double a = -kInfinity, b = kInfinity;
    for (int i = 0; i < 3; ++i) {
        if (r.d[i] == 0) {
            if (r.o[i] < lo[i] || r.o[i] > hi[i]) return false;
            continue;
        }
        double inv = 1 / r.d[i];
        double n = (lo[i] - r.o[i]) * inv, f = (hi[i] - r.o[i]) * inv;
        if (n > f) std::swap(n, f);
        a = std::max(a, n);
        b = std::min(b, f * (1 + 2 * Gamma(3)));
    }
    *t0 = a;
    *t1 = b;
    return a <= b;
}

bool Isosurface::Clip(const Ray& r, double* t0, double* t1) const {
    if (sphere) return Sphere(center, radius).Roots(r, t0, t1);
    return ClipLineToBox(r, lo, hi, t0, t1);
}

double Isosurface::Refine(const Ray& r, double a, double b, double ga, double gb) const {
    // Illinois regula falsi on a bracket with a sign change; returns the end on the side of
    // `a` (the side the ray comes from), so the hit point is never past the surface.
    int side = 0;
    for (int i = 0; i < 200; ++i) {
        double width = b - a;
        if (width <= 4 * kMachineEpsilon * std::max(std::abs(a), std::abs(b))) break;
        double m = (ga != gb && std::isfinite(ga) && std::isfinite(gb))
                       ? b - gb * (b - a) / (gb - ga)
                       : 0.5 * (a + b);
        // Keep the step inside the bracket and away from its ends.
        if (!(m > a + 0.01 * width && m < b - 0.01 * width)) m = 0.5 * (a + b);
        double gm = G(r(m));
        if (gm == 0) return m;
        if (Negative(gm) == Negative(ga)) {
            a = m;
            ga = gm;
            if (side == -1) gb *= 0.5;
            side = -1;
        } else {
            b = m;
            gb = gm;
            if (side == 1) ga *= 0.5;
            side = 1;
        }
    }
    return a;
}

bool Isosurface::MayCross(const Ray& r, const Segment& s, double dl) const {
    if (method == scene::IsosurfaceMethod::Pov) {
        // POV-Ray's test: with |g'| <= max_gradient, g has no zero on [a, b] when
        // |g(a)| + |g(b)| > max_gradient * length.
        return std::abs(s.ga) + std::abs(s.gb) <= maxGradient * (s.b - s.a) * dl;
    }
    fn::Interval box[3];
    SegmentBox(r, s.a, s.b, box);
    fn::Interval g = fn->Eval3(box[0], box[1], box[2]) - fn::Interval(threshold);
    return g.lo <= 0 && g.hi >= 0;
}

int Isosurface::Crossings(const Ray& r, double from, double to, double* out, int max) const {
    if (!(to > from)) return 0;
    double dl = glm::length(r.d);
    double eps = accuracy / dl;  // the leaf length in t
    Segment stack[128];
    int top = 0, n = 0;
    stack[top++] = {from, to, G(r(from)), G(r(to))};
    while (top > 0 && n < max) {
        Segment s = stack[--top];
        bool change = Negative(s.ga) != Negative(s.gb);
        bool leaf = s.b - s.a <= eps || top >= 126;
        if (!change) {
            if (!MayCross(r, s, dl)) continue;  // no surface on this segment
            if (leaf) continue;                 // no crossing longer than the accuracy
        } else if (leaf) {
            out[n++] = Refine(r, s.a, s.b, s.ga, s.gb);
            continue;
        }
        double m = 0.5 * (s.a + s.b);
        double gm = G(r(m));
        stack[top++] = {m, s.b, gm, s.gb};  // the back half waits under the front half
        stack[top++] = {s.a, m, s.ga, gm};
    }
    return n;
}

bool Isosurface::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double t0, t1;
    if (!Clip(r, &t0, &t1)) return false;
    // Container crossings within rounding of the origin are the face a spawned ray starts on.
    double window =
        64 * kMachineEpsilon *
        (MaxAbsComponent(r.o) + (sphere ? std::abs(radius) + MaxAbsComponent(center)
                                        : MaxAbsComponent(glm::max(Abs(lo), Abs(hi))))) /
        glm::length(r.d);
    if (t0 >= tMax || t1 <= window) return false;
    // The container's face where it cuts the solid (a closed isosurface).
    if (t0 > window && !open && Negative(G(r(t0)))) {
        *t = t0;
        *part = kContainer;
        return true;
    }
    double a = std::max(t0, 0.0), b = std::min(t1, tMax);
    double root;
    if (Crossings(r, a, b, &root, 1) == 1 && root > 0 && root < tMax) {
        *t = root;
        *part = kSurface;
        return true;
    }
    if (!open && t1 < tMax && Negative(G(r(t1)))) {
        *t = t1;
        *part = kContainer;
        return true;
    }
    return false;
}

void Isosurface::ObjectSpans(const Ray& r, SpanList* out) const {
    double t0, t1;
    if (!Clip(r, &t0, &t1) || !std::isfinite(t0) || !std::isfinite(t1)) return;
    double roots[kMaxRoots + 2];
    int n = 0;
    roots[n++] = t0;
    n += Crossings(r, t0, t1, roots + 1, kMaxRoots);
    roots[n++] = t1;
    for (int i = 0; i + 1 < n; ++i) {
        double a = roots[i], b = roots[i + 1];
        if (!(b > a) || !Negative(G(r(0.5 * (a + b))))) continue;
        bool capA = i == 0, capB = i + 2 == n;
        Boundary in{a, this, capA ? kContainer : kSurface, false, !(capA && open)};
        Boundary o{b, this, capB ? kContainer : kSurface, false, !(capB && open)};
        AppendSpan(out, in, o);
    }
}

bool Isosurface::ObjectInside(const dvec3& p) const { return InContainer(p) && Negative(G(p)); }

void Isosurface::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                                LocalGeometry* g) const {
    dvec3 p = r(t);
    g->p = p;
    double scale = MaxAbsComponent(p) + 1;
    dvec3 n(0.0);
    if (part == kContainer) {
        if (sphere) {
            n = p - center;
        } else {
            // The face the point lies on: the nearest one.
            double best = kInfinity;
            for (int i = 0; i < 3; ++i) {
                double dlo = std::abs(p[i] - lo[i]), dhi = std::abs(p[i] - hi[i]);
                if (dlo < best) best = dlo, n = dvec3(0.0), n[i] = -1;
                if (dhi < best) best = dhi, n = dvec3(0.0), n[i] = 1;
            }
        }
        g->pErr = dvec3(Gamma(8) * scale);
    } else {
        // The gradient by central differences, a step small against the accuracy.
        double h = std::max(accuracy * 1e-3, 1e-7 * scale);
        for (int i = 0; i < 3; ++i) {
            dvec3 e(0.0);
            e[i] = h;
            n[i] = (G(p + e) - G(p - e)) / (2 * h);
        }
        double len = glm::length(n);
        if (!(len > 0) || !std::isfinite(len)) {
            n = -r.d;
            len = glm::length(n);
        }
        // Where g's rounding lets the surface be: the width of g's enclosure at the point
        // divided by the gradient, plus the root's bracket (a few ULPs of t).
        fn::Interval gi = fn->Eval3(fn::Interval(p.x), fn::Interval(p.y), fn::Interval(p.z));
        double slack = std::isfinite(gi.Width()) ? gi.Width() / len : accuracy;
        double bracket = 8 * kMachineEpsilon * std::abs(t) * glm::length(r.d);
        g->pErr = dvec3(std::min(slack, accuracy) + bracket + Gamma(8) * scale);
    }
    g->n = glm::normalize(n);
    if (derivatives) {
        OrthonormalBasis(g->n, &g->dpdu, &g->dpdv);
        g->dndu = g->dndv = dvec3(0.0);
    }
}

}  // namespace snell::render
