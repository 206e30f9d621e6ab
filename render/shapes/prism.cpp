#include "render/shapes/prism.h"

#include "render/polynomial.h"

#include <algorithm>
#include <array>

namespace snell::render {

namespace {

/// The crossings of a piece's polynomial with zero on [0, 1] (see SignChangeRoots).
int Crossings01(const double* e, double f0, double f1, double* roots) {
    return SignChangeRoots(e, 3, 0.0, 1.0, f0, f1, roots);
}

// POV-Ray's spline pieces (prism and lathe use the same forms).
ProfileSegment LinearPiece(const dvec2& p0, const dvec2& p1) {
    return ProfileSegment::Make(dvec2(0.0), dvec2(0.0), p1 - p0, p0, p1);
}
/// From p1 to p2; p0 shapes the start tangent.
ProfileSegment QuadraticPiece(const dvec2& p0, const dvec2& p1, const dvec2& p2) {
    return ProfileSegment::Make(dvec2(0.0), 0.5 * p0 - p1 + 0.5 * p2, 0.5 * (p2 - p0), p1, p2);
}
/// Catmull-Rom from p1 to p2 with the neighbours p0 and p3.
ProfileSegment CubicPiece(const dvec2& p0, const dvec2& p1, const dvec2& p2, const dvec2& p3) {
    return ProfileSegment::Make(-0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3,
                                p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3, 0.5 * (p2 - p0), p1, p2);
}
ProfileSegment BezierPiece(const dvec2& p0, const dvec2& p1, const dvec2& p2, const dvec2& p3) {
    return ProfileSegment::Make(-p0 + 3.0 * p1 - 3.0 * p2 + p3, 3.0 * p0 - 6.0 * p1 + 3.0 * p2,
                                3.0 * (p1 - p0), p0, p3);
}

/// f of a piece along the 2D line k . p + k0 = 0.
void LineCoefficients(const ProfileSegment& s, const dvec2& k, double k0, double* e) {
    e[0] = glm::dot(k, s.d) + k0;
    e[1] = glm::dot(k, s.c);
    e[2] = glm::dot(k, s.b);
    e[3] = glm::dot(k, s.a);
}

/// Whether the line k . p + k0 = 0 can meet the rectangle [lo, hi].
bool LineMeetsBox(const dvec2& k, double k0, const dvec2& lo, const dvec2& hi) {
    double f[4] = {k.x * lo.x + k.y * lo.y + k0, k.x * hi.x + k.y * lo.y + k0,
                   k.x * lo.x + k.y * hi.y + k0, k.x * hi.x + k.y * hi.y + k0};
    bool anyNeg = false, anyPos = false;
    for (double v : f) {
        anyNeg |= v <= 0;
        anyPos |= v >= 0;
    }
    return anyNeg && anyPos;
}

}  // namespace

// ------------------------------------------------------------------------------ profile

void Profile::AddContour(std::vector<ProfileSegment> pieces) {
    if (pieces.empty()) return;
    contourStarts.push_back(segments.size());
    for (ProfileSegment& s : pieces) {
        // The convex hull of the Bezier control points bounds the piece.
        dvec2 b0 = s.d, b1 = s.d + s.c / 3.0, b2 = s.d + (2.0 * s.c + s.b) / 3.0;
        s.lo = glm::min(glm::min(glm::min(b0, b1), glm::min(b2, s.end)), s.start);
        s.hi = glm::max(glm::max(glm::max(b0, b1), glm::max(b2, s.end)), s.start);
        dvec2 pad = Gamma(4) * (glm::abs(s.lo) + glm::abs(s.hi));
        s.lo -= pad;
        s.hi += pad;
        s.degree = s.a != dvec2(0.0) ? 3 : (s.b != dvec2(0.0) ? 2 : 1);
        lo = glm::min(lo, s.lo);
        hi = glm::max(hi, s.hi);
        segments.push_back(s);
    }
    scale = std::max({scale, std::abs(lo.x), std::abs(lo.y), std::abs(hi.x), std::abs(hi.y)});
}

bool Profile::Inside(const dvec2& q) const {
    if (q.x < lo.x || q.x > hi.x || q.y < lo.y || q.y > hi.y) return false;
    int crossings = 0;
    for (const ProfileSegment& s : segments) {
        if (q.y < s.lo.y || q.y > s.hi.y || s.hi.x < q.x) continue;
        // The horizontal line v = q.v against the piece; crossings right of q count.
        double e[4] = {s.d.y - q.y, s.c.y, s.b.y, s.a.y};
        double roots[3];
        int n = Crossings01(e, s.start.y - q.y, s.end.y - q.y, roots);
        for (int i = 0; i < n; ++i)
            if (s.At(roots[i]).x > q.x) ++crossings;
    }
    return crossings % 2 == 1;
}

void Profile::Finish() {
    contourStarts.push_back(segments.size());
    for (std::size_t c = 0; c + 1 < contourStarts.size(); ++c) {
        std::size_t begin = contourStarts[c], end = contourStarts[c + 1];
        // Signed area of the contour, from a polyline through each piece.
        double area = 0;
        dvec2 prev = segments[begin].start;
        for (std::size_t i = begin; i < end; ++i) {
            for (int k = 1; k <= 8; ++k) {
                dvec2 p = segments[i].At(k / 8.0);
                area += prev.x * p.y - p.x * prev.y;
                prev = p;
            }
        }
        // An open chain (a lathe profile) counts as closed by the chord back to its start.
        dvec2 first = segments[begin].start;
        area += prev.x * first.y - first.x * prev.y;
        // Nesting parity: whether a point of this contour is inside the others.
        dvec2 probe = segments[begin].At(0.5);
        int crossings = 0;
        for (std::size_t i = 0; i < segments.size(); ++i) {
            if (i >= begin && i < end) continue;
            const ProfileSegment& s = segments[i];
            double e[4] = {s.d.y - probe.y, s.c.y, s.b.y, s.a.y};
            double roots[3];
            int n = Crossings01(e, s.start.y - probe.y, s.end.y - probe.y, roots);
            for (int k = 0; k < n; ++k)
                if (s.At(roots[k]).x > probe.x) ++crossings;
        }
        double sign = (area >= 0 ? 1.0 : -1.0) * (crossings % 2 == 1 ? -1.0 : 1.0);
        for (std::size_t i = begin; i < end; ++i) segments[i].outward = sign;
    }
    contourStarts.pop_back();
}

void AddSplineContours(SplineKind kind, const std::vector<dvec2>& p, Profile* profile) {
    const std::size_t n = p.size();
    std::vector<ProfileSegment> contour;
    auto close = [&]() {
        profile->AddContour(std::move(contour));
        contour.clear();
    };
    // The on-curve point the current sub-profile started from.
    std::size_t lead = kind == SplineKind::Linear || kind == SplineKind::Bezier ? 0 : 1;
    if (n <= lead) return;
    dvec2 first = p[lead];
    std::size_t i = 0;
    while (true) {
        switch (kind) {
            case SplineKind::Linear: {
                if (i + 1 >= n) return close();
                contour.push_back(LinearPiece(p[i], p[i + 1]));
                if (p[i + 1] == first) {
                    close();
                    i += 2;
                    if (i < n) first = p[i];
                } else {
                    i += 1;
                }
                break;
            }
            case SplineKind::Quadratic: {
                if (i + 2 >= n) return close();
                contour.push_back(QuadraticPiece(p[i], p[i + 1], p[i + 2]));
                if (p[i + 2] == first) {
                    close();
                    i += 3;
                    if (i + 1 < n) first = p[i + 1];
                } else {
                    i += 1;
                }
                break;
            }
            case SplineKind::Cubic: {
                if (i + 3 >= n) return close();
                contour.push_back(CubicPiece(p[i], p[i + 1], p[i + 2], p[i + 3]));
                if (p[i + 2] == first) {
                    close();
                    i += 4;
                    if (i + 1 < n) first = p[i + 1];
                } else {
                    i += 1;
                }
                break;
            }
            case SplineKind::Bezier: {
                if (i + 3 >= n) return close();
                contour.push_back(BezierPiece(p[i], p[i + 1], p[i + 2], p[i + 3]));
                const dvec2 p3 = p[i + 3];
                i += 4;
                if (p3 == first) {
                    close();
                    if (i < n) first = p[i];
                }
                break;
            }
        }
    }
}

void AddSplineChain(SplineKind kind, const std::vector<dvec2>& p, Profile* profile) {
    std::vector<ProfileSegment> chain;
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (kind == SplineKind::Linear && i + 1 < n) chain.push_back(LinearPiece(p[i], p[i + 1]));
        if (kind == SplineKind::Quadratic && i + 2 < n)
            chain.push_back(QuadraticPiece(p[i], p[i + 1], p[i + 2]));
        if (kind == SplineKind::Cubic && i + 3 < n)
            chain.push_back(CubicPiece(p[i], p[i + 1], p[i + 2], p[i + 3]));
        if (kind == SplineKind::Bezier && i % 4 == 0 && i + 3 < n)
            chain.push_back(BezierPiece(p[i], p[i + 1], p[i + 2], p[i + 3]));
    }
    profile->AddContour(std::move(chain));
}

void SortCrossings(double* t, std::uint32_t* part, int n) {
    for (int i = 1; i < n; ++i)
        for (int j = i; j > 0 && t[j] < t[j - 1]; --j) {
            std::swap(t[j], t[j - 1]);
            std::swap(part[j], part[j - 1]);
        }
}

// ------------------------------------------------------------------------------ prism

Prism::Prism(const Profile* profile, double height1, double height2, bool conic, bool open)
    : profile(profile),
      yLo(std::min(height1, height2)),
      yHi(std::max(height1, height2)),
      conic(conic),
      open(open) {}

Bounds3 Prism::ObjectBounds() const {
    dvec2 lo = profile->Lo(), hi = profile->Hi();
    if (!conic) return Bounds3(dvec3(lo.x, yLo, lo.y), dvec3(hi.x, yHi, hi.y)).Padded(Gamma(4));
    Bounds3 b;
    for (double y : {yLo, yHi})
        for (double u : {lo.x, hi.x})
            for (double v : {lo.y, hi.y}) b.Extend(dvec3(u * y, y, v * y));
    return b.Padded(Gamma(4));
}

bool Prism::WithinHeights(double y) const {
    double tol = 8 * kMachineEpsilon * (std::abs(yLo) + std::abs(yHi));
    return y >= yLo - tol && y <= yHi + tol;
}

template <class Visit>
void Prism::ForEachCrossing(const Ray& r, Visit&& visit) const {
    if (r.d.y != 0) {
        for (std::uint32_t cap = 0; cap < 2; ++cap) {
            double yc = cap == 0 ? yLo : yHi;
            if (conic && yc == 0) continue;
            double t = (yc - r.o.y) / r.d.y;
            dvec2 q(r.o.x + t * r.d.x, r.o.z + t * r.d.z);
            if (conic) q /= yc;
            if (profile->Inside(q) && !visit(t, cap, 0.0)) return;
        }
    }
    const auto& segs = profile->Segments();
    dvec2 k;
    double k0;
    if (!conic) {
        // The ray's shadow in the xz plane: k . p + k0 = 0.
        dvec2 d2(r.d.x, r.d.z), o2(r.o.x, r.o.z);
        if (d2 == dvec2(0.0)) return;
        k = dvec2(-d2.y, d2.x);
        k0 = -glm::dot(k, o2);
    } else {
        // The plane through the apex and the ray meets the y = 1 plane in a line.
        dvec3 nrm = glm::cross(r.o, r.d);
        if (nrm == dvec3(0.0)) return;
        k = dvec2(nrm.x, nrm.z);
        k0 = nrm.y;
    }
    double dd = r.d.x * r.d.x + r.d.z * r.d.z;
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const ProfileSegment& s = segs[i];
        if (!LineMeetsBox(k, k0, s.lo, s.hi)) continue;
        double e[4];
        LineCoefficients(s, k, k0, e);
        double roots[3];
        int n = Crossings01(e, glm::dot(k, s.start) + k0, glm::dot(k, s.end) + k0, roots);
        for (int j = 0; j < n; ++j) {
            dvec2 p = s.At(roots[j]);
            double t;
            if (!conic) {
                t = ((p.x - r.o.x) * r.d.x + (p.y - r.o.z) * r.d.z) / dd;
            } else {
                // The ray point with x = u y (or z = v y, whichever is better conditioned).
                double dx = r.d.x - p.x * r.d.y, dz = r.d.z - p.y * r.d.y;
                if (dx == 0 && dz == 0) continue;
                t = std::abs(dx) >= std::abs(dz) ? (p.x * r.o.y - r.o.x) / dx
                                                 : (p.y * r.o.y - r.o.z) / dz;
            }
            if (!WithinHeights(r.o.y + t * r.d.y)) continue;
            if (!visit(t, static_cast<std::uint32_t>(2 + i), roots[j])) return;
        }
    }
}

int Prism::Crossings(const Ray& r, double* t, std::uint32_t* part, int max) const {
    return SortedCrossings([&](auto&& visit) { ForEachCrossing(r, visit); }, t, part, max);
}

bool Prism::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    return NearestCrossing([&](auto&& visit) { ForEachCrossing(r, visit); }, tMax,
                           [&](double, std::uint32_t p, double) { return !(open && p < 2); }, t,
                           part);
}

void Prism::ObjectSpans(const Ray& r, SpanList* out) const {
    constexpr int kMax = 256;
    double t[kMax];
    std::uint32_t part[kMax];
    int n = Crossings(r, t, part, kMax);
    SpansFromCrossings(r, t, part, n, this, [&](const dvec3& p) { return ObjectInside(p); },
                       [&](std::uint32_t p) { return !(open && p < 2); }, out);
}

bool Prism::ObjectInside(const dvec3& p) const {
    if (!(p.y > yLo && p.y < yHi)) return false;
    if (!conic) return profile->Inside(dvec2(p.x, p.z));
    if (p.y == 0) return false;
    return profile->Inside(dvec2(p.x, p.z) / p.y);
}

void Prism::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                           LocalGeometry* g) const {
    if (part < 2) {
        double yc = part == 0 ? yLo : yHi;
        dvec3 p = r(t);
        p.y = yc;
        g->p = p;
        g->n = dvec3(0, part == 0 ? -1.0 : 1.0, 0);
        for (int i = 0; i < 3; ++i)
            g->pErr[i] = Gamma(5) * (std::abs(r.o[i]) + std::abs(t * r.d[i]));
        g->pErr.y = Gamma(1) * std::abs(yc);
        if (derivatives) {
            g->dpdu = dvec3(1, 0, 0);
            g->dpdv = dvec3(0, 0, 1);
            g->dndu = g->dndv = dvec3(0.0);
        }
        return;
    }
    const ProfileSegment& s = profile->Segments()[part - 2];
    // The piece's parameter of this crossing: the crossing of the piece nearest t.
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
    double y = r.o.y + t * r.d.y;
    double coeffs = MaxAbsComponent(dvec3(glm::abs(s.a) + glm::abs(s.b), 0.0)) +
                    MaxAbsComponent(dvec3(glm::abs(s.c) + glm::abs(s.d), 0.0));
    double yErr = Gamma(4) * (std::abs(r.o.y) + std::abs(t * r.d.y));
    if (!conic) {
        g->p = dvec3(q.x, y, q.y);
        g->n = dvec3(n2.x, 0, n2.y);
        g->pErr = dvec3(Gamma(12) * coeffs, yErr, Gamma(12) * coeffs);
        if (derivatives) {
            g->dpdu = dvec3(tan.x, 0, tan.y);
            g->dpdv = dvec3(0, 1, 0);
        }
    } else {
        y = std::clamp(y, yLo, yHi);
        g->p = dvec3(q.x * y, y, q.y * y);
        double side = y < 0 ? -1.0 : 1.0;
        g->n = side * dvec3(n2.x, -(n2.x * q.x + n2.y * q.y), n2.y);
        double e = Gamma(12) * coeffs * std::abs(y) + Gamma(4) * coeffs * yErr;
        g->pErr = dvec3(e, yErr, e);
        if (derivatives) {
            g->dpdu = y * dvec3(tan.x, 0, tan.y);
            g->dpdv = dvec3(q.x, 1, q.y);
        }
    }
    if (derivatives) g->dndu = g->dndv = dvec3(0.0);
}

// ------------------------------------------------------------------------------ polygon

Bounds3 Polygon::ObjectBounds() const {
    return Bounds3(dvec3(profile->Lo(), 0.0), dvec3(profile->Hi(), 0.0)).Padded(Gamma(2));
}

bool Polygon::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    if (r.d.z == 0) return false;
    double tHit = -r.o.z / r.d.z;
    if (!(tHit > 0 && tHit < tMax) || !OnProfile(r, tHit)) return false;
    *t = tHit;
    *part = 0;
    return true;
}

void Polygon::ObjectSpans(const Ray& r, SpanList* out) const {
    FlatFaceSpans(r, this, [&](double t) { return OnProfile(r, t); }, out);
}

void Polygon::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                             LocalGeometry* g) const {
    FlatFaceGeometry(r, t, derivatives, g);
}

}  // namespace snell::render
