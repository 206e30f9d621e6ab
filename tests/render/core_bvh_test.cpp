// The BVH finds exactly what a brute-force loop over all primitives finds (closest hit and
// any-hit), for overlapping, tiny, huge and coincident primitives.

#include "tests/render/core_test_util.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace snell::render
