// POV-Ray's noise against numbers printed by POV-Ray 3.7.0 (Debian's povray binary) with
// `#debug str(F(x, y, z), 0, 12)` for F = function { pattern { ... } }: bozo is Noise() itself,
// a `turbulence` warp on a gradient pattern exposes DTurbulence().
#include "function/noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace snell::fn {
namespace {

constexpr double kPrinted = 1.5e-12;  // the oracle prints 12 decimals

const glm::dvec3 kPoints[6] = {{0.1, 0.2, 0.3},     {1.5, -2.25, 3.125}, {-0.7, 0.01, -5.3},
                               {10.3, 20.7, -30.1}, {0, 0, 0},           {-0.5, 0.5, 0.25}};

TEST(Noise, OriginalGeneratorMatchesPovray) {
    // function { pattern { bozo noise_generator 1 } }
    const double expected[6] = {0.299242909010, 0.236615672989, 0.392297778102,
                                0.341538191695, 0.056580500000, 0.127885039062};
    for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(Noise(kPoints[i], NoiseGenerator::Original), expected[i], kPrinted) << i;
}

TEST(Noise, RangeCorrectedGeneratorMatchesPovray) {
    // function { pattern { bozo noise_generator 2 } } (2 is the default)
    const double expected[6] = {0.417192032657, 0.386513716601, 0.462775501861,
                                0.437910623039, 0.298322439308, 0.333251382760};
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(Noise(kPoints[i], NoiseGenerator::RangeCorrected), expected[i], kPrinted) << i;
        EXPECT_EQ(Noise(kPoints[i]), Noise(kPoints[i], NoiseGenerator::RangeCorrected));
    }
}

double Fraction(double x) { return x - std::floor(x); }

TEST(Noise, DNoiseMatchesPovrayAtCellCentres) {
    // gradient x|y|z warp { turbulence 0.01 octaves 1 } at (i + .5, (7i mod 13) + .5,
    // (3i mod 11) + .5): the pattern is frac(p + 0.01 * DNoise(p)) per axis.
    const double expected[6][3] = {
        {0.499134604712, 0.498004825062, 0.500736152438},
        {0.497784370625, 0.500251506500, 0.499407225875},
        {0.500320420225, 0.503662889812, 0.502098173812},
        {0.497492944375, 0.501714503750, 0.500819352750},
        {0.505130695000, 0.500770219125, 0.500168973438},
        {0.498824596962, 0.500128784188, 0.498279812750},
    };
    for (int i = 0; i < 6; ++i) {
        glm::dvec3 p(i + 0.5, (i * 7) % 13 + 0.5, (i * 3) % 11 + 0.5);
        glm::dvec3 d = DNoise(p);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(Fraction(p[k] + 0.01 * d[k]), expected[i][k], kPrinted) << i << " " << k;
    }
}

TEST(Noise, DTurbulenceMatchesPovray) {
    // gradient x warp { turbulence 0.1 octaves 1 } and warp { turbulence 0.1 octaves 4
    // omega 0.6 lambda 2.5 } (POV-Ray keeps omega and lambda in single precision).
    const glm::dvec3 p[2] = {{0.13, 0.27, 0.35}, {0.01, 0.01, 0.01}};
    const double oneOctave[2][3] = {{0.112396810128, 0.257596436702, 0.306799220270},
                                    {0.966644305507, 0.044938495806, 0.963147906446}};
    const double fourOctaves[2] = {0.121882285075, 0.921531981634};
    for (int i = 0; i < 2; ++i) {
        glm::dvec3 one = p[i] + 0.1 * DTurbulence(p[i], {1, 0.5, 2.0});
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(Fraction(one[k]), oneOctave[i][k], kPrinted);
        glm::dvec3 four = p[i] + 0.1 * DTurbulence(p[i], {4, double(0.6f), 2.5});
        EXPECT_NEAR(Fraction(four.x), fourOctaves[i], kPrinted);
    }
}

TEST(Noise, BozoWithTurbulenceMatchesPovray) {
    // bozo turbulence 0.7 (octaves 6, omega 0.5, lambda 2): Noise(p + 0.7 * DTurbulence(p)).
    const glm::dvec3 p[2] = {{0.13, 0.27, 0.35}, {10.3, 20.7, -30.1}};
    const double expected[2] = {0.292302900210, 0.419294961037};
    for (int i = 0; i < 2; ++i)
        EXPECT_NEAR(Noise(p[i] + 0.7 * DTurbulence(p[i], {})), expected[i], kPrinted);
}

TEST(Noise, ScalarTurbulenceSumsOctaves) {
    glm::dvec3 p(0.3, 1.7, -2.2);
    TurbulenceParams t{3, 0.5, 2.0};
    // The first octave is clipped to [0, 1] (measured; see noise.h).
    double expected = std::clamp(2 * Noise(p) - 0.5, 0.0, 1.0) + 0.5 * (2 * Noise(2.0 * p) - 0.5) +
                      0.25 * (2 * Noise(4.0 * p) - 0.5);
    EXPECT_DOUBLE_EQ(Turbulence(p, t, NoiseGenerator::RangeCorrected), expected);
    double original = Noise(p, NoiseGenerator::Original) +
                      0.5 * Noise(2.0 * p, NoiseGenerator::Original) +
                      0.25 * Noise(4.0 * p, NoiseGenerator::Original);
    EXPECT_DOUBLE_EQ(Turbulence(p, t, NoiseGenerator::Original), original);
}

TEST(Noise, StaysInRangeAndFiniteOnExtremeInput) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(Noise({nan, 0, 0}), 0.5);
    EXPECT_EQ(Noise({inf, 0, 0}), 0.5);
    EXPECT_EQ(DNoise({0, -inf, 0}), glm::dvec3(0.0));
    for (double big : {1e9, -1e9, 1e15, -1e300, 1e-300}) {
        double n = Noise({big, big * 0.5, -big});
        EXPECT_TRUE(n >= 0 && n <= 1) << big;
        glm::dvec3 d = DNoise({big, 3, big});
        EXPECT_TRUE(std::isfinite(d.x) && std::isfinite(d.y) && std::isfinite(d.z)) << big;
    }
    for (int i = 0; i < 1000; ++i) {
        glm::dvec3 p(i * 0.37 - 100, i * 1.13, -i * 0.71);
        for (NoiseGenerator g : {NoiseGenerator::Original, NoiseGenerator::RangeCorrected}) {
            double n = Noise(p, g);
            EXPECT_TRUE(n >= 0 && n <= 1);
        }
    }
}

TEST(Noise, IsPeriodicInTheHashPeriod) {
    glm::dvec3 p(0.3, 1.7, -2.2);
    EXPECT_NEAR(Noise(p), Noise(p + glm::dvec3(4096, 0, 0)), 1e-9);
    EXPECT_NEAR(Noise(p), Noise(p + glm::dvec3(0, -4096, 8192)), 1e-9);
}

}  // namespace
}  // namespace snell::fn
