// Adaptive anti-aliasing supersamples where POV-Ray does: at edges, judged on gamma-encoded
// colours, and nowhere else. Sample placement (pixel centres, corners) follows POV-Ray 3.7.

#include "tests/render/driver_fake_tracer.h"

#include "render/sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace snell::render {
namespace {

using testing::FakeTracer;

constexpr int kWidth = 40;
constexpr int kHeight = 24;
// A vertical step at u = 0.3375 + 0.3/40: inside pixel 13 (which spans u in [13/40, 14/40)),
// right of its centre (13.5/40 = 0.3375) so pixel 13's centre sample is dark, pixel 14's bright.
constexpr double kEdgeU = (13.0 + 0.8) / kWidth;

RenderSettings Adaptive(int method) {
    RenderSettings s;
    s.width = kWidth;
    s.height = kHeight;
    s.antiAlias = AntiAlias::Adaptive;
    s.aaMethod = method;
    s.aaDepth = 3;
    s.keepSampleCounts = true;
    s.threads = 2;
    return s;
}

std::uint32_t CountAt(const RenderResult& r, int x, int y) {
    return r.sampleCounts[static_cast<std::size_t>(y) * r.image.width + x];
}

TEST(DriverAa, OffSamplesPixelCentres) {
    // POV-Ray traces pixel (x, y) at image point ((x + 0.5) / W, (y + 0.5) / H) (checked by
    // rendering a gradient with povray 3.7: 4 pixels read 0.125, 0.375, 0.625, 0.875).
    FakeTracer tracer([](double u, double v) { return glm::dvec3(u, v, 0.0); });
    RenderSettings s;
    s.width = 4;
    s.height = 2;
    RenderResult r = RenderImage(tracer, s);
    for (int x = 0; x < 4; ++x) EXPECT_FLOAT_EQ(r.image.At(x, 0).x, (x + 0.5f) / 4.0f);
    EXPECT_FLOAT_EQ(r.image.At(0, 0).y, 0.25f);
    EXPECT_FLOAT_EQ(r.image.At(0, 1).y, 0.75f);
    EXPECT_EQ(r.samples, 8u);
}

TEST(DriverAa, Am1SupersamplesOnlyBothSidesOfAStepEdge) {
    FakeTracer tracer([](double u, double) { return glm::dvec3(u > kEdgeU ? 1.0 : 0.0); });
    RenderResult r = RenderImage(tracer, Adaptive(1));
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            // Pixel 14 differs from its left neighbour 13: both are supersampled (9 + 1).
            bool edge = x == 13 || x == 14;
            EXPECT_EQ(CountAt(r, x, y), edge ? 10u : 1u) << x << "," << y;
        }
    EXPECT_EQ(r.supersampledPixels, static_cast<std::uint64_t>(2 * kHeight));
    // Pixel 13 is dark at its centre but 1/5 bright. Its jittered +1/3 grid column lands
    // right of the edge 70% of the time, so its samples average 3 * 0.7 / 10 = 0.21 bright.
    double mean13 = 0.0;
    for (int y = 0; y < kHeight; ++y) mean13 += r.image.At(13, y).x / kHeight;
    EXPECT_GT(mean13, 0.1);
    EXPECT_LT(mean13, 0.3);
    EXPECT_FLOAT_EQ(r.image.At(14, 5).x, 1.0f);
    EXPECT_FLOAT_EQ(r.image.At(3, 3).x, 0.0f);
    EXPECT_FLOAT_EQ(r.image.At(30, 3).x, 1.0f);
}

TEST(DriverAa, Am1GridWithoutJitterIsRByRPlusCentre) {
    // With jitter off the 3x3 grid sits at offsets -1/3, 0, 1/3 of a pixel; the edge at 0.8 of
    // pixel 13 (offset +0.3) leaves the +1/3 column bright: 3 of 10 samples.
    FakeTracer tracer([](double u, double) { return glm::dvec3(u > kEdgeU ? 1.0 : 0.0); });
    RenderSettings s = Adaptive(1);
    s.jitter = 0.0;
    RenderResult r = RenderImage(tracer, s);
    EXPECT_FLOAT_EQ(r.image.At(13, 7).x, 3.0f / 10.0f);
}

TEST(DriverAa, Am2SubdividesOnlyThePixelHoldingTheEdge) {
    FakeTracer tracer([](double u, double) { return glm::dvec3(u > kEdgeU ? 1.0 : 0.0); });
    RenderResult r = RenderImage(tracer, Adaptive(2));
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) EXPECT_EQ(CountAt(r, x, y) > 1, x == 13) << x << "," << y;
    EXPECT_EQ(r.supersampledPixels, static_cast<std::uint64_t>(kHeight));
    // Corner-averaged pixels away from the edge keep their flat colour.
    EXPECT_FLOAT_EQ(r.image.At(5, 5).x, 0.0f);
    EXPECT_FLOAT_EQ(r.image.At(20, 5).x, 1.0f);
    float p = r.image.At(13, 5).x;
    EXPECT_GT(p, 0.05f);
    EXPECT_LT(p, 0.5f);
}

TEST(DriverAa, Am2DepthBoundsSamplesPerPixel) {
    // Depth R subdivides R-1 times (POV-Ray 3.7): at most (2^(R-1)+1)^2 buffer points, of which
    // the 4 corners are shared with the neighbours.
    FakeTracer tracer([](double u, double v) {
        return glm::dvec3(std::sin(u * 900.0) * std::sin(v * 700.0) > 0 ? 1.0 : 0.0);
    });
    for (int depth : {1, 2, 3, 4}) {
        RenderSettings s = Adaptive(2);
        s.aaDepth = depth;
        s.aaThreshold = 0.0;  // everything differs: subdivide as deep as allowed
        RenderResult r = RenderImage(tracer, s);
        int side = (1 << (depth - 1)) + 1;
        std::uint32_t maxPerPixel = static_cast<std::uint32_t>(side * side - 4 + 1);
        for (std::uint32_t n : r.sampleCounts) EXPECT_EQ(n, maxPerPixel) << "depth " << depth;
    }
}

TEST(DriverAa, ThresholdIsOnGammaEncodedColours) {
    // A dark step 0 -> 0.01 is 0.03 apart in linear light but 3 * 0.01^(1/2.5) = 0.48 after
    // POV-Ray's default AA gamma 2.5: it is an edge at threshold 0.3, not at 0.5.
    FakeTracer tracer([](double u, double) { return glm::dvec3(u > kEdgeU ? 0.01 : 0.0); });
    RenderSettings s = Adaptive(1);
    s.aaThreshold = 0.3;
    EXPECT_EQ(RenderImage(tracer, s).supersampledPixels, static_cast<std::uint64_t>(2 * kHeight));
    s.aaThreshold = 0.5;
    EXPECT_EQ(RenderImage(tracer, s).supersampledPixels, 0u);
    s.aaThreshold = 0.3;
    s.displayGamma = 1.0;  // linear comparison: 0.03 < 0.3
    EXPECT_EQ(RenderImage(tracer, s).supersampledPixels, 0u);
}

TEST(DriverAa, FlatImageIsNeverSupersampled) {
    FakeTracer tracer([](double, double) { return glm::dvec3(0.25, 0.5, 0.75); });
    for (int method : {1, 2}) {
        RenderResult r = RenderImage(tracer, Adaptive(method));
        EXPECT_EQ(r.supersampledPixels, 0u) << method;
        EXPECT_FLOAT_EQ(r.image.At(7, 7).y, 0.5f);
    }
}

TEST(DriverAa, ColourDistanceIsSumOfAbsoluteDifferences) {
    EXPECT_FLOAT_EQ(ColourDistance({0.1f, 0.5f, 0.9f}, {0.2f, 0.3f, 0.9f}), 0.3f);
    AaGamma g(2.5);
    EXPECT_NEAR(g.Encode(glm::vec3(0.5f)).x, std::pow(0.5, 0.4), 1e-6);
    EXPECT_EQ(g.Encode(glm::vec3(-1.0f)).x, 0.0f);
}

TEST(DriverAa, PartialWindowRendersOnlyItsPixels) {
    FakeTracer tracer([](double u, double v) { return glm::dvec3(u + 0.1, v + 0.1, 1.0); });
    RenderSettings s;
    s.width = 30;
    s.height = 20;
    RenderResult full = RenderImage(tracer, s);
    s.startCol = 5;
    s.endCol = 17;
    s.startRow = 3;
    s.endRow = 9;
    RenderResult part = RenderImage(tracer, s);
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x) {
            bool inside = x >= 5 && x <= 17 && y >= 3 && y <= 9;
            glm::vec3 expected = inside ? full.image.At(x, y) : glm::vec3(0.0f);
            EXPECT_EQ(part.image.At(x, y), expected) << x << "," << y;
        }
    EXPECT_EQ(part.samples, 13u * 7u);
}

}  // namespace
}  // namespace snell::render
