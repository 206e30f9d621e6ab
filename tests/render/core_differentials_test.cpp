// Ray differentials in the core: only scenes with a filtered pattern pay for them, the
// transferred footprint matches the closed form, and the differential propagated through a
// reflection off a sphere matches finite differences of actually traced neighbouring rays.

#include "render/differentials.h"
#include "tests/render/core_test_util.h"

#include <gtest/gtest.h>

namespace snell::render {
namespace {

using testing::BuildCore;
using testing::LookAt;
using testing::MakeObject;
using testing::SolidTexture;
using testing::TracePixel;

std::unique_ptr<Tracer> Build(const scene::Scene& s, scene::TextureFilter filter) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    TraceOptions options;
    options.textureFilter = filter;
    options.width = 40;
    options.height = 40;
    return Tracer::Build(s, options, diags);
}

std::shared_ptr<scene::Texture> Checker() {
    auto t = std::make_shared<scene::Texture>();
    t->pigment.kind = scene::PigmentKind::Checker;
    t->pigment.checker[0].rgb = dvec3(1);
    t->pigment.checker[1].rgb = dvec3(0.1, 0.2, 0.6);
    return t;
}

/// A camera 4 above the plane y = 0 looking straight down, right and up of length 1.
scene::Scene TopView(std::shared_ptr<scene::Texture> floor) {
    scene::Scene s;
    s.camera.location = dvec3(0.37, 4.0, 0.21);
    s.camera.direction = dvec3(0, -1, 0);
    s.camera.right = dvec3(1, 0, 0);
    s.camera.up = dvec3(0, 0, 1);
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, std::move(floor)));
    return s;
}

RayStats RenderAll(const Tracer& t, int w = 40, int h = 40) {
    RayStats stats;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) TracePixel(t, x, y, w, h, stats);
    return stats;
}

TEST(CoreDifferentials, OnlyFilteredPatternsPayForDifferentials) {
    // Point sampling: no differential arithmetic at all.
    auto none = Build(TopView(Checker()), scene::TextureFilter::None);
    EXPECT_FALSE(none->Features().differentials);
    RayStats s0 = RenderAll(*none);
    EXPECT_EQ(s0.differentialRays, 0u);
    EXPECT_EQ(s0.filteredLookups, 0u);
    // Solid colours only: none either, whatever the filter.
    auto solid = Build(TopView(SolidTexture(dvec3(0.5))), scene::TextureFilter::Differentials);
    EXPECT_FALSE(solid->Features().differentials);
    EXPECT_EQ(RenderAll(*solid).differentialRays, 0u);
    // The distance filter needs path lengths, not differentials.
    auto distance = Build(TopView(Checker()), scene::TextureFilter::Distance);
    EXPECT_FALSE(distance->Features().differentials);
    RayStats sd = RenderAll(*distance);
    EXPECT_EQ(sd.differentialRays, 0u);
    EXPECT_EQ(sd.filteredLookups, sd.textureLookups);
    // A filtered checker: every camera ray carries them.
    auto full = Build(TopView(Checker()), scene::TextureFilter::Differentials);
    EXPECT_TRUE(full->Features().differentials);
    RayStats s1 = RenderAll(*full);
    EXPECT_EQ(s1.differentialRays, 40u * 40u);
    EXPECT_EQ(s1.filteredLookups, 40u * 40u);
}

TEST(CoreDifferentials, TransferredFootprintOfATopViewIsHeightTimesSpacing) {
    // Every pixel's neighbour lands exactly 4 * du * |right| = 0.1 away on the floor, so the
    // checker's box footprint (2 x the larger half-width sqrt((a^2 + b^2) / 4)) is 0.1.
    auto t = Build(TopView(Checker()), scene::TextureFilter::Differentials);
    RayStats s = RenderAll(*t);
    ASSERT_GT(s.filteredLookups, 0u);
    EXPECT_NEAR(s.footprintSum / static_cast<double>(s.filteredLookups), 0.1, 1e-9);
    // The distance filter's width is the ray length times the spread angle: about the same
    // in the middle, growing towards the corners (longer rays).
    auto d = Build(TopView(Checker()), scene::TextureFilter::Distance);
    RayStats sd = RenderAll(*d);
    double mean = sd.footprintSum / static_cast<double>(sd.filteredLookups);
    EXPECT_GT(mean, 0.1 * 0.99);
    EXPECT_LT(mean, 0.1 * 1.3);
}

/// Traces `ray` against the shape: hit interaction with derivatives; false on a miss.
bool HitShape(const Shape& shape, const RayDifferential& ray, SurfaceInteraction* si) {
    Hit hit;
    if (!shape.Intersect(ray, &hit, false)) return false;
    hit.shape = &shape;
    *si = shape.Interact(ray, hit, true);
    return true;
}

dvec3 Mirror(const dvec3& d, const dvec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

double RelativeError(const dvec3& got, const dvec3& want) {
    return glm::length(got - want) / glm::length(want);
}

TEST(CoreDifferentials, ReflectionOffASphereMatchesTracedNeighbours) {
    // Relative error bound 1e-3: the differentials are first order, the neighbours are one
    // 1e-5 step away, so their difference deviates from the linear term by O(1e-5) times the
    // curvature (measured: about 2e-4 at the most oblique hit; 2e-3 with a 1e-4 step, as a
    // first-order method should).
    constexpr double kBound = 1e-3;
    constexpr double kStep = 1e-5;
    scene::Scene s;
    s.camera = LookAt({0, 0, -5}, {0, 0, 0});
    scene::Object sphere = MakeObject(scene::Sphere{{0.2, -0.1, 0.3}, 1.3});
    sphere.parentFromObject = scene::Transform::Scale(dvec3(1.0, 0.7, 1.2));  // an ellipsoid
    s.objects.push_back(sphere);
    auto core = BuildCore(s);
    ASSERT_TRUE(core);
    ASSERT_EQ(core->spheres.size(), 1u);
    const Shape& shape = core->spheres[0];

    const dvec3 o(0.3, 0.2, -5.0);
    auto dirAt = [](double u, double v) {
        return glm::normalize(dvec3(0, 0, 1) + u * dvec3(1, 0, 0) + v * dvec3(0, 1, 0));
    };
    int checked = 0;
    for (double u : {-0.15, 0.0, 0.08, 0.17}) {
        for (double v : {-0.1, 0.05, 0.12}) {
            RayDifferential ray(o, dirAt(u, v));
            ray.hasDifferentials = true;
            ray.rxOrigin = ray.ryOrigin = o;
            ray.rxDirection = dirAt(u + kStep, v);
            ray.ryDirection = dirAt(u, v + kStep);
            SurfaceInteraction si;
            if (!HitShape(shape, ray, &si)) continue;
            ASSERT_TRUE(TransferDifferentials(ray, &si));
            dvec3 n = glm::dot(si.n, ray.d) > 0 ? -si.n : si.n;
            RayDifferential refl(si.p, Mirror(ray.d, n));
            ReflectDifferentials(ray, si, n, &refl);
            ASSERT_TRUE(refl.hasDifferentials);

            // The neighbours, traced for real.
            RayDifferential nx(o, ray.rxDirection), ny(o, ray.ryDirection);
            SurfaceInteraction sx, sy;
            ASSERT_TRUE(HitShape(shape, nx, &sx));
            ASSERT_TRUE(HitShape(shape, ny, &sy));
            dvec3 nnx = glm::dot(sx.n, nx.d) > 0 ? -sx.n : sx.n;
            dvec3 nny = glm::dot(sy.n, ny.d) > 0 ? -sy.n : sy.n;
            EXPECT_LT(RelativeError(si.dpdx, sx.p - si.p), kBound) << u << " " << v;
            EXPECT_LT(RelativeError(si.dpdy, sy.p - si.p), kBound) << u << " " << v;
            EXPECT_LT(RelativeError(refl.rxDirection - refl.d, Mirror(nx.d, nnx) - refl.d),
                      kBound)
                << u << " " << v;
            EXPECT_LT(RelativeError(refl.ryDirection - refl.d, Mirror(ny.d, nny) - refl.d),
                      kBound)
                << u << " " << v;
            EXPECT_LT(RelativeError(refl.rxOrigin - refl.o, sx.p - si.p), kBound);
            ++checked;
        }
    }
    EXPECT_GE(checked, 8);
}

TEST(CoreDifferentials, GrazingNeighboursAreDroppedNotHuge) {
    SurfaceInteraction si;
    si.p = dvec3(0.0);
    si.n = dvec3(0, 1, 0);
    RayDifferential ray(dvec3(-1, 1, 0), glm::normalize(dvec3(1, -1, 0)));
    ray.hasDifferentials = true;
    ray.rxOrigin = ray.ryOrigin = ray.o;
    ray.rxDirection = dvec3(1, 0, 0);  // parallel to the plane: never meets it
    ray.ryDirection = ray.d;
    EXPECT_FALSE(TransferDifferentials(ray, &si));
    EXPECT_EQ(si.dpdx, dvec3(0.0));
    EXPECT_EQ(si.dpdy, dvec3(0.0));
    // A non-finite incoming differential is dropped on reflection too.
    RayDifferential bad = ray;
    bad.rxDirection = dvec3(std::nan(""), 0, 0);
    RayDifferential out(si.p, Mirror(ray.d, si.n));
    ReflectDifferentials(bad, si, si.n, &out);
    EXPECT_FALSE(out.hasDifferentials);
}

}  // namespace
}  // namespace snell::render
