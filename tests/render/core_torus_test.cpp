// The torus against a long-double oracle on many rays, grazing ones and thin tori included
// (no speckles: every crossing that is not a vanishing sliver is found, at the right t), and
// the polynomial root isolation it builds on.

#include "tests/render/core_test_util.h"

#include "render/polynomial.h"
#include "render/shapes/torus.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace snell::render {
namespace {

using testing::RandomDirection;

/// Crossings of the tube surface along a ray, in long double: dense samples, every local
/// minimum refined by golden-section search (so thin grazing chords are not stepped over),
/// then bisection of every sign change.
std::vector<long double> OracleRoots(const Ray& r, double major, double minor, double t0,
                                     double t1) {
    auto g = [&](long double t) {
        long double x = r.o.x + t * r.d.x, y = r.o.y + t * r.d.y, z = r.o.z + t * r.d.z;
        long double rho = std::sqrt(x * x + z * z);
        return std::hypot(rho - major, y) - static_cast<long double>(minor);
    };
    const int n = 4000;
    std::vector<std::pair<long double, long double>> pts;
    for (int i = 0; i <= n; ++i) {
        long double t = t0 + (t1 - t0) * static_cast<long double>(i) / n;
        pts.push_back({t, g(t)});
    }
    std::vector<std::pair<long double, long double>> extra;
    for (int i = 1; i < n; ++i) {
        if (!(pts[i].second <= pts[i - 1].second && pts[i].second <= pts[i + 1].second)) continue;
        long double a = pts[i - 1].first, b = pts[i + 1].first;
        const long double phi = 0.6180339887498948482L;
        for (int k = 0; k < 200; ++k) {
            long double c = b - phi * (b - a), d = a + phi * (b - a);
            if (g(c) < g(d))
                b = d;
            else
                a = c;
        }
        long double m = 0.5L * (a + b);
        extra.push_back({m, g(m)});
    }
    pts.insert(pts.end(), extra.begin(), extra.end());
    std::sort(pts.begin(), pts.end());
    std::vector<long double> roots;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
        long double a = pts[i].first, b = pts[i + 1].first, ga = pts[i].second;
        if ((ga < 0) == (pts[i + 1].second < 0)) continue;
        for (int k = 0; k < 200; ++k) {
            long double m = 0.5L * (a + b);
            if ((g(m) < 0) == (ga < 0))
                a = m;
            else
                b = m;
        }
        roots.push_back(0.5L * (a + b));
    }
    return roots;
}

struct TorusCase {
    double major, minor;
};

class TorusOracle : public ::testing::TestWithParam<TorusCase> {};

TEST_P(TorusOracle, MatchesTheOracleOnRandomAndGrazingRays) {
    const TorusCase tc = GetParam();
    Torus torus(tc.major, tc.minor);
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int mismatches = 0, hits = 0, grazing = 0;
    const double outer = tc.major + tc.minor;
    for (int i = 0; i < 800; ++i) {
        // A point on the surface, and a direction nearly tangent to it (grazing by eps), or a
        // random direction.
        double a = 2 * M_PI * u(rng), b = 2 * M_PI * u(rng);
        dvec3 radial(std::cos(a), 0, std::sin(a));
        dvec3 n = std::cos(b) * radial + dvec3(0, std::sin(b), 0);
        dvec3 p = tc.major * radial + tc.minor * n;
        dvec3 dir;
        if (i % 2 == 0) {
            dvec3 t1, t2;
            OrthonormalBasis(n, &t1, &t2);
            double phi = 2 * M_PI * u(rng);
            double eps = std::pow(10.0, -1 - 7 * u(rng)) * (u(rng) < 0.5 ? 1 : -1);
            dir = glm::normalize(std::cos(phi) * t1 + std::sin(phi) * t2 - eps * n);
            ++grazing;
        } else {
            dir = RandomDirection(rng);
        }
        dvec3 origin = p - dir * (3 * outer);
        Ray ray(origin, dir);
        std::vector<long double> roots = OracleRoots(ray, tc.major, tc.minor, 0, 6 * outer);
        Hit hit;
        bool found = torus.Intersect(ray, &hit, false);
        // Oracle crossings come in pairs. A pair whose chord dips less than 1e-13 of the size
        // into the tube is a sliver below double precision's resolution of the surface
        // (rounding of the coordinates alone is 1e-16 of the size): either answer is right.
        auto depthOf = [&](long double first, long double second) {
            long double lo = first, hi = second;
            const long double phi = 0.6180339887498948482L;
            auto gl = [&](long double t) {
                long double x = origin.x + t * dir.x, y = origin.y + t * dir.y,
                            z = origin.z + t * dir.z;
                return std::hypot(std::sqrt(x * x + z * z) - tc.major, y) - tc.minor;
            };
            for (int k = 0; k < 200; ++k) {
                long double c = hi - phi * (hi - lo), d = lo + phi * (hi - lo);
                if (gl(c) < gl(d))
                    hi = d;
                else
                    lo = c;
            }
            return -gl(0.5L * (lo + hi));
        };
        long double firstReal = -1;
        for (std::size_t k = 0; k + 1 < roots.size(); k += 2) {
            if (depthOf(roots[k], roots[k + 1]) > 1e-13L * outer) {
                firstReal = roots[k];
                break;
            }
        }
        auto gAt = [&](long double t) {
            long double x = origin.x + t * dir.x, y = origin.y + t * dir.y,
                        z = origin.z + t * dir.z;
            return std::hypot(std::sqrt(x * x + z * z) - tc.major, y) - tc.minor;
        };
        if (firstReal < 0) {
            // Only slivers (or nothing): a hit is fine if it lies on the surface to within
            // the sliver depth.
            if (found && std::abs(gAt(hit.t)) > 1e-13L * outer) {
                ++mismatches;
                ADD_FAILURE() << "spurious hit t " << hit.t << " oracle roots " << roots.size();
            }
            continue;
        }
        ++hits;
        if (!found) {
            ++mismatches;
            ADD_FAILURE() << "missed crossing at " << static_cast<double>(firstReal) << " of "
                          << roots.size() << " (grazing " << (i % 2 == 0) << ")";
            continue;
        }
        // t accuracy: a few ULPs of the size, amplified by 1/cos for grazing crossings.
        long double h = 1e-7L * outer;
        long double slope = std::abs((gAt(firstReal + h) - gAt(firstReal - h)) / (2 * h));
        double tolerance = 1e-12 * outer + 4e-15 * outer / std::max<double>(slope, 1e-8);
        bool sliverFirst = roots.front() < firstReal - 1e-12L;
        if (!sliverFirst && std::abs(hit.t - static_cast<double>(firstReal)) > tolerance) {
            ++mismatches;
            ADD_FAILURE() << "t " << hit.t << " oracle " << static_cast<double>(firstReal)
                          << " slope " << static_cast<double>(slope);
        }
    }
    EXPECT_GT(grazing, 300);
    EXPECT_GT(hits, 150);
    EXPECT_EQ(mismatches, 0) << "R " << tc.major << " r " << tc.minor;
}

INSTANTIATE_TEST_SUITE_P(Shapes, TorusOracle,
                         ::testing::Values(TorusCase{1.0, 0.4}, TorusCase{1.0, 1e-2},
                                           TorusCase{1.0, 1e-4}, TorusCase{3e5, 1e5},
                                           TorusCase{2e-6, 1e-8}));

TEST(CorePolynomial, FindsAllRootsOfQuarticsWithKnownRoots) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int trial = 0; trial < 2000; ++trial) {
        double r[4];
        for (double& x : r) x = u(rng);
        // Close pairs: separable from the expanded coefficients (1e-6 apart is not, in double:
        // the dip between them is below the rounding of coefficients near 1e4).
        if (trial % 4 == 0) r[1] = r[0] + 1e-3;
        std::sort(r, r + 4);
        // Expand (x - r0)(x - r1)(x - r2)(x - r3).
        double c[5] = {1, 0, 0, 0, 0};
        for (int k = 0; k < 4; ++k) {
            double next[5] = {0, 0, 0, 0, 0};
            for (int j = 0; j <= k; ++j) {
                next[j + 1] += c[j];
                next[j] -= r[k] * c[j];
            }
            std::copy(next, next + 5, c);
        }
        double roots[4];
        int n = RealRoots(c, 4, -11, 11, roots);
        ASSERT_EQ(n, 4) << trial;
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(roots[k], r[k], 1e-6) << trial;
    }
    // No real roots: x^4 + 1; a double root: (x-1)^2 (x+2)(x-3).
    double none[5] = {1, 0, 0, 0, 1};
    double roots[4];
    EXPECT_EQ(RealRoots(none, 4, -10, 10, roots), 0);
    double twice[5] = {-6, 11, -3, -3, 1};  // (x-1)^2 (x+2)(x-3)
    int n = RealRoots(twice, 4, -10, 10, roots);
    EXPECT_GE(n, 2);
    EXPECT_NEAR(roots[0], -2, 1e-12);
    EXPECT_NEAR(roots[n - 1], 3, 1e-12);
}

}  // namespace
}  // namespace snell::render
