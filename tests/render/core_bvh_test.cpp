// The BVH finds exactly what a brute-force loop over all primitives finds (closest hit and
// any-hit), for overlapping, tiny, huge and coincident primitives.

#include "tests/render/core_test_util.h"

#include "render/inline_vector.h"
#include "render/slab_test.h"

#include <gtest/gtest.h>

#include <utility>

namespace snell::render {
namespace {

using testing::MakeObject;
using testing::RandomDirection;

TEST(CoreBvh, AgreesWithBruteForce) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-10, 10), logr(-3, 0.5);
    scene::Scene s;
    for (int i = 0; i < 3000; ++i) {
        dvec3 c(u(rng), u(rng), u(rng));
        double r = std::pow(10.0, logr(rng));
        if (i % 3 == 0)
            s.objects.push_back(MakeObject(scene::Box{c - dvec3(r), c + dvec3(r, 0, r)}));
        else
            s.objects.push_back(MakeObject(scene::Sphere{c, r}));
    }
    // Duplicates at the same place: ties must not lose hits.
    s.objects.push_back(MakeObject(scene::Sphere{{0, 0, 0}, 1}));
    s.objects.push_back(MakeObject(scene::Sphere{{0, 0, 0}, 1}));
    auto built = testing::BuildCore(s);
    ASSERT_TRUE(built->aggregate.HasBvh());
    const auto& all = built->aggregate.All();
    RayStats stats;
    int hits = 0;
    for (int i = 0; i < 4000; ++i) {
        dvec3 o(u(rng) * 1.5, u(rng) * 1.5, u(rng) * 1.5);
        Ray ray(o, RandomDirection(rng));
        if (i % 4 == 0) ray.d = glm::normalize(dvec3(ray.d.x, 0, 0) + dvec3(1e-300));
        Hit fast;
        bool f = built->aggregate.Intersect(ray, &fast, false, stats);
        Hit slow;
        bool b = false;
        for (const Primitive* p : all) b = p->Intersect(ray, &slow, false) || b;
        ASSERT_EQ(f, b) << i;
        if (f) {
            ++hits;
            EXPECT_EQ(fast.t, slow.t) << i;
        }
        Ray shadow = ray;
        shadow.tMax = f ? fast.t * 0.5 : 30.0;
        bool anyFast = built->aggregate.IntersectP(shadow, stats);
        bool anySlow = false;
        for (const Primitive* p : all) anySlow = anySlow || p->IntersectP(shadow);
        EXPECT_EQ(anyFast, anySlow) << i;
    }
    EXPECT_GT(hits, 1000);
    // The hierarchy prunes: far fewer primitive tests than rays times primitives.
    EXPECT_LT(stats.intersectionTests, 4000u * all.size() / 20);
}

TEST(CoreBvh, IdenticalCentroidsStillMakeSmallLeaves) {
    scene::Scene s;
    for (int i = 0; i < 1000; ++i)
        s.objects.push_back(MakeObject(scene::Sphere{{0, 0, 0}, 0.5 + 1e-3 * i}));
    auto built = testing::BuildCore(s);
    ASSERT_TRUE(built->aggregate.HasBvh());
    RayStats stats;
    Hit hit;
    ASSERT_TRUE(built->aggregate.Intersect(Ray({0, 0, -10}, {0, 0, 1}), &hit, false, stats));
    EXPECT_NEAR(hit.t, 10 - (0.5 + 0.999), 1e-12);
}

TEST(CoreBvh, SlabTestKeepsEveryBoxTheSegmentMeets) {
    // Rays aimed at a point strictly inside a box, from far and near, at scales 1e-6..1e6:
    // the segment up to that point meets the box, so the test must never cull it.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1), inside(0.001, 0.999), logs(-6, 6);
    int tested = 0;
    for (int i = 0; i < 20000; ++i) {
        double scale = std::pow(10.0, logs(rng));
        dvec3 lo = scale * dvec3(u(rng), u(rng), u(rng));
        dvec3 size = scale * dvec3(inside(rng), inside(rng), inside(rng));
        if (i % 7 == 0) size.y = 0;  // zero-thickness boxes (a disc's bounds)
        Bounds3 b(lo, lo + size);
        dvec3 target = lo + size * dvec3(inside(rng), inside(rng), inside(rng));
        dvec3 origin = target + scale * std::pow(10.0, 3 * u(rng)) * RandomDirection(rng);
        Ray ray(origin, glm::normalize(target - origin));
        double tHit = glm::length(target - origin);
        ASSERT_TRUE(SlabTest(ray).Hits(b, tHit * (1 + 1e-12))) << "box " << i;
        // Pointing the other way, the box lies behind the origin.
        Ray away(origin, -ray.d);
        if (!b.Contains(origin)) {
            EXPECT_FALSE(SlabTest(away).Hits(b, kInfinity)) << "box " << i;
        }
        ++tested;
    }
    EXPECT_EQ(tested, 20000);
}

TEST(CoreBvh, SlabTestAxisParallelRaysOnAFace) {
    // Direction components exactly +0 and -0 with the origin on a slab plane: 0 * inf is NaN,
    // which must never reject (the ray runs along the box's face).
    Bounds3 b(dvec3(0, 0, 0), dvec3(1, 1, 1));
    for (double zero : {0.0, -0.0}) {
        EXPECT_TRUE(SlabTest(Ray({-1, 0, 0.5}, {1, zero, zero})).Hits(b, kInfinity));
        EXPECT_TRUE(SlabTest(Ray({-1, 1, 1}, {1, zero, zero})).Hits(b, kInfinity));
        EXPECT_TRUE(SlabTest(Ray({0.5, 0.5, 3}, {zero, zero, -1})).Hits(b, kInfinity));
        // Parallel to a slab and outside it: a miss.
        EXPECT_FALSE(SlabTest(Ray({-1, 2, 0.5}, {1, zero, zero})).Hits(b, kInfinity));
    }
    // The segment ends before the box.
    EXPECT_FALSE(SlabTest(Ray({-1, 0.5, 0.5}, {1, 0, 0})).Hits(b, 0.5));
    EXPECT_TRUE(SlabTest(Ray({-1, 0.5, 0.5}, {1, 0, 0})).Hits(b, 1.5));
}

TEST(CoreBvh, InlineVectorSwapKeepsContents) {
    // Inline with inline, heap with inline (both ways) and heap with heap.
    auto make = [](int n, int base) {
        InlineVector<int, 4> v;
        for (int i = 0; i < n; ++i) v.push_back(base + i);
        return v;
    };
    auto expect = [](const InlineVector<int, 4>& v, int n, int base) {
        ASSERT_EQ(v.size(), static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i) EXPECT_EQ(v[i], base + i);
    };
    for (auto [na, nb] : {std::pair{1, 3}, {3, 0}, {9, 2}, {2, 9}, {7, 12}, {0, 0}}) {
        InlineVector<int, 4> a = make(na, 100), b = make(nb, 200);
        a.swap(b);
        expect(a, nb, 200);
        expect(b, na, 100);
        // Both stay usable: growing past the inline capacity keeps the elements.
        for (int i = 0; i < 6; ++i) b.push_back(100 + na + i);
        expect(b, na + 6, 100);
        a.clear();
        EXPECT_TRUE(a.empty());
    }
}

}  // namespace
}  // namespace snell::render
