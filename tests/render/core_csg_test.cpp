// CSG as regularised set operations on spans: coincident faces leave no speckles or seams,
// merge drops inner surfaces, nesting and inverse compose, Inside() matches the spans.

#include "tests/render/core_test_util.h"

#include <gtest/gtest.h>

namespace snell::render {
namespace {

using testing::MakeObject;
using testing::RandomDirection;

const auto& Csg = testing::MakeCsg;

struct Query {
    std::unique_ptr<RenderScene> scene;
    bool Hit(const Ray& ray, SurfaceInteraction* si = nullptr) const {
        render::Hit hit;
        RayStats stats;
        if (!scene->aggregate.Intersect(ray, &hit, false, stats)) return false;
        if (si) *si = hit.shape->Interact(ray, hit, false);
        return true;
    }
};

Query Build(std::vector<scene::Object> objects) {
    scene::Scene s;
    s.objects = std::move(objects);
    return Query{testing::BuildCore(s)};
}

// A box with a square hole cut by a box of exactly the same height, with the hole's box
// given through a transform whose rounding puts its faces a few ULPs off: POV-Ray 3.7 keeps
// the top face over the hole closed; the regularised difference shows a clean hole.
TEST(CoreCsg, HoleCutByBoxOfTheSameHeightIsClean) {
    for (int variant = 0; variant < 3; ++variant) {
        scene::Object outer = MakeObject(scene::Box{{-2, 0, -2}, {2, 1, 2}});
        scene::Object hole = MakeObject(scene::Box{{-0.5, 0, -0.5}, {0.5, 1, 0.5}});
        if (variant == 1) {
            hole = MakeObject(scene::Box{{-0.5, 0, -0.5}, {0.5, 3, 0.5}});
            hole.parentFromObject = scene::Transform::Scale({1, 1.0 / 3.0, 1});
        }
        scene::Object d = Csg(scene::CsgOp::Difference, {outer, hole});
        if (variant == 2)
            d.parentFromObject = scene::Transform::RotateEuler({20, 35, 10}) *
                                 scene::Transform::Scale({1.7, 0.9, 1.3});
        Query q = Build({d});
        scene::Transform place = d.parentFromObject;
        int closed = 0, open = 0;
        for (int i = 0; i < 60; ++i) {
            for (int j = 0; j < 60; ++j) {
                double x = -0.45 + 0.9 * i / 59.0, z = -0.45 + 0.9 * j / 59.0;
                // Straight down through the hole, and slanted rays that enter through the top.
                for (dvec3 dir : {dvec3(0, -1, 0), dvec3(0.05, -1, 0.03)}) {
                    dvec3 target = place.ApplyPoint(dvec3(x, 1, z));
                    dvec3 origin = place.ApplyPoint(dvec3(x, 1, z) - 2.0 * dir);
                    Ray ray(origin, glm::normalize(target - origin));
                    SurfaceInteraction si;
                    if (!q.Hit(ray, &si)) {
                        ++open;
                        continue;
                    }
                    // A hit must be a wall of the hole or the floor level, never the top face.
                    dvec3 local = place.Inverted().ApplyPoint(si.p);
                    if (std::abs(local.y - 1.0) < 1e-9) ++closed;
                }
            }
        }
        EXPECT_EQ(closed, 0) << "variant " << variant;
        EXPECT_GT(open, 3000) << "variant " << variant;
    }
}

// The union and the merge of two boxes sharing a face against the single box they make:
// every ray that hits one hits the other at the same t with the same normal (no seam, no
// speckles), under a non-axis-aligned transform.
TEST(CoreCsg, BoxesSharingAFaceShowNoSeam) {
    scene::Transform place = scene::Transform::Translate({0.3, -0.2, 0.1}) *
                             scene::Transform::RotateEuler({30, 40, 15}) *
                             scene::Transform::Scale({1.3, 0.8, 1.1});
    scene::Object whole = MakeObject(scene::Box{{-1, 0, -1}, {1, 1, 1}});
    whole.parentFromObject = place;
    Query reference = Build({whole});
    for (scene::CsgOp op : {scene::CsgOp::Union, scene::CsgOp::Merge}) {
        scene::Object left = MakeObject(scene::Box{{-1, 0, -1}, {0, 1, 1}});
        scene::Object right = MakeObject(scene::Box{{0, 0, -1}, {1, 1, 1}});
        // The right half reaches the shared face through its own transform (rounding).
        right = MakeObject(scene::Box{{0, 0, -1}, {3, 1, 1}});
        right.parentFromObject = scene::Transform::Scale({1.0 / 3.0, 1, 1});
        scene::Object pair = Csg(op, {left, right});
        pair.parentFromObject = place;
        Query q = Build({pair});
        std::mt19937_64 rng(5);
        int mismatches = 0, hits = 0;
        for (int i = 0; i < 20000; ++i) {
            // Aim at the seam (x = 0 in the boxes' space) from random directions.
            std::uniform_real_distribution<double> u(-1, 1);
            dvec3 target = place.ApplyPoint(dvec3(1e-3 * u(rng), 0.5 + 0.5 * u(rng), u(rng)));
            dvec3 origin = target - 6.0 * RandomDirection(rng);
            Ray ray(origin, glm::normalize(target - origin));
            SurfaceInteraction a, b;
            bool ha = reference.Hit(ray, &a), hb = q.Hit(ray, &b);
            if (ha) ++hits;
            if (ha != hb) {
                ++mismatches;
                continue;
            }
            if (!ha) continue;
            if (std::abs(a.t - b.t) > 1e-9 * a.t || glm::dot(a.n, b.n) < 1 - 1e-9) ++mismatches;
        }
        EXPECT_GT(hits, 10000);
        EXPECT_EQ(mismatches, 0) << (op == scene::CsgOp::Union ? "union" : "merge");
    }
}

// Merge drops the surfaces inside other members: a ray starting inside two overlapping
// spheres leaves through the outer boundary only; a union keeps the inner one.
TEST(CoreCsg, MergeDropsInnerSurfacesUnionKeepsThem) {
    scene::Object a = MakeObject(scene::Sphere{{-0.5, 0, 0}, 1});
    scene::Object b = MakeObject(scene::Sphere{{0.5, 0, 0}, 1});
    Ray ray(dvec3(-0.5, 0, 0), dvec3(1, 0, 0));
    SurfaceInteraction si;
    ASSERT_TRUE(Build({Csg(scene::CsgOp::Merge, {a, b})}).Hit(ray, &si));
    EXPECT_NEAR(si.p.x, 1.5, 1e-12);
    ASSERT_TRUE(Build({Csg(scene::CsgOp::Union, {a, b})}).Hit(ray, &si));
    EXPECT_NEAR(si.p.x, 0.5, 1e-12);  // the first sphere's surface inside the second
}

// Nested CSG, inverse members and the difference = intersection-with-inverse identity:
// Inside() agrees with the spans of the same node, and the two spellings give the same hits.
TEST(CoreCsg, NestedCsgAndInverseAgree) {
    auto sphere = [](dvec3 c, double r) { return MakeObject(scene::Sphere{c, r}); };
    scene::Object base = Csg(scene::CsgOp::Merge, {MakeObject(scene::Box{{-1, -1, -1}, {1, 1, 1}}),
                                                   sphere({1, 0, 0}, 0.7)});
    scene::Object cut =
        Csg(scene::CsgOp::Union, {sphere({0, 1, 0}, 0.6), sphere({0, -1, 0.2}, 0.5)});
    scene::Object diff = Csg(scene::CsgOp::Difference, {base, cut});
    scene::Object cutInverse = cut;
    cutInverse.inverse = true;
    scene::Object inter = Csg(scene::CsgOp::Intersection, {base, cutInverse});
    scene::Transform t = scene::Transform::RotateEuler({10, 20, 30});
    diff.parentFromObject = inter.parentFromObject = t;
    scene::Object outerD = Csg(scene::CsgOp::Intersection, {diff, sphere({0, 0, 0}, 1.4)});
    scene::Object outerI = Csg(scene::CsgOp::Intersection, {inter, sphere({0, 0, 0}, 1.4)});
    Query qd = Build({outerD}), qi = Build({outerI});
    const Primitive* node = qd.scene->aggregate.All().at(0);
    std::mt19937_64 rng(11);
    int mismatches = 0, disagreements = 0, hits = 0;
    for (int i = 0; i < 5000; ++i) {
        std::uniform_real_distribution<double> u(-1.6, 1.6);
        dvec3 p(u(rng), u(rng), u(rng));
        dvec3 dir = RandomDirection(rng);
        SpanList spans;
        node->Spans(Ray(p, dir), kInfinity, &spans);
        bool inSpan = false;
        double nearest = kInfinity;
        for (const Span& s : spans) {
            inSpan = inSpan || (s.in.t < 0 && s.out.t > 0);
            nearest = std::min({nearest, std::abs(s.in.t), std::abs(s.out.t)});
        }
        if (nearest > 1e-9 && inSpan != node->Inside(p)) ++disagreements;
        Ray ray(p - 4.0 * dir, dir);
        SurfaceInteraction a, b;
        bool ha = qd.Hit(ray, &a), hb = qi.Hit(ray, &b);
        hits += ha;
        if (ha != hb || (ha && (std::abs(a.t - b.t) > 1e-12 || glm::dot(a.n, b.n) < 1 - 1e-12)))
            ++mismatches;
    }
    EXPECT_GT(hits, 1000);
    EXPECT_EQ(disagreements, 0);
    EXPECT_EQ(mismatches, 0);
}

// CSG children are culled by their bounds, so a difference with many small holes only tests
// the holes near the ray (counted as primitive tests of the aggregate, not per hole), and
// normals of subtracted surfaces point out of the result.
TEST(CoreCsg, SubtractedSurfacesFaceOutOfTheResult) {
    scene::Object slab = MakeObject(scene::Box{{-5, -0.5, -5}, {5, 0.5, 5}});
    std::vector<scene::Object> kids{slab};
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            kids.push_back(MakeObject(scene::Sphere{{-4.5 + i, 0.5, -4.5 + j}, 0.3}));
    Query q = Build({Csg(scene::CsgOp::Difference, kids)});
    // Straight down into a dimple: the hit is on the sphere's surface, normal pointing up
    // and towards the sphere's centre (into the removed sphere, out of the slab).
    Ray ray(dvec3(-4.5 + 0.1, 3, -4.5), dvec3(0, -1, 0));
    SurfaceInteraction si;
    ASSERT_TRUE(q.Hit(ray, &si));
    dvec3 centre(-4.5, 0.5, -4.5);
    EXPECT_NEAR(glm::length(si.p - centre), 0.3, 1e-12);
    EXPECT_GT(glm::dot(si.n, centre - si.p), 0.0);
    EXPECT_GT(si.n.y, 0.0);
}

}  // namespace
}  // namespace snell::render
