// The Whitted integrator against analytic expectations: the cosine law, energy conservation at
// a glass slab, a mirror in a constant background, total internal reflection at the critical
// angle, the max_trace_level series, and finite results in stiff cases.

#include "tests/render/core_test_util.h"

#include "render/render_driver.h"
#include "render/shading.h"

#include <gtest/gtest.h>

namespace snell::render {
namespace {

using testing::BuildTracer;
using testing::InteriorWithIor;
using testing::LookAt;
using testing::MakeObject;
using testing::SolidTexture;
using testing::TracePixel;

std::shared_ptr<scene::Texture> Finish(std::shared_ptr<scene::Texture> t, double ambient,
                                       double diffuse) {
    t->finish.ambient = glm::dvec3(ambient);
    t->finish.diffuse = diffuse;
    return t;
}

TEST(CoreIntegrator, LambertSphereFollowsTheCosineLaw) {
    scene::Scene s;
    s.camera = LookAt({0, 0, -5}, {0, 0, 0}, 40);
    s.lights.push_back({{10, 10, -10}, {1, 1, 1}, false});
    s.objects.push_back(
        MakeObject(scene::Sphere{{0, 0, 0}, 1}, Finish(SolidTexture(dvec3(1)), 0, 1)));
    auto tracer = BuildTracer(s);
    ASSERT_TRUE(tracer);
    RayStats stats;
    const int w = 64, h = 48;
    int onSphere = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            dvec3 value = TracePixel(*tracer, x, y, w, h, stats);
            // The same ray, intersected analytically.
            double u = (x + 0.5) / w, v = (y + 0.5) / h;
            dvec3 d = glm::normalize(s.camera.direction + (u - 0.5) * s.camera.right +
                                     (0.5 - v) * s.camera.up);
            dvec3 o = s.camera.location;
            double b = glm::dot(o, d), c = glm::dot(o, o) - 1;
            double disc = b * b - c;
            double expected = 0;
            if (disc >= 0) {
                dvec3 p = o + (-b - std::sqrt(disc)) * d;
                dvec3 l = glm::normalize(s.lights[0].position - p);
                expected = std::max(0.0, glm::dot(glm::normalize(p), l));
                ++onSphere;
            }
            EXPECT_NEAR(value.x, expected, 1e-9) << x << "," << y;
        }
    }
    EXPECT_GT(onSphere, 500);
    EXPECT_EQ(stats.nanSamples, 0u);
}

TEST(CoreIntegrator, GlassSlabReflectionAndTransmissionSumToOne) {
    // In a white background, a clear slab with Fresnel reflection and conserve_energy can only
    // redistribute light: every pixel stays white, whatever the angle.
    scene::Scene s;
    s.background.rgb = dvec3(1);
    // Near the critical angle internal reflections approach 1: enough levels that what
    // max_trace_level cuts off (R^levels) stays below the tolerance.
    s.globals.maxTraceLevel = 256;
    s.globals.adcBailout = 1e-9;
    auto glass = Finish(SolidTexture(dvec3(1), 1.0, 0.0), 0, 0);
    glass->finish.reflection.min = dvec3(0);
    glass->finish.reflection.max = dvec3(1);
    glass->finish.reflection.fresnel = true;
    glass->finish.conserveEnergy = true;
    scene::Object slab = MakeObject(scene::Box{{-1e3, -0.5, -1e3}, {1e3, 0.5, 1e3}}, glass);
    slab.interior = InteriorWithIor(1.5);
    s.objects.push_back(slab);
    for (double elevation : {90.0, 60.0, 30.0, 15.0, 10.0}) {
        double e = elevation * M_PI / 180;
        s.camera = LookAt({0, 20 * std::sin(e), -20 * std::cos(e)}, {0, 0, 0}, 20);
        auto tracer = BuildTracer(s);
        RayStats stats;
        double worst = 0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                dvec3 c = TracePixel(*tracer, x, y, 16, 16, stats);
                worst = std::max(worst, MaxAbsComponent(c - dvec3(1)));
            }
        EXPECT_LT(worst, 1e-6) << "elevation " << elevation;
        EXPECT_GT(stats.refractedRays, 0u);
        EXPECT_GT(stats.reflectedRays, 0u);
        EXPECT_EQ(stats.nanSamples, 0u);
    }
}

TEST(CoreIntegrator, MirrorSphereReturnsTheBackground) {
    scene::Scene s;
    s.background.rgb = dvec3(0.3, 0.5, 0.7);
    s.camera = LookAt({0, 0, -4}, {0, 0, 0}, 45);
    auto mirror = Finish(SolidTexture(dvec3(0.5)), 0, 0);
    mirror->finish.reflection.min = mirror->finish.reflection.max = dvec3(1);
    s.objects.push_back(MakeObject(scene::Sphere{{0, 0, 0}, 1}, mirror));
    auto tracer = BuildTracer(s);
    RayStats stats;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) {
            dvec3 c = TracePixel(*tracer, x, y, 32, 32, stats);
            EXPECT_NEAR(c.x, 0.3, 1e-12);
            EXPECT_NEAR(c.y, 0.5, 1e-12);
            EXPECT_NEAR(c.z, 0.7, 1e-12);
        }
    EXPECT_GT(stats.reflectedRays, 200u);
}

/// A camera inside a large glass box, looking at its top face at `degrees` from the normal.
scene::Scene InsideGlass(double degrees) {
    scene::Scene s;
    s.background.rgb = dvec3(1, 0, 0);
    s.globals.maxTraceLevel = 4;
    double a = degrees * M_PI / 180;
    s.camera.location = dvec3(0.0);
    s.camera.direction = dvec3(std::sin(a), std::cos(a), 0);
    s.camera.right = dvec3(0, 0, 1e-9);
    s.camera.up = dvec3(std::cos(a), -std::sin(a), 0) * 1e-9;
    scene::Object box = MakeObject(scene::Box{{-1e3, -1, -1e3}, {1e3, 1, 1e3}},
                                   Finish(SolidTexture(dvec3(1), 1.0, 0.0), 0, 0));
    box.interior = InteriorWithIor(1.5);
    s.objects.push_back(box);
    return s;
}

TEST(CoreIntegrator, TotalInternalReflectionBeyondTheCriticalAngle) {
    const double critical = std::asin(1 / 1.5) * 180 / M_PI;  // 41.81 degrees
    for (double degrees : {0.0, 30.0, critical - 0.05, critical + 0.05, 60.0, 89.0}) {
        auto tracer = BuildTracer(InsideGlass(degrees));
        RayStats stats;
        dvec3 c = tracer->TraceCamera(0.5, 0.5, 1e-3, 1e-3, stats);
        if (degrees < critical) {
            // Leaves through the top into the red background.
            EXPECT_EQ(stats.totalInternalReflections, 0u) << degrees;
            EXPECT_EQ(stats.refractedRays, 1u) << degrees;
            EXPECT_NEAR(c.x, 1.0, 1e-12) << degrees;
        } else {
            // Trapped between the parallel faces until max_trace_level (4): each level's ray
            // is totally reflected, the fifth is cut off, black.
            EXPECT_EQ(stats.refractedRays, 0u) << degrees;
            EXPECT_EQ(stats.totalInternalReflections, 4u) << degrees;
            EXPECT_EQ(stats.traceLevelCutoffs, 1u) << degrees;
            EXPECT_EQ(c, dvec3(0.0)) << degrees;
        }
    }
}

TEST(CoreIntegrator, MaxTraceLevelCutsTheMirrorSeriesToBlack) {
    // Two facing mirrors with ambient a and reflection r: a ray sees a (1 + r + ... r^(L-1)),
    // then black at max_trace_level L (POV-Ray returns black, not the background).
    const double a = 0.1, r = 0.5;
    for (int level : {1, 2, 3, 5, 10}) {
        scene::Scene s;
        s.background.rgb = dvec3(1);
        s.globals.maxTraceLevel = level;
        s.globals.adcBailout = 0;
        s.camera.location = dvec3(0, 1, 0);
        s.camera.direction = dvec3(0, 1, 0);
        s.camera.right = dvec3(1e-9, 0, 0);
        s.camera.up = dvec3(0, 0, 1e-9);
        auto mirror = Finish(SolidTexture(dvec3(1)), a, 0);
        mirror->finish.reflection.min = mirror->finish.reflection.max = dvec3(r);
        s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, mirror));
        s.objects.push_back(MakeObject(scene::Plane{{0, -1, 0}, -2}, mirror));
        auto tracer = BuildTracer(s);
        RayStats stats;
        dvec3 c = tracer->TraceCamera(0.5, 0.5, 1e-3, 1e-3, stats);
        double expected = a * (1 - std::pow(r, level)) / (1 - r);
        EXPECT_NEAR(c.x, expected, 1e-14) << "max_trace_level " << level;
        EXPECT_EQ(stats.traceLevelCutoffs, 1u);
        EXPECT_EQ(stats.maxDepth, level);
    }
}

TEST(CoreIntegrator, AdcBailoutStopsLowWeightRays) {
    scene::Scene s;
    s.globals.maxTraceLevel = 256;
    s.globals.adcBailout = 0.01;
    s.camera.location = dvec3(0, 1, 0);
    s.camera.direction = dvec3(0, 1, 0);
    s.camera.right = dvec3(1e-9, 0, 0);
    s.camera.up = dvec3(0, 0, 1e-9);
    auto mirror = Finish(SolidTexture(dvec3(1)), 0.1, 0);
    mirror->finish.reflection.min = mirror->finish.reflection.max = dvec3(0.5);
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, mirror));
    s.objects.push_back(MakeObject(scene::Plane{{0, -1, 0}, -2}, mirror));
    RayStats stats;
    dvec3 c = BuildTracer(s)->TraceCamera(0.5, 0.5, 1e-3, 1e-3, stats);
    // Weights 1, 1/2, 1/4 ...: the ray of weight 1/128 < 0.01 is the first one dropped.
    EXPECT_EQ(stats.bailouts, 1u);
    EXPECT_EQ(stats.maxDepth, 7);
    EXPECT_NEAR(c.x, 0.1 * (1 - std::pow(0.5, 7)) / 0.5, 1e-14);
}

TEST(CoreIntegrator, FresnelModesAgreeWhereTheyShould) {
    for (double eta : {1.5, 1.0 / 1.5, 1.33, 2.4, 1.0001, 100.0, 0.7}) {
        for (double c = 0; c <= 1.0; c += 1.0 / 64) {
            double exact = FresnelReflectance(scene::FresnelMode::Exact, c, eta);
            double polarized = FresnelReflectance(scene::FresnelMode::Polarized, c, eta);
            double schlick = FresnelReflectance(scene::FresnelMode::Schlick, c, eta);
            // POV-Ray's closed form is the average of the s and p terms.
            EXPECT_NEAR(exact, polarized, 1e-12) << eta << " " << c;
            EXPECT_GE(schlick, 0.0);
            EXPECT_LE(schlick, 1.0);
            EXPECT_TRUE(std::isfinite(exact) && std::isfinite(polarized));
        }
        // Grazing incidence reflects everything; normal incidence gives ((n-1)/(n+1))^2.
        EXPECT_NEAR(FresnelReflectance(scene::FresnelMode::Exact, 0.0, eta), 1.0, 1e-12);
        if (eta > 1) {
            EXPECT_NEAR(FresnelReflectance(scene::FresnelMode::Exact, 1.0, eta),
                        std::pow((eta - 1) / (eta + 1), 2), 1e-12);
        }
    }
}

TEST(CoreIntegrator, StiffDielectricsStayFinite) {
    // Grazing views of nested, coincident and extreme-ior dielectrics: never NaN or Inf.
    for (double ior : {1.0, 1.0001, 0.7, 1.5, 100.0}) {
        scene::Scene s;
        s.background.rgb = dvec3(0.2, 0.4, 0.6);
        s.globals.maxTraceLevel = 20;
        s.lights.push_back({{3, 5, -3}, {1, 1, 1}, false});
        s.camera = LookAt({0, 0.05, -4}, {0, 0, 0}, 60);
        auto glass = Finish(SolidTexture(dvec3(1, 0.9, 0.8), 0.9, 0.05), 0.05, 0.1);
        glass->finish.reflection.max = dvec3(1);
        glass->finish.reflection.fresnel = true;
        glass->finish.specular = 0.5;
        for (double r : {1.0, 0.7, 0.7, 0.3}) {  // two coincident spheres in the middle
            scene::Object o = MakeObject(scene::Sphere{{0, 0, 0}, r}, glass);
            o.interior = InteriorWithIor(ior * (1 + r));
            s.objects.push_back(o);
        }
        s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, -1}, SolidTexture(dvec3(1))));
        auto tracer = BuildTracer(s);
        RayStats stats;
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 32; ++x) {
                dvec3 c = TracePixel(*tracer, x, y, 32, 24, stats);
                EXPECT_TRUE(IsFinite(c));
            }
        EXPECT_EQ(stats.nanSamples, 0u) << ior;
    }
}

TEST(CoreIntegrator, TraceCameraIsAPureFunction) {
    scene::Scene s;
    s.camera = LookAt({0, 1, -4}, {0, 0, 0});
    s.lights.push_back({{3, 5, -3}, {1, 1, 1}, false});
    auto t = SolidTexture(dvec3(0.8, 0.5, 0.2), 0.3, 0.2);
    t->finish.reflection.max = t->finish.reflection.min = dvec3(0.3);
    scene::Object o = MakeObject(scene::Sphere{{0, 0, 0}, 1}, t);
    o.interior = InteriorWithIor(1.4);
    s.objects.push_back(o);
    auto tracer = BuildTracer(s);
    RayStats a, b;
    for (int i = 0; i < 100; ++i) {
        double u = (i % 10 + 0.37) / 10, v = (i / 10 + 0.61) / 10;
        dvec3 first = tracer->TraceCamera(u, v, 0.01, 0.01, a);
        dvec3 second = tracer->TraceCamera(u, v, 0.01, 0.01, b);
        EXPECT_EQ(first, second);
    }
    EXPECT_EQ(a.refractedRays, b.refractedRays);
}

/// A floor under a 5 x 5 grid of spheres lit by two lights: most floor samples are in the
/// shadow of some sphere, and neighbouring samples of different ones.
scene::Scene ShadowGrid() {
    scene::Scene s;
    s.camera = LookAt({0, 6, -9}, {0, 0, 0});
    s.lights.push_back({{-4, 9, -3}, {1, 1, 1}, false});
    s.lights.push_back({{5, 7, 2}, {0.5, 0.5, 0.5}, false});
    s.objects.push_back(
        MakeObject(scene::Plane{{0, 1, 0}, 0}, Finish(SolidTexture(dvec3(0.9)), 0.1, 0.8)));
    for (int i = 0; i < 25; ++i)
        s.objects.push_back(
            MakeObject(scene::Sphere{{(i % 5 - 2) * 1.3, 0.6, (i / 5 - 2) * 1.3}, 0.45},
                       Finish(SolidTexture(dvec3(0.7, 0.4, 0.2)), 0.1, 0.7)));
    return s;
}

TEST(CoreIntegrator, ShadowCacheChangesTheWorkNotTheAnswer) {
    // One RayStats for the whole image keeps the last occluder of each light (the per-tile
    // cache); a fresh RayStats per sample never has one. The colours must agree to the bit,
    // including where the cached occluder does not block the next ray, and the warm cache must
    // save work (measured: 396k tests and node visits against 424k).
    auto tracer = BuildTracer(ShadowGrid());
    ASSERT_TRUE(tracer);
    RayStats warm, coldTotal;
    int cachedMissed = 0;
    const int w = 240, h = 160;  // a pixel's neighbour is usually shadowed by the same sphere
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double u = (x + 0.5) / w, v = (y + 0.5) / h;
            const Primitive* before = warm.shadowOccluders[0];
            RayStats cold;
            dvec3 a = tracer->TraceCamera(u, v, 1.0 / w, 1.0 / h, warm);
            dvec3 b = tracer->TraceCamera(u, v, 1.0 / w, 1.0 / h, cold);
            ASSERT_EQ(a, b) << x << "," << y;
            if (before && warm.shadowOccluders[0] != before) ++cachedMissed;
            coldTotal.Merge(cold);
        }
    EXPECT_EQ(warm.shadowRays, coldTotal.shadowRays);
    EXPECT_GT(cachedMissed, 10);  // the cached sphere did not block: the full search ran
    EXPECT_LT(warm.intersectionTests + warm.bvhNodeVisits,
              coldTotal.intersectionTests + coldTotal.bvhNodeVisits)
        << warm.intersectionTests << " " << warm.bvhNodeVisits << " / "
        << coldTotal.intersectionTests << " " << coldTotal.bvhNodeVisits;
}

TEST(CoreIntegrator, WorkCountsDoNotDependOnTheThreadCount) {
    // The shadow cache lives in each tile's statistics, so the counts are the same for any
    // number of threads, not only the image.
    auto tracer = BuildTracer(ShadowGrid());
    ASSERT_TRUE(tracer);
    RenderSettings s;
    s.width = 70;
    s.height = 45;
    s.tileSize = 16;
    s.threads = 1;
    RenderResult one = RenderImage(*tracer, s);
    for (int threads : {2, 3}) {
        s.threads = threads;
        RenderResult many = RenderImage(*tracer, s);
        EXPECT_EQ(one.image.pixels, many.image.pixels) << threads;
        EXPECT_EQ(one.stats.intersectionTests, many.stats.intersectionTests) << threads;
        EXPECT_EQ(one.stats.bvhNodeVisits, many.stats.bvhNodeVisits) << threads;
        EXPECT_EQ(one.stats.shadowRays, many.stats.shadowRays) << threads;
    }
}

}  // namespace
}  // namespace snell::render
