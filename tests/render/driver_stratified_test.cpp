// Stratified supersampling converges to the pixel integral: the error against the exact
// box-filtered image falls as the sample count grows.

#include "tests/render/driver_fake_tracer.h"

#include "render/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace snell::render {
namespace {

using testing::FakeTracer;

constexpr int kSize = 12;

// A half-plane with a slanted edge: pixel integrals have a closed form (the covered area of
// each pixel), and point samples alias along the edge.
constexpr double kA = 0.83, kB = 0.31, kC = 0.47;  // bright where kA*u + kB*v > kC
glm::dvec3 HalfPlane(double u, double v) { return glm::dvec3(kA * u + kB * v > kC ? 1.0 : 0.0); }

// Area of {(s, t) in pixel : kA*s + kB*t > kC}, integrated exactly over s per column of t
// with a fine midpoint rule in t (the integrand in t is piecewise linear, error ~ 1e-9).
double Coverage(int px, int py) {
    const int n = 4000;
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
        double v = (py + (j + 0.5) / n) / kSize;
        double uEdge = (kC - kB * v) / kA;  // bright for u > uEdge
        double u0 = static_cast<double>(px) / kSize, u1 = (px + 1.0) / kSize;
        double covered = std::clamp((u1 - std::max(u0, uEdge)) / (u1 - u0), 0.0, 1.0);
        sum += covered;
    }
    return sum / n;
}

double Rmse(const Image& image, const std::vector<double>& reference) {
    double e = 0.0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        double d = image.pixels[i].x - reference[i];
        e += d * d;
    }
    return std::sqrt(e / image.pixels.size());
}

TEST(DriverStratified, ErrorFallsWithSamplesPerPixel) {
    std::vector<double> reference;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) reference.push_back(Coverage(x, y));
    FakeTracer tracer(HalfPlane);
    RenderSettings s;
    s.width = s.height = kSize;
    s.antiAlias = AntiAlias::Stratified;
    double previous = 1e9;
    double at4 = 0.0;
    for (int spp : {1, 4, 16, 64, 256}) {
        s.samplesPerPixel = spp;
        double e = Rmse(RenderImage(tracer, s).image, reference);
        EXPECT_LT(e, previous) << "spp " << spp;
        if (spp == 4) at4 = e;
        previous = e;
    }
    // Stratified sampling of an edge converges at least as fast as 1/sqrt(spp): 64x the
    // samples at least 8x less error (in practice more, ~ spp^-0.75).
    EXPECT_LT(previous, at4 / 8.0);
    EXPECT_LT(previous, 0.01);
}

TEST(DriverStratified, SampleCountIsRoundedToASquare) {
    EXPECT_EQ(StratifiedGridSize(1), 1);
    EXPECT_EQ(StratifiedGridSize(10), 3);
    EXPECT_EQ(StratifiedGridSize(13), 4);
    EXPECT_EQ(StratifiedGridSize(0), 1);
    FakeTracer tracer(HalfPlane);
    RenderSettings s;
    s.width = 3;
    s.height = 2;
    s.antiAlias = AntiAlias::Stratified;
    s.samplesPerPixel = 10;
    s.keepSampleCounts = true;
    RenderResult r = RenderImage(tracer, s);
    for (std::uint32_t n : r.sampleCounts) EXPECT_EQ(n, 9u);
    EXPECT_EQ(r.samples, 54u);
}

TEST(DriverStratified, SamplesStayInsideTheirStrata) {
    for (int k : {1, 2, 5})
        for (int j = 0; j < k; ++j)
            for (int i = 0; i < k; ++i)
                for (int p = 0; p < 20; ++p) {
                    glm::dvec2 o = StratifiedOffset(p, 3 * p, i, j, k, 1.0);
                    EXPECT_GE(o.x + 0.5, static_cast<double>(i) / k);
                    EXPECT_LT(o.x + 0.5, (i + 1.0) / k);
                    EXPECT_GE(o.y + 0.5, static_cast<double>(j) / k);
                    EXPECT_LT(o.y + 0.5, (j + 1.0) / k);
                }
    // Without jitter the samples are the stratum centres.
    glm::dvec2 c = StratifiedOffset(7, 7, 1, 0, 2, 0.0);
    EXPECT_DOUBLE_EQ(c.x, 0.25);
    EXPECT_DOUBLE_EQ(c.y, -0.25);
}

TEST(DriverStratified, FootprintShrinksWithTheSamplingRate) {
    // The tracer gets the sample spacing (one pixel / k) for its ray differentials.
    FakeTracer tracer(HalfPlane);
    RenderSettings s;
    s.width = s.height = 4;
    s.antiAlias = AntiAlias::Stratified;
    s.samplesPerPixel = 16;
    RenderResult r = RenderImage(tracer, s);
    double perSample = r.stats.footprintSum / r.samples;  // du + dv
    EXPECT_NEAR(perSample, 2.0 * (1.0 / 4.0) / 4.0, 1e-12);
}

}  // namespace
}  // namespace snell::render
