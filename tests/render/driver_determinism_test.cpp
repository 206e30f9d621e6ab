// The same settings give the same bits whatever the thread count, for every sampling method.

#include "tests/render/driver_fake_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace snell::render {
namespace {

using testing::BitwiseEqual;
using testing::FakeTracer;

// Rings and a hard diagonal edge: plenty of pixels above any AA threshold, and values that
// change with every sub-pixel offset, so a sample taken at another position shows.
glm::dvec3 Busy(double u, double v) {
    double r = std::sqrt((u - 0.4) * (u - 0.4) + (v - 0.55) * (v - 0.55));
    double ring = std::sin(r * 60.0) > 0 ? 1.0 : 0.1;
    double edge = u + 0.6 * v > 0.8 ? 0.7 : 0.05;
    return {ring * edge, ring * u, edge * v};
}

struct Case {
    std::string name;
    AntiAlias mode;
    int method;
    int spp;
};

class Determinism : public ::testing::TestWithParam<Case> {};

TEST_P(Determinism, SameBitsForOneTwoAndThreeThreads) {
    const Case& c = GetParam();
    FakeTracer tracer(Busy);
    RenderSettings s;
    s.width = 45;  // not a multiple of the tile size: partial tiles at the right and bottom
    s.height = 31;
    s.tileSize = 8;
    s.antiAlias = c.mode;
    s.aaMethod = c.method;
    s.samplesPerPixel = c.spp;

    s.threads = 1;
    RenderResult one = RenderImage(tracer, s);
    ASSERT_FALSE(one.interrupted);
    ASSERT_EQ(one.tilesDone, one.tilesTotal);
    EXPECT_EQ(one.stats.cameraRays, one.samples);
    if (c.mode != AntiAlias::Off) {
        EXPECT_GT(one.supersampledPixels, 0u) << c.name;
    }

    for (int threads : {2, 3}) {
        s.threads = threads;
        RenderResult many = RenderImage(tracer, s);
        EXPECT_EQ(many.threadsUsed, threads);
        EXPECT_TRUE(BitwiseEqual(one.image, many.image)) << c.name << " threads " << threads;
        EXPECT_EQ(one.samples, many.samples);
        EXPECT_EQ(one.supersampledPixels, many.supersampledPixels);
        EXPECT_EQ(one.stats.cameraRays, many.stats.cameraRays);
        // Floating-point sums are merged in tile order, so they agree to the bit as well.
        EXPECT_EQ(one.stats.footprintSum, many.stats.footprintSum);
    }
}

TEST_P(Determinism, RerenderGivesSameBits) {
    const Case& c = GetParam();
    FakeTracer tracer(Busy);
    RenderSettings s;
    s.width = 20;
    s.height = 12;
    s.antiAlias = c.mode;
    s.aaMethod = c.method;
    s.samplesPerPixel = c.spp;
    s.threads = 2;
    EXPECT_TRUE(BitwiseEqual(RenderImage(tracer, s).image, RenderImage(tracer, s).image));
}

INSTANTIATE_TEST_SUITE_P(Methods, Determinism,
                         ::testing::Values(Case{"off", AntiAlias::Off, 1, 1},
                                           Case{"adaptive_am1", AntiAlias::Adaptive, 1, 1},
                                           Case{"adaptive_am2", AntiAlias::Adaptive, 2, 1},
                                           Case{"stratified16", AntiAlias::Stratified, 1, 16}),
                         [](const ::testing::TestParamInfo<Case>& p) {
                             return p.param.name;
                         });

TEST(DriverJitter, JitterChangesSamplesButStaysDeterministic) {
    FakeTracer tracer(Busy);
    RenderSettings s;
    s.width = 24;
    s.height = 16;
    s.antiAlias = AntiAlias::Adaptive;
    s.threads = 1;
    s.jitter = 0.0;
    RenderResult still = RenderImage(tracer, s);
    s.jitter = 1.0;
    RenderResult jittered = RenderImage(tracer, s);
    EXPECT_FALSE(BitwiseEqual(still.image, jittered.image));
    s.threads = 3;
    EXPECT_TRUE(BitwiseEqual(jittered.image, RenderImage(tracer, s).image));
}

}  // namespace
}  // namespace snell::render
