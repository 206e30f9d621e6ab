// The analytic checker filter against brute-force numerical integration of POV-Ray's point
// rule, plus its limits (tiny, huge and degenerate footprints).

#include "render/texture/checker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace snell::render {
namespace {

/// The square wave as the definition states it: +1 on even cells, -1 on odd ones.
double Q(double x) { return std::fmod(std::abs(std::floor(x)), 2.0) == 0.0 ? 1.0 : -1.0; }

/// Midpoint rule with n samples of q over [c - h, c + h], optionally tent-weighted.
double BruteMean(double c, double h, int n, bool tent) {
    double sum = 0.0, weights = 0.0;
    for (int i = 0; i < n; ++i) {
        double u = -1.0 + (i + 0.5) * 2.0 / n;  // in (-1, 1)
        double w = tent ? 1.0 - std::abs(u) : 1.0;
        sum += w * Q(c + u * h);
        weights += w;
    }
    return sum / weights;
}

/// Error bound of the midpoint rule for a step function: each jump inside the interval moves
/// the mean by at most (jump 2) * (sample spacing / interval) / 2 = 1/n ... for the tent the
/// weight is at most 1, so the same bound holds relative to its mean weight 1/2: 2/n.
double BruteTolerance(double h, int n, bool tent) {
    double jumps = std::ceil(2.0 * h) + 1.0;
    return jumps * (tent ? 2.0 : 1.0) / n + 1e-12;
}

TEST(CheckerPoint, FollowsPovRayRuleWithItsOffset) {
    EXPECT_EQ(CheckerPoint({0.5, 0.5, 0.5}), 0.0);
    EXPECT_EQ(CheckerPoint({1.5, 0.5, 0.5}), 1.0);
    EXPECT_EQ(CheckerPoint({1.5, 1.5, 0.5}), 0.0);
    EXPECT_EQ(CheckerPoint({1.5, 1.5, 1.5}), 1.0);
    EXPECT_EQ(CheckerPoint({-0.5, 0.5, 0.5}), 1.0);
    // POV-Ray 3.7 adds EPSILON = 1e-10 before flooring: the boundary sits at k - 1e-10.
    EXPECT_EQ(CheckerPoint({1.0 - 5e-11, 0.5, 0.5}), 1.0);
    EXPECT_EQ(CheckerPoint({1.0 - 2e-10, 0.5, 0.5}), 0.0);
    EXPECT_EQ(CheckerPoint({-5e-11, 0.5, 0.5}), 0.0);
    EXPECT_EQ(CheckerPoint({-2e-10, 0.5, 0.5}), 1.0);
    // A plane at y = 0 is therefore inside a cell, not on a boundary.
    EXPECT_EQ(CheckerPoint({0.5, 0.0, 0.5}), CheckerPoint({0.5, 1e-9, 0.5}));
    EXPECT_EQ(CheckerPoint({0.5, 0.0, 0.5}), CheckerPoint({0.5, -5e-11, 0.5}));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(CheckerPoint({nan, 0, 0}), 0.5);
    EXPECT_EQ(CheckerPoint({std::numeric_limits<double>::infinity(), 0, 0}), 0.5);
}

TEST(SquareWave, BoxMeanMatchesDenseIntegrationForRandomBoxes) {
    std::mt19937_64 rng(20240607);
    std::uniform_real_distribution<double> centre(-1000.0, 1000.0);
    std::uniform_real_distribution<double> logWidth(std::log(1e-9), std::log(12.0));
    const int n = 100000;
    for (int i = 0; i < 200; ++i) {
        double c = centre(rng), h = std::exp(logWidth(rng));
        double exact = SquareWaveBoxMean(c, h);
        EXPECT_NEAR(exact, BruteMean(c, h, n, false), BruteTolerance(h, n, false))
            << "c=" << c << " h=" << h;
    }
}

TEST(SquareWave, TentMeanMatchesDenseIntegrationForRandomBoxes) {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<double> centre(-1000.0, 1000.0);
    std::uniform_real_distribution<double> logWidth(std::log(1e-9), std::log(12.0));
    const int n = 100000;
    for (int i = 0; i < 200; ++i) {
        double c = centre(rng), h = std::exp(logWidth(rng));
        double exact = SquareWaveTentMean(c, h);
        EXPECT_NEAR(exact, BruteMean(c, h, n, true), BruteTolerance(h, n, true))
            << "c=" << c << " h=" << h;
    }
}

TEST(SquareWave, TinyBoxesAroundBoundariesAreExact) {
    // Straddling the boundary at 3: the mean is the signed share of each side.
    for (double frac : {0.1, 0.25, 0.5, 0.9}) {
        for (double h : {1e-3, 1e-7, 1e-11}) {
            double c = 3.0 + (2.0 * frac - 1.0) * h;  // fraction frac of the box lies above 3
            double expected = (1.0 - frac) * Q(2.5) + frac * Q(3.5);
            EXPECT_NEAR(SquareWaveBoxMean(c, h), expected, 1e-4) << frac << " " << h;
        }
    }
    // Far from the origin, tiny boxes inside one cell are exact point samples.
    EXPECT_EQ(SquareWaveBoxMean(1e9 + 0.5, 1e-6), Q(1e9 + 0.5));
    EXPECT_EQ(SquareWaveTentMean(-1e9 + 0.5, 1e-6), Q(-1e9 + 0.5));
    EXPECT_EQ(SquareWaveBoxMean(0.5, 0.0), 1.0);
    EXPECT_EQ(SquareWaveBoxMean(1.5, -1.0), -1.0);  // negative width: a point
}

TEST(SquareWave, HugeBoxesObeyTheExactBoundAndVanishBeyondTheLimit) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> centre(-1e6, 1e6);
    std::uniform_real_distribution<double> logWidth(std::log(20.0), std::log(1e12));
    for (int i = 0; i < 200; ++i) {
        double c = centre(rng), h = std::exp(logWidth(rng));
        // |integral of q| <= 1 over any interval (its antiderivative is a triangle wave of
        // height 1), so the box mean is at most 1/(2h); the tent mean at most 1/h.
        EXPECT_LE(std::abs(SquareWaveBoxMean(c, h)), 1.0 / (2.0 * h) + 1e-15) << c << " " << h;
        EXPECT_LE(std::abs(SquareWaveTentMean(c, h)), 1.0 / h + 1e-12) << c << " " << h;
    }
    EXPECT_EQ(SquareWaveBoxMean(0.3, 2.0 * kCheckerWideLimit), 0.0);
    EXPECT_EQ(SquareWaveTentMean(0.3, 2.0 * kCheckerWideLimit), 0.0);
    EXPECT_EQ(SquareWaveBoxMean(0.3, std::numeric_limits<double>::infinity()), 0.0);
    EXPECT_EQ(SquareWaveBoxMean(0.3, std::numeric_limits<double>::quiet_NaN()), 1.0);
}

TEST(CheckerFiltered, MatchesThreeDimensionalDenseIntegration) {
    // Integrates POV-Ray's point rule itself over the box, so the product structure and the
    // offset are checked, not assumed.
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> centre(-20.0, 20.0);
    std::uniform_real_distribution<double> width(0.0, 1.5);
    const int n = 96;
    for (CheckerFilterShape shape : {CheckerFilterShape::Box, CheckerFilterShape::Tent}) {
        bool tent = shape == CheckerFilterShape::Tent;
        for (int box = 0; box < 8; ++box) {
            glm::dvec3 p(centre(rng), centre(rng), centre(rng));
            glm::dvec3 h(width(rng), width(rng), width(rng));
            if (box == 0) h.z = 0.0;  // a flat footprint, as on a plane
            double sum = 0.0, weights = 0.0;
            for (int i = 0; i < n; ++i) {
                double ux = -1.0 + (i + 0.5) * 2.0 / n;
                for (int j = 0; j < n; ++j) {
                    double uy = -1.0 + (j + 0.5) * 2.0 / n;
                    for (int k = 0; k < n; ++k) {
                        double uz = -1.0 + (k + 0.5) * 2.0 / n;
                        double w =
                            tent ? (1 - std::abs(ux)) * (1 - std::abs(uy)) * (1 - std::abs(uz))
                                 : 1.0;
                        sum += w * CheckerPoint(p + glm::dvec3(ux, uy, uz) * h);
                        weights += w;
                    }
                }
            }
            double tolerance = 0.0;
            for (int a = 0; a < 3; ++a) tolerance += BruteTolerance(h[a], n, tent) / 2.0;
            EXPECT_NEAR(CheckerFiltered(p, h, shape), sum / weights, tolerance + 1e-9)
                << "p=" << p.x << "," << p.y << "," << p.z << " h=" << h.x << "," << h.y << ","
                << h.z << " tent=" << tent;
        }
    }
}

TEST(CheckerFiltered, ApproachesTheHalfBlendMonotonicallyAsTheFootprintGrows) {
    // Centred in a cell (POV-Ray's offset included), a cube of edge 2k+1 holds one more cell
    // of the centre's parity than of the other on each axis: contrast (1/(2k+1))^3 / 2.
    glm::dvec3 centre(0.5 - kCheckerOffset, 2.5 - kCheckerOffset, -3.5 - kCheckerOffset);
    double previous = 1.0;
    for (int k = 0; k < 30; ++k) {
        double h = k + 0.5;
        double v = CheckerFiltered(centre, glm::dvec3(h), CheckerFilterShape::Box);
        double contrast = std::abs(v - 0.5);
        EXPECT_NEAR(contrast, 0.5 / std::pow(2.0 * k + 1.0, 3.0), 1e-12) << k;
        EXPECT_LT(contrast, previous) << k;
        previous = contrast;
    }
    // For any centre and growing widths the contrast stays under an envelope that decreases
    // to zero, and is exactly zero beyond the wide limit.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> coord(-50.0, 50.0);
    for (int trial = 0; trial < 50; ++trial) {
        glm::dvec3 p(coord(rng), coord(rng), coord(rng));
        for (double h = 1e-3; h < 1e8; h *= 1.7) {
            for (CheckerFilterShape shape : {CheckerFilterShape::Box, CheckerFilterShape::Tent}) {
                double bound = shape == CheckerFilterShape::Box ? 1.0 / (2.0 * h) : 1.0 / h;
                double contrast = std::abs(CheckerFiltered(p, glm::dvec3(h), shape) - 0.5);
                EXPECT_LE(contrast, 0.5 * std::pow(std::min(1.0, bound), 3.0) + 1e-12)
                    << h << " shape " << static_cast<int>(shape);
            }
        }
        EXPECT_EQ(CheckerFiltered(p, glm::dvec3(2 * kCheckerWideLimit), CheckerFilterShape::Box),
                  0.5);
        // One wide axis is enough: averaging out one axis of a parity pattern gives 0.5.
        EXPECT_EQ(CheckerFiltered(p, glm::dvec3(0.01, 4 * kCheckerWideLimit, 0.02),
                                  CheckerFilterShape::Tent),
                  0.5);
    }
}

TEST(CheckerFiltered, DegenerateInputsStayFinite) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    glm::dvec3 p(0.2, 0.3, 0.4);
    for (CheckerFilterShape shape : {CheckerFilterShape::Box, CheckerFilterShape::Tent}) {
        EXPECT_EQ(CheckerFiltered(p, glm::dvec3(0.0), shape), CheckerPoint(p));
        EXPECT_EQ(CheckerFiltered(p, glm::dvec3(inf), shape), 0.5);
        EXPECT_EQ(CheckerFiltered(p, glm::dvec3(nan, 0, 0), shape), 0.5);
        EXPECT_EQ(CheckerFiltered(glm::dvec3(nan), glm::dvec3(0.1), shape), 0.5);
        EXPECT_EQ(CheckerFiltered(glm::dvec3(inf, 0, 0), glm::dvec3(0.1), shape), 0.5);
        double v = CheckerFiltered(glm::dvec3(1e300, -1e300, 1e15), glm::dvec3(1e-300), shape);
        EXPECT_TRUE(v == 0.0 || v == 1.0) << v;
        double w = CheckerFiltered(glm::dvec3(1e15, 0.5, 0.5), glm::dvec3(0.7), shape);
        EXPECT_TRUE(std::isfinite(w));
        EXPECT_GE(w, 0.0);
        EXPECT_LE(w, 1.0);
    }
}

TEST(CheckerHalfWidths, MatchTheFootprintsVariance) {
    Footprint fp;
    fp.dpdx = {0.4, 0, 0};
    fp.dpdy = {0, 0.1, 0};
    // Axis-aligned: the box is exactly the pixel parallelogram.
    glm::dvec3 h = CheckerHalfWidths(fp, CheckerFilterShape::Box);
    EXPECT_DOUBLE_EQ(h.x, 0.2);
    EXPECT_DOUBLE_EQ(h.y, 0.05);
    EXPECT_EQ(h.z, 0.0);
    // A rotated square pixel: tighter than the bounding box (0.5 * (|a| + |b|)).
    double s = std::sqrt(0.5);
    fp.dpdx = {s, s, 0};
    fp.dpdy = {-s, s, 0};
    h = CheckerHalfWidths(fp, CheckerFilterShape::Box);
    EXPECT_NEAR(h.x, 0.5, 1e-15);
    EXPECT_LT(h.x, 0.5 * (s + s));
    // The tent has the same variance: h_tent^2 / 6 = h_box^2 / 3.
    glm::dvec3 t = CheckerHalfWidths(fp, CheckerFilterShape::Tent);
    EXPECT_NEAR(t.x, h.x * std::sqrt(2.0), 1e-15);
    // The distance cube adds isotropically; huge derivatives do not overflow.
    Footprint cube;
    cube.cube = 0.3;
    EXPECT_EQ(CheckerHalfWidths(cube, CheckerFilterShape::Box), glm::dvec3(0.15));
    Footprint huge;
    huge.dpdx = glm::dvec3(kMaxDerivative);
    huge.dpdy = glm::dvec3(-kMaxDerivative);
    glm::dvec3 hh = CheckerHalfWidths(huge, CheckerFilterShape::Box);
    EXPECT_TRUE(std::isfinite(hh.x));
    EXPECT_NEAR(hh.x, 0.5 * std::sqrt(2.0) * kMaxDerivative, 1.0);
}

/// Midpoint rule over the footprint parallelogram p + a*dpdx + b*dpdy, |a|,|b| <= 1/2.
double BruteFootprintMean(const glm::dvec3& p, const Footprint& fp, int n) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            double a = (i + 0.5) / n - 0.5, b = (j + 0.5) / n - 0.5;
            sum += CheckerPoint(p + a * fp.dpdx + b * fp.dpdy);
        }
    return sum / (static_cast<double>(n) * n);
}

TEST(CheckerFootprintMean, AxisAlignedAndRoundFootprintsUseTheExactBox) {
    Footprint fp;
    fp.dpdx = {0.8, 0, 0};
    fp.dpdy = {0, 0, 0.6};
    EXPECT_EQ(CheckerProbeCount(fp), 2);  // 0.8 / 0.6 rounds up
    fp.dpdx = {0.5, 0, 0};
    fp.dpdy = {0, 0, 0.5};
    EXPECT_EQ(CheckerProbeCount(fp), 1);
    glm::dvec3 p(0.3, 1e-3, 0.7);
    EXPECT_EQ(CheckerFootprintMean(p, fp, CheckerHalfWidths(fp, CheckerFilterShape::Box),
                                   CheckerFilterShape::Box),
              CheckerFiltered(p, CheckerHalfWidths(fp, CheckerFilterShape::Box),
                              CheckerFilterShape::Box));
    // Tiny or very wide footprints and the distance cube need no probes either.
    fp.dpdx = {0.1, 0, 0};
    fp.dpdy = {0, 0, 0.001};
    EXPECT_EQ(CheckerProbeCount(fp), 1);
    fp.dpdx = {40, 0, 0};
    fp.dpdy = {0, 0, 3};
    EXPECT_EQ(CheckerProbeCount(fp), 1);
    Footprint cube;
    cube.cube = 5.0;
    EXPECT_EQ(CheckerProbeCount(cube), 1);
    // A segment (no short side) gets the most probes; the count never exceeds the cap.
    fp.dpdx = {3, 0, 3};
    fp.dpdy = {0, 0, 0};
    EXPECT_EQ(CheckerProbeCount(fp), kMaxCheckerProbes);
}

TEST(CheckerFootprintMean, ThinFootprintAlongTheDiagonalKeepsItsColour) {
    // Along a checker's diagonal every cell has the same colour: a thin footprint lying on it
    // sees that colour, which one separable box around the footprint averages to grey.
    Footprint fp;
    fp.dpdx = {4.0, 0, 4.0};
    fp.dpdy = {0.05, 0, -0.05};
    glm::dvec3 p(0.5, 0.5, 0.5);  // on the diagonal through the cell centres
    double brute = BruteFootprintMean(p, fp, 400);
    double probes = CheckerFootprintMean(p, fp, CheckerHalfWidths(fp, CheckerFilterShape::Box),
                                         CheckerFilterShape::Box);
    double box =
        CheckerFiltered(p, CheckerHalfWidths(fp, CheckerFilterShape::Box), CheckerFilterShape::Box);
    EXPECT_LT(brute, 0.1);  // nearly all of the first colour
    EXPECT_NEAR(probes, brute, 0.06);
    EXPECT_NEAR(box, 0.5, 0.05);  // what the single box makes of it
}

TEST(CheckerFootprintMean, ThinRotatedFootprintsAreFarCloserToTheIntegralThanOneBox) {
    // Random thin parallelograms at random angles, as grazing views of a checker plane give.
    // The probes are an approximation: the test bounds their RMS error and requires a clear
    // gain over the single variance-matched box.
    std::mt19937_64 rng(1999);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double probeSq = 0.0, boxSq = 0.0, worst = 0.0;
    const int trials = 100;
    for (int t = 0; t < trials; ++t) {
        double angle = 2.0 * 3.141592653589793 * unit(rng);
        double longSide = 1.0 + 5.0 * unit(rng), shortSide = longSide * (0.02 + 0.2 * unit(rng));
        glm::dvec3 along(std::cos(angle), 0, std::sin(angle)), across(-along.z, 0, along.x);
        Footprint fp;
        fp.dpdx = longSide * along;
        fp.dpdy = shortSide * across;
        glm::dvec3 p(20.0 * unit(rng), 0.25, 20.0 * unit(rng));
        double brute = BruteFootprintMean(p, fp, 250);
        double probes = CheckerFootprintMean(p, fp, CheckerHalfWidths(fp, CheckerFilterShape::Box),
                                             CheckerFilterShape::Box);
        double box = CheckerFiltered(p, CheckerHalfWidths(fp, CheckerFilterShape::Box),
                                     CheckerFilterShape::Box);
        probeSq += (probes - brute) * (probes - brute);
        boxSq += (box - brute) * (box - brute);
        worst = std::max(worst, std::abs(probes - brute));
    }
    double probeRms = std::sqrt(probeSq / trials), boxRms = std::sqrt(boxSq / trials);
    EXPECT_LT(probeRms, 0.015) << "box RMS " << boxRms;  // measured 0.007 against 0.11
    EXPECT_LT(probeRms, boxRms / 5.0) << "box RMS " << boxRms;
    EXPECT_LT(worst, 0.08);
}

}  // namespace
}  // namespace snell::render
