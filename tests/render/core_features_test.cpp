// "Leave out what a scene does not need", asserted from FeatureReport and RayStats; and the
// scale-aware ray offsets: a scene scaled by 1e-5 or 1e6, or seen from 1e8 away, renders the
// same picture, while the teaching switch (fixed offset 0) shows acne.

#include "tests/render/core_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace snell::render {
namespace {

using testing::BuildTracer;
using testing::InteriorWithIor;
using testing::LookAt;
using testing::MakeObject;
using testing::SolidTexture;
using testing::TracePixel;

std::shared_ptr<scene::Texture> Checker() {
    auto t = std::make_shared<scene::Texture>();
    t->pigment.kind = scene::PigmentKind::Checker;
    t->pigment.checker[0].rgb = dvec3(1);
    t->pigment.checker[1].rgb = dvec3(0.1, 0.2, 0.6);
    return t;
}

scene::Scene Spheres(int count, bool shadowless = false) {
    scene::Scene s;
    s.camera = LookAt({0, 2, -6}, {0, 0.5, 0});
    s.lights.push_back({{5, 8, -4}, {1, 1, 1}, shadowless});
    for (int i = 0; i < count; ++i)
        s.objects.push_back(MakeObject(scene::Sphere{{-2.0 + i * 0.5, 0.5, 0.3 * i}, 0.4},
                                       SolidTexture(dvec3(0.8, 0.3, 0.2))));
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, Checker()));
    return s;
}

RayStats RenderAll(const Tracer& t, int w = 32, int h = 24) {
    RayStats stats;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) TracePixel(t, x, y, w, h, stats);
    return stats;
}

TEST(CoreCamera, PovRayConventionsPutPlusXOnTheRight) {
    // POV-Ray's left-handed look_at camera at <0,2,-5> towards the origin: +x is on the
    // right of the image, +y at the top.
    scene::Scene s;
    s.camera = LookAt({0, 2, -5}, {0, 0, 0});
    auto red = SolidTexture(dvec3(1, 0, 0)), green = SolidTexture(dvec3(0, 1, 0)),
         blue = SolidTexture(dvec3(0, 0, 1));
    red->finish.ambient = green->finish.ambient = blue->finish.ambient = dvec3(1);
    s.objects.push_back(MakeObject(scene::Sphere{{1.5, 0, 0}, 0.5}, red));
    s.objects.push_back(MakeObject(scene::Sphere{{-1.5, 0, 0}, 0.5}, green));
    s.objects.push_back(MakeObject(scene::Sphere{{0, 1.2, 0}, 0.4}, blue));
    auto t = BuildTracer(s);
    RayStats stats;
    auto at = [&](double u, double v) { return t->TraceCamera(u, v, 0.01, 0.01, stats); };
    // Find each sphere's centre in the image by scanning.
    double redU = -1, greenU = -1, blueV = -1;
    for (int i = 0; i < 200; ++i) {
        double u = i / 199.0;
        dvec3 c = at(u, 0.5 + 0.05);
        if (c.x > 0.5) redU = u;
        if (c.y > 0.5) greenU = u;
        dvec3 d = at(0.5, u);
        if (d.z > 0.5 && blueV < 0) blueV = u;
    }
    EXPECT_GT(redU, 0.6);
    EXPECT_GE(greenU, 0.0);
    EXPECT_LT(greenU, 0.4);
    EXPECT_GE(blueV, 0.0);
    EXPECT_LT(blueV, 0.5);  // above the centre: v grows downwards
}

TEST(CoreFeatures, OneSphereBuildsNoBvh) {
    auto one = BuildTracer(Spheres(1));
    EXPECT_FALSE(one->Features().bvh);
    EXPECT_EQ(one->Features().bvhNodes, 0u);
    EXPECT_EQ(one->Features().boundedPrimitives, 1u);
    EXPECT_EQ(one->Features().unboundedPrimitives, 1u);  // the plane
    EXPECT_EQ(RenderAll(*one).bvhNodeVisits, 0u);
    auto many = BuildTracer(Spheres(10));
    EXPECT_TRUE(many->Features().bvh);
    EXPECT_GT(many->Features().bvhNodes, 1u);
    EXPECT_GT(RenderAll(*many).bvhNodeVisits, 0u);
}

TEST(CoreFeatures, UnionsAreFlattenedIntoTheAggregate) {
    scene::Scene s = Spheres(0);
    scene::Csg u;
    u.op = scene::CsgOp::Union;
    for (int i = 0; i < 20; ++i)
        u.children.push_back(MakeObject(scene::Sphere{{i * 0.3, 0.5, 0}, 0.2}));
    scene::Object group;
    group.shape = u;
    group.texture = SolidTexture(dvec3(0.5));
    group.parentFromObject = scene::Transform::Translate({-3, 0, 0});
    s.objects.push_back(group);
    auto t = BuildTracer(s);
    EXPECT_FALSE(t->Features().csg);
    EXPECT_EQ(t->Features().boundedPrimitives, 20u);
    EXPECT_TRUE(t->Features().bvh);
}

TEST(CoreFeatures, ShadowlessScenesSpawnNoShadowRays) {
    auto lit = BuildTracer(Spheres(3));
    EXPECT_TRUE(lit->Features().shadowRays);
    EXPECT_GT(RenderAll(*lit).shadowRays, 0u);
    auto shadowless = BuildTracer(Spheres(3, true));
    EXPECT_FALSE(shadowless->Features().shadowRays);
    EXPECT_EQ(RenderAll(*shadowless).shadowRays, 0u);
    // no_shadow on every object: nothing can cast a shadow either.
    scene::Scene s = Spheres(3);
    for (scene::Object& o : s.objects) o.noShadow = true;
    auto none = BuildTracer(s);
    EXPECT_FALSE(none->Features().shadowRays);
    EXPECT_EQ(RenderAll(*none).shadowRays, 0u);
}

TEST(CoreFeatures, OpaqueScenesBuildNoInteriorStackAndNoRefraction) {
    auto opaque = BuildTracer(Spheres(3));
    const FeatureReport& f = opaque->Features();
    EXPECT_FALSE(f.transparency);
    EXPECT_FALSE(f.refraction);
    EXPECT_FALSE(f.interiorStack);
    EXPECT_FALSE(f.reflection);
    EXPECT_TRUE(f.textures);  // the checker
    EXPECT_FALSE(f.differentials);
    RayStats stats = RenderAll(*opaque);
    EXPECT_EQ(stats.refractedRays, 0u);
    EXPECT_EQ(stats.transmittedRays, 0u);
    EXPECT_EQ(stats.reflectedRays, 0u);

    // Transparent but ior 1 everywhere: rays pass straight through, still no stack.
    scene::Scene clear = Spheres(3);
    clear.objects[0].texture = SolidTexture(dvec3(1), 0.5, 0.2);
    auto see = BuildTracer(clear);
    EXPECT_TRUE(see->Features().transparency);
    EXPECT_FALSE(see->Features().interiorStack);
    RayStats s2 = RenderAll(*see);
    EXPECT_GT(s2.transmittedRays, 0u);
    EXPECT_EQ(s2.refractedRays, 0u);

    // Glass: the stack is built and rays refract.
    clear.objects[0].interior = InteriorWithIor(1.5);
    auto glass = BuildTracer(clear);
    EXPECT_TRUE(glass->Features().refraction);
    EXPECT_TRUE(glass->Features().interiorStack);
    EXPECT_GT(RenderAll(*glass).refractedRays, 0u);

    // An ior on an opaque object changes nothing.
    scene::Scene iorOnly = Spheres(3);
    iorOnly.objects[0].interior = InteriorWithIor(1.5);
    EXPECT_FALSE(BuildTracer(iorOnly)->Features().interiorStack);
}

TEST(CoreFeatures, NormalsArePerturbedOnlyWhenATextureHasOne) {
    auto plain = BuildTracer(Spheres(3));
    EXPECT_FALSE(plain->Features().normals);
    EXPECT_EQ(RenderAll(*plain).normalPerturbations, 0u);

    scene::Scene s = Spheres(3);
    auto tex = std::make_shared<scene::Texture>(*s.objects[0].texture);
    auto normal = std::make_shared<scene::Normal>();
    auto pattern = std::make_shared<scene::Pattern>();
    pattern->kind = scene::PatternKind::Bumps;
    normal->pattern = pattern;
    tex->normal = normal;
    s.objects[0].texture = tex;
    auto bumpy = BuildTracer(s);
    EXPECT_TRUE(bumpy->Features().normals);
    std::vector<std::string> names = bumpy->Features().Names();
    EXPECT_NE(std::find(names.begin(), names.end(), "normals"), names.end());
    EXPECT_GT(RenderAll(*bumpy).normalPerturbations, 0u);
}

TEST(CoreFeatures, SkyAndFogOnlyWhenTheSceneHasThem) {
    auto plain = BuildTracer(Spheres(3));
    EXPECT_FALSE(plain->Features().sky);
    EXPECT_FALSE(plain->Features().fog);
    scene::Scene s = Spheres(3);
    auto sky = std::make_shared<scene::SkySphere>();
    scene::Pigment p;
    p.colour.rgb = dvec3(0.2, 0.4, 0.8);
    sky->pigments.push_back(p);
    s.skySphere = sky;
    scene::Fog fog;
    fog.distance = 5;
    fog.colour.rgb = dvec3(1);
    s.fogs.push_back(fog);
    auto t = BuildTracer(s);
    EXPECT_TRUE(t->Features().sky);
    EXPECT_TRUE(t->Features().fog);
    std::vector<std::string> names = t->Features().Names();
    EXPECT_NE(std::find(names.begin(), names.end(), "sky_sphere"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "fog"), names.end());
}

TEST(CoreFeatures, CsgIsReportedWhenItIsTraced) {
    scene::Scene s = Spheres(0);
    scene::Csg d;
    d.op = scene::CsgOp::Difference;
    d.children.push_back(MakeObject(scene::Box{{-1, 0, -1}, {1, 1, 1}}));
    d.children.push_back(MakeObject(scene::Sphere{{0, 1, 0}, 0.8}));
    scene::Object o;
    o.shape = d;
    s.objects.push_back(o);
    auto t = BuildTracer(s);
    EXPECT_TRUE(t->Features().csg);
    std::vector<std::string> names = t->Features().Names();
    EXPECT_NE(std::find(names.begin(), names.end(), "csg"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "shadows"), names.end());
}

/// Spheres (one mirror, one glass) on a checker floor, all scaled by `scale` about the origin,
/// seen by a camera `distance` away (scaled) with the angle that keeps the same view.
scene::Scene ScaledScene(double scale, double distance) {
    scene::Scene s;
    s.background.rgb = dvec3(0.2, 0.3, 0.5);
    dvec3 target(0, 0.6, 0);
    dvec3 dir = glm::normalize(dvec3(0, 2, -6) - target);
    double baseDistance = glm::length(dvec3(0, 2, -6) - target);
    double angle = 2 * std::atan(std::tan(0.5 * 67.38 * M_PI / 180) * baseDistance / distance);
    s.camera = LookAt((target + dir * distance) * scale, target * scale, angle * 180 / M_PI);
    s.lights.push_back({dvec3(5, 8, -4) * scale, {1, 1, 1}, false});
    scene::Csg group;
    group.op = scene::CsgOp::Union;
    auto mirror = SolidTexture(dvec3(0.3));
    mirror->finish.reflection.min = mirror->finish.reflection.max = dvec3(0.7);
    mirror->finish.phong = 0.8;
    group.children.push_back(MakeObject(scene::Sphere{{-1, 0.7, 0}, 0.7}, mirror));
    auto glass = SolidTexture(dvec3(1), 0.9, 0);
    glass->finish.reflection.max = dvec3(1);
    glass->finish.reflection.fresnel = true;
    scene::Object ball = MakeObject(scene::Sphere{{1, 0.7, 0}, 0.7}, glass);
    ball.interior = InteriorWithIor(1.5);
    group.children.push_back(ball);
    group.children.push_back(MakeObject(scene::Box{{-0.3, 0, -1.5}, {0.3, 0.6, -0.9}},
                                        SolidTexture(dvec3(0.9, 0.8, 0.2))));
    group.children.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, Checker()));
    scene::Object o;
    o.shape = group;
    o.parentFromObject = scene::Transform::Scale(dvec3(scale));
    s.objects.push_back(o);
    return s;
}

std::vector<dvec3> Picture(const scene::Scene& s, int w, int h, RayStats* stats) {
    auto t = BuildTracer(s);
    std::vector<dvec3> px;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) px.push_back(TracePixel(*t, x, y, w, h, *stats));
    return px;
}

/// Share of pixels that differ by more than 2/255 in some channel.
double DifferentShare(const std::vector<dvec3>& a, const std::vector<dvec3>& b) {
    int diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (MaxAbsComponent(a[i] - b[i]) > 2.0 / 255) ++diff;
    return static_cast<double>(diff) / a.size();
}

TEST(CoreFeatures, ScaledScenesRenderTheSamePicture) {
    const int w = 80, h = 60;
    RayStats stats;
    std::vector<dvec3> reference = Picture(ScaledScene(1, 6.32), w, h, &stats);
    for (double scale : {1e-5, 1e6}) {
        std::vector<dvec3> scaled = Picture(ScaledScene(scale, 6.32), w, h, &stats);
        // Checker cells straddling an edge may flip on an isolated pixel; nothing more.
        EXPECT_LT(DifferentShare(reference, scaled), 0.003) << scale;
    }
    // A camera 1e8 away with a matching narrow angle, against one 1e5 away (both nearly
    // orthographic, so only the offsets differ).
    std::vector<dvec3> nearOrtho = Picture(ScaledScene(1, 1e5), w, h, &stats);
    std::vector<dvec3> farAway = Picture(ScaledScene(1, 1e8), w, h, &stats);
    EXPECT_LT(DifferentShare(nearOrtho, farAway), 0.003);
    EXPECT_EQ(stats.nanSamples, 0u);
    EXPECT_GT(stats.refractedRays, 0u);
}

TEST(CoreFeatures, FixedZeroOffsetShowsAcneRobustOffsetDoesNot) {
    scene::Scene s = Spheres(3);
    // A slightly tilted floor: hit points o + t d land randomly above or below it.
    s.objects.back().shape = scene::Plane{{0.05, 1, 0.03}, -0.013};
    const int w = 64, h = 48;
    RayStats stats;
    std::vector<dvec3> robust = Picture(s, w, h, &stats);
    s.globals.rayOffset = scene::RayOffsetMode::Fixed;
    s.globals.rayOffsetEpsilon = 0;
    std::vector<dvec3> naive = Picture(s, w, h, &stats);
    // Shadow rays starting on the computed hit point re-hit their own surface about half
    // of the time.
    EXPECT_GT(DifferentShare(robust, naive), 0.15);
    s.globals.rayOffsetEpsilon = 1e-6;
    std::vector<dvec3> epsilon = Picture(s, w, h, &stats);
    EXPECT_LT(DifferentShare(robust, epsilon), 0.01);
    EXPECT_EQ(stats.nanSamples, 0u);
}

}  // namespace
}  // namespace snell::render
