// Cancelling keeps every finished tile and stops between tiles; progress reaches 1.

#include "tests/render/driver_fake_tracer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>

namespace snell::render {
namespace {

using testing::FakeTracer;

glm::dvec3 Lit(double u, double v) { return {0.2 + u, 0.3 + v, 1.0}; }

bool TileIsRendered(const Image& image, const Image& full, int x0, int y0, int size,
                    bool& allBlack) {
    bool allSame = true;
    allBlack = true;
    for (int y = y0; y < std::min(y0 + size, image.height); ++y)
        for (int x = x0; x < std::min(x0 + size, image.width); ++x) {
            allSame = allSame && image.At(x, y) == full.At(x, y);
            allBlack = allBlack && image.At(x, y) == glm::vec3(0.0f);
        }
    return allSame;
}

TEST(DriverCancel, KeepsFinishedTilesInOrderWithOneThread) {
    FakeTracer tracer(Lit);
    RenderSettings s;
    s.width = 64;
    s.height = 40;
    s.tileSize = 8;  // 8 x 5 = 40 tiles of 64 samples
    s.threads = 1;
    RenderResult full = RenderImage(tracer, s);

    std::atomic<bool> cancel{false};
    FakeTracer cancelling(Lit);
    // Ask to stop in the middle of the 11th tile: that tile still completes.
    cancelling.onCall = [&](long n) {
        if (n == 10 * 64 + 20) cancel = true;
    };
    RenderResult r = RenderImage(cancelling, s, &cancel);
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.tilesTotal, 40u);
    EXPECT_EQ(r.tilesDone, 11u);
    EXPECT_EQ(r.samples, 11u * 64u);
    for (int t = 0; t < 40; ++t) {
        bool black = false;
        bool same = TileIsRendered(r.image, full.image, (t % 8) * 8, (t / 8) * 8, 8, black);
        if (t < 11)
            EXPECT_TRUE(same) << "tile " << t;
        else
            EXPECT_TRUE(black) << "tile " << t;
    }
}

TEST(DriverCancel, EveryTileIsWholeOrBlackWithThreads) {
    FakeTracer tracer(Lit);
    RenderSettings s;
    s.width = 96;
    s.height = 64;
    s.tileSize = 16;
    s.antiAlias = AntiAlias::Adaptive;
    s.threads = 3;
    RenderResult full = RenderImage(tracer, s);

    std::atomic<bool> cancel{false};
    FakeTracer cancelling(Lit);
    cancelling.onCall = [&](long n) {
        if (n == 3000) cancel = true;
    };
    RenderResult r = RenderImage(cancelling, s, &cancel);
    EXPECT_TRUE(r.interrupted);
    EXPECT_GT(r.tilesDone, 0u);
    EXPECT_LT(r.tilesDone, r.tilesTotal);
    std::size_t whole = 0;
    for (int y0 = 0; y0 < s.height; y0 += 16)
        for (int x0 = 0; x0 < s.width; x0 += 16) {
            bool black = false;
            bool same = TileIsRendered(r.image, full.image, x0, y0, 16, black);
            EXPECT_TRUE(same || black) << x0 << "," << y0;
            whole += same ? 1 : 0;
        }
    EXPECT_EQ(whole, r.tilesDone);
}

TEST(DriverCancel, CancelledBeforeStartRendersNothing) {
    FakeTracer tracer(Lit);
    RenderSettings s;
    s.width = 10;
    s.height = 10;
    std::atomic<bool> cancel{true};
    RenderResult r = RenderImage(tracer, s, &cancel);
    EXPECT_TRUE(r.interrupted);
    EXPECT_EQ(r.tilesDone, 0u);
    EXPECT_EQ(tracer.calls.load(), 0);
    EXPECT_EQ(r.image.pixels.size(), 100u);
}

TEST(DriverProgress, ReportsEveryTileAndEndsAtOne) {
    FakeTracer tracer(Lit);
    RenderSettings s;
    s.width = 50;
    s.height = 30;
    s.tileSize = 10;
    s.threads = 2;
    std::mutex m;
    std::vector<double> seen;
    RenderResult r = RenderImage(tracer, s, nullptr, [&](double f) {
        std::lock_guard<std::mutex> lock(m);
        seen.push_back(f);
    });
    EXPECT_FALSE(r.interrupted);
    ASSERT_EQ(seen.size(), 15u);
    double maxSeen = 0.0;
    for (double f : seen) maxSeen = std::max(maxSeen, f);
    EXPECT_DOUBLE_EQ(maxSeen, 1.0);
}

TEST(DriverErrors, ExceptionInATileReachesTheCaller) {
    FakeTracer tracer(Lit);
    tracer.onCall = [](long n) {
        if (n == 500) throw std::runtime_error("core failure");
    };
    RenderSettings s;
    s.width = 64;
    s.height = 64;
    s.threads = 2;
    EXPECT_THROW(RenderImage(tracer, s), std::runtime_error);
}

TEST(DriverErrors, NonFiniteRadianceIsCountedAndBlack) {
    FakeTracer tracer([](double u, double) {
        return u < 0.5 ? glm::dvec3(std::nan(""), 0.0, 0.0) : glm::dvec3(1.0);
    });
    RenderSettings s;
    s.width = 4;
    s.height = 1;
    RenderResult r = RenderImage(tracer, s);
    EXPECT_EQ(r.stats.nanSamples, 2u);
    EXPECT_EQ(r.image.At(0, 0), glm::vec3(0.0f));
    EXPECT_EQ(r.image.At(3, 0), glm::vec3(1.0f));
}

}  // namespace
}  // namespace snell::render
