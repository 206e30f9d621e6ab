// The data layouts that keep big scenes small: one-pointer transforms, chunked object lists
// that a consuming build releases as it goes, and that consuming build itself.

#include "core_test_util.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

namespace snell::render {
namespace {

using testing::MakeObject;

TEST(SceneMemory, TransformIsOnePointerAndIdentityHoldsNoMatrices) {
    static_assert(sizeof(scene::Transform) == sizeof(void*));
    scene::Transform identity;
    EXPECT_TRUE(identity.IsIdentity());
    // An identity built from matrices is still the null pointer, not a shared block.
    EXPECT_TRUE(scene::Transform(glm::dmat4(1.0), glm::dmat4(1.0)).IsIdentity());
    EXPECT_TRUE(scene::Transform::Translate(glm::dvec3(0.0)).IsIdentity());
}

TEST(SceneMemory, TransformCopiesShareMatricesAndOutliveTheOriginal) {
    scene::Transform copy;
    {
        scene::Transform t = scene::Transform::Translate({1, 2, 3});
        copy = t;
        scene::Transform moved = std::move(t);
        EXPECT_TRUE(t.IsIdentity());  // NOLINT(bugprone-use-after-move): moved-from is identity
        EXPECT_EQ(&moved.Matrix(), &copy.Matrix());
        scene::Transform& same = copy;
        copy = same;  // self-assignment keeps the matrices
    }
    EXPECT_EQ(copy.ApplyPoint({0, 0, 0}), glm::dvec3(1, 2, 3));
    EXPECT_EQ(copy.Inverted().ApplyPoint({1, 2, 3}), glm::dvec3(0, 0, 0));
}

scene::Object SphereAt(double x) { return MakeObject(scene::Sphere{{x, 0, 0}, 0.25}); }

double CentreX(const scene::Object& o) { return std::get<scene::Sphere>(o.shape).center.x; }

TEST(SceneMemory, ObjectListKeepsOrderAcrossChunks) {
    constexpr std::size_t n = 2 * scene::ObjectList::kChunk + 17;
    scene::ObjectList list;
    EXPECT_TRUE(list.empty());
    for (std::size_t i = 0; i < n; ++i) list.push_back(SphereAt(static_cast<double>(i)));
    ASSERT_EQ(list.size(), n);
    EXPECT_FALSE(list.empty());
    for (std::size_t i : {std::size_t{0}, scene::ObjectList::kChunk - 1, scene::ObjectList::kChunk,
                          2 * scene::ObjectList::kChunk, n - 1})
        EXPECT_EQ(CentreX(list[i]), static_cast<double>(i)) << i;
    EXPECT_EQ(CentreX(list.back()), static_cast<double>(n - 1));

    scene::ObjectList copy = list;
    std::size_t next = 0;
    for (const scene::Object& o : copy) EXPECT_EQ(CentreX(o), static_cast<double>(next++));
    EXPECT_EQ(next, n);

    // Drain visits in the same order and leaves the list empty.
    next = 0;
    list.Drain([&](scene::Object& o) { EXPECT_EQ(CentreX(o), static_cast<double>(next++)); });
    EXPECT_EQ(next, n);
    EXPECT_TRUE(list.empty());
    EXPECT_EQ(list.size(), 0u);
    EXPECT_EQ(copy.size(), n);  // the copy owns its own objects
}

TEST(SceneMemory, ObjectListFromVector) {
    std::vector<scene::Object> v;
    for (int i = 0; i < 5000; ++i) v.push_back(SphereAt(i));
    scene::ObjectList list = std::move(v);
    ASSERT_EQ(list.size(), 5000u);
    EXPECT_EQ(CentreX(list[4999]), 4999.0);
}

/// A union of many spheres (some transformed, one degenerate) over a plane, plus a CSG.
scene::Scene Flock() {
    scene::Scene s;
    s.hasCamera = true;
    s.camera = testing::LookAt({0, 2, -10}, {0, 0, 0});
    s.lights.push_back({{5, 10, -5}, glm::dvec3(1), false});
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, -1}));
    scene::Csg u;
    for (int i = 0; i < 3 * static_cast<int>(scene::ObjectList::kChunk); ++i) {
        scene::Object o = SphereAt(0.01 * i);
        if (i % 7 == 0) o.parentFromObject = scene::Transform::Scale({1, 2, 1});
        if (i == 5) std::get<scene::Sphere>(o.shape).radius = 0;  // degenerate: dropped
        u.children.push_back(std::move(o));
    }
    scene::Object flock;
    flock.shape = std::move(u);
    flock.texture = testing::SolidTexture({0.8, 0.7, 0.6});
    s.objects.push_back(std::move(flock));
    s.objects.push_back(
        testing::MakeCsg(scene::CsgOp::Difference, {MakeObject(scene::Box{{-1, -1, -1}, {1, 1, 1}}),
                                                    MakeObject(scene::Sphere{{0, 0, 0}, 1.2})}));
    return s;
}

TEST(SceneMemory, ConsumingBuildMatchesTheKeepingOneAndEmptiesTheScene) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    scene::Scene kept = Flock();
    std::unique_ptr<RenderScene> a = BuildRenderScene(kept, testing::PointSampled(), diags);
    scene::Scene given = Flock();
    std::unique_ptr<RenderScene> b =
        BuildRenderScene(std::move(given), testing::PointSampled(), diags);
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(given.objects.empty());  // NOLINT(bugprone-use-after-move): documented state
    EXPECT_EQ(kept.objects.size(), 3u);
    EXPECT_EQ(a->spheres.size(), b->spheres.size());
    EXPECT_EQ(a->materials.size(), b->materials.size());
    EXPECT_EQ(a->features.bvhNodes, b->features.bvhNodes);
    EXPECT_EQ(a->features.boundedPrimitives, b->features.boundedPrimitives);
    EXPECT_EQ(a->spheres.size(), 3 * scene::ObjectList::kChunk);  // 1 dropped, 1 in the CSG

    std::mt19937_64 rng(7);
    for (int i = 0; i < 200; ++i) {
        Ray ray(glm::dvec3(0, 2, -10), testing::RandomDirection(rng) + glm::dvec3(0, 0, 1.5));
        Hit ha, hb;
        RayStats stats;
        bool fa = a->aggregate.Intersect(ray, &ha, false, stats);
        bool fb = b->aggregate.Intersect(ray, &hb, false, stats);
        ASSERT_EQ(fa, fb);
        if (fa) {
            EXPECT_EQ(ha.t, hb.t);
        }
    }
}

}  // namespace
}  // namespace snell::render
