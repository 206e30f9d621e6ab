// The footprint AOV: its values (a plane seen head-on gives a footprint proportional to its
// distance, a magnifier a smaller one under the lens than beside it, the distance filter a
// larger one there than the differentials), what it costs (differentials turned on only for
// it, reported as such), and the driver's promises: the picture is the same bits with and
// without it, and the AOV image is the same for any thread count and sampling method.

#include "render/aov.h"
#include "tests/render/core_test_util.h"
#include "tests/render/driver_fake_tracer.h"

#include <gtest/gtest.h>

namespace snell::render {
namespace {

using testing::MakeCsg;
using testing::MakeObject;

std::unique_ptr<Tracer> Build(const scene::Scene& s, scene::TextureFilter filter, bool aov,
                              int size = 40, int spp = 1) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    TraceOptions options;
    options.textureFilter = filter;
    options.width = options.height = size;
    options.samplesPerPixel = spp;
    options.aovs.footprint = aov;
    return Tracer::Build(s, options, diags);
}

std::shared_ptr<scene::Texture> Checker(double scale = 1.0) {
    auto t = std::make_shared<scene::Texture>();
    t->pigment.kind = scene::PigmentKind::Checker;
    t->pigment.checker[0].rgb = dvec3(1);
    t->pigment.checker[1].rgb = dvec3(0.1, 0.2, 0.6);
    t->pigment.textureFromPigment = scene::Transform::Scale(dvec3(scale));
    return t;
}

/// A camera `height` above the floor y = 0 looking straight down; right and up of length 1.
scene::Scene TopView(double height, std::shared_ptr<scene::Texture> floor) {
    scene::Scene s;
    s.camera.location = dvec3(0.37, height, 0.21);
    s.camera.direction = dvec3(0, -1, 0);
    s.camera.right = dvec3(1, 0, 0);
    s.camera.up = dvec3(0, 0, 1);
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, std::move(floor)));
    return s;
}

/// The footprint AOV of one sample through image point (u, v) with a 1/40 spacing.
double FootprintAt(const Tracer& t, double u, double v, SampleAovs* out = nullptr) {
    RayStats stats;
    SampleAovs aovs;
    t.TraceCamera(u, v, 1.0 / 40, 1.0 / 40, stats, &aovs);
    if (out) *out = aovs;
    return aovs.footprint;
}

TEST(DriverAov, HeadOnPlaneFootprintIsProportionalToDistance) {
    // Straight down at the image centre the neighbour ray lands d * du * |right| away: with
    // du = 1/40, d/40 (in checker cells, which the scale 0.5 halves: d/20).
    for (scene::TextureFilter filter : {scene::TextureFilter::None, scene::TextureFilter::Distance,
                                        scene::TextureFilter::Differentials}) {
        for (double d : {0.5, 2.0, 8.0, 1000.0}) {
            auto t = Build(TopView(d, Checker(0.5)), filter, true);
            ASSERT_TRUE(t);
            SampleAovs a;
            double w = FootprintAt(*t, 0.5, 0.5, &a);
            EXPECT_TRUE(a.footprintFromLookup);
            EXPECT_NEAR(w, d / 20.0, 1e-9 * d) << "filter " << static_cast<int>(filter);
        }
    }
    // Without a pattern: the camera hit's footprint, in world units.
    auto solid = Build(TopView(4.0, testing::SolidTexture(dvec3(0.5))),
                       scene::TextureFilter::Differentials, true);
    SampleAovs a;
    EXPECT_NEAR(FootprintAt(*solid, 0.5, 0.5, &a), 4.0 / 40.0, 1e-12);
    EXPECT_TRUE(a.footprintFromHit);
    EXPECT_FALSE(a.footprintFromLookup);
    // The background has none.
    scene::Scene empty = TopView(4.0, Checker());
    empty.camera.direction = dvec3(0, 1, 0);
    auto sky = Build(empty, scene::TextureFilter::Differentials, true);
    EXPECT_EQ(FootprintAt(*sky, 0.5, 0.5), 0.0);
}

/// The magnifying glass: a lens of two intersected spheres (glass, ior 1.5) held 1.5
/// over a fine checker, seen from 5 above.
scene::Scene Magnifier() {
    scene::Scene s = TopView(5.0, Checker(0.1));
    scene::Object lens = MakeCsg(scene::CsgOp::Intersection,
                                 {MakeObject(scene::Sphere{{0, 3.2, 0}, 2.0}),
                                  MakeObject(scene::Sphere{{0, -0.2, 0}, 2.0})});
    lens.parentFromObject = scene::Transform::Translate({0.37, 0, 0.21});
    lens.texture = testing::SolidTexture(dvec3(1), 0, 1.0);
    lens.interior = testing::InteriorWithIor(1.5);
    s.objects.push_back(lens);
    return s;
}

TEST(DriverAov, MagnifierShrinksTheFootprintUnderTheLens) {
    auto t = Build(Magnifier(), scene::TextureFilter::Differentials, true);
    ASSERT_TRUE(t);
    double under = FootprintAt(*t, 0.5, 0.5);
    double beside = FootprintAt(*t, 0.5, 0.95);  // off the lens (radius ~1.05 at height 1.5)
    EXPECT_GT(under, 0.0);
    EXPECT_LT(under, 0.6 * beside) << under << " " << beside;
    // The distance filter knows only the path length, which the lens makes longer, not
    // shorter: it over-blurs exactly where the differentials see magnification.
    auto d = Build(Magnifier(), scene::TextureFilter::Distance, true);
    EXPECT_GT(FootprintAt(*d, 0.5, 0.5), 1.5 * under);
    // With point sampling the AOV still shows the differentials' footprint.
    auto none = Build(Magnifier(), scene::TextureFilter::None, true);
    EXPECT_DOUBLE_EQ(FootprintAt(*none, 0.5, 0.5), under);
}

TEST(DriverAov, DifferentialsOnlyForTheAovAreReported) {
    auto plain = Build(Magnifier(), scene::TextureFilter::None, false);
    EXPECT_FALSE(plain->Features().differentials);
    auto aov = Build(Magnifier(), scene::TextureFilter::None, true);
    EXPECT_TRUE(aov->Features().differentials);
    EXPECT_TRUE(aov->Features().differentialsForAov);
    std::vector<std::string> names = aov->Features().Names();
    EXPECT_NE(std::find(names.begin(), names.end(), "differentials-for-aov"), names.end());
    // Filtered textures need them anyway: not "for the AOV".
    auto filtered = Build(Magnifier(), scene::TextureFilter::Differentials, true);
    EXPECT_TRUE(filtered->Features().differentials);
    EXPECT_FALSE(filtered->Features().differentialsForAov);
}

RenderSettings Settings(AntiAlias aa, int threads, bool aov) {
    RenderSettings s;
    s.width = s.height = 40;
    s.antiAlias = aa;
    s.aaMethod = 1;
    s.samplesPerPixel = 4;
    s.threads = threads;
    s.tileSize = 16;
    s.aovs.footprint = aov;
    return s;
}

TEST(DriverAov, SamePictureWithAndWithoutAndSameAovForAnyThreadCount) {
    for (scene::TextureFilter filter :
         {scene::TextureFilter::None, scene::TextureFilter::Differentials}) {
        auto plain = Build(Magnifier(), filter, false);
        auto withAov = Build(Magnifier(), filter, true);
        for (AntiAlias aa : {AntiAlias::Off, AntiAlias::Stratified, AntiAlias::Adaptive}) {
            for (int method : {1, 2}) {
                if (method == 2 && aa != AntiAlias::Adaptive) continue;
                SCOPED_TRACE(::testing::Message() << "filter " << static_cast<int>(filter)
                                                  << " aa " << static_cast<int>(aa) << " method "
                                                  << method);
                RenderSettings s = Settings(aa, 1, false);
                s.aaMethod = method;
                RenderResult a = RenderImage(*plain, s);
                EXPECT_TRUE(a.aovs.footprint.empty());
                s.aovs.footprint = true;
                RenderResult b = RenderImage(*withAov, s);
                EXPECT_TRUE(testing::BitwiseEqual(a.image, b.image));
                ASSERT_EQ(b.aovs.footprint.size(), 40u * 40u);
                int positive = 0;
                for (float w : b.aovs.footprint) {
                    EXPECT_TRUE(std::isfinite(w));
                    positive += w > 0 ? 1 : 0;
                }
                EXPECT_EQ(positive, 40 * 40);
                s.threads = 3;
                RenderResult c = RenderImage(*withAov, s);
                EXPECT_EQ(c.aovs.footprint, b.aovs.footprint);
            }
        }
    }
}

TEST(DriverAov, StratifiedPixelsAverageTheirSamplesFootprints) {
    // 4 spp: each sample's footprint is half a pixel's spacing (1/sqrt(spp)), so the AOV of a
    // head-on plane halves against one sample per pixel.
    auto one = Build(TopView(4.0, Checker()), scene::TextureFilter::Differentials, true, 40, 1);
    auto four = Build(TopView(4.0, Checker()), scene::TextureFilter::Differentials, true, 40, 4);
    RenderResult a = RenderImage(*one, Settings(AntiAlias::Off, 1, true));
    RenderResult b = RenderImage(*four, Settings(AntiAlias::Stratified, 1, true));
    std::size_t centre = 20 * 40 + 20;
    EXPECT_NEAR(b.aovs.footprint[centre], 0.5 * a.aovs.footprint[centre],
                1e-3 * a.aovs.footprint[centre]);
}

TEST(DriverAov, FalseColourIsLogScaledAndBlackWithoutFootprint) {
    AovImages aovs;
    aovs.width = 4;
    aovs.height = 1;
    aovs.footprint = {0.0f, 0.01f, 0.1f, 1.0f};
    double lo = 0, hi = 0;
    Image img = FootprintFalseColour(aovs, &lo, &hi);
    ASSERT_EQ(img.pixels.size(), 4u);
    EXPECT_EQ(img.pixels[0], glm::vec3(0.0f));
    EXPECT_DOUBLE_EQ(lo, 0.01f);
    EXPECT_DOUBLE_EQ(hi, 0.1f);  // the 99th percentile of three values is the middle one
    // Monotone in brightness along the ramp, the middle value at the top of the scale.
    auto luma = [](const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; };
    EXPECT_LT(luma(img.pixels[1]), luma(img.pixels[2]));
    EXPECT_EQ(img.pixels[2], img.pixels[3]);  // clamped above the scale
    // All zero: all black, an empty scale.
    aovs.footprint = {0.0f, 0.0f, 0.0f, 0.0f};
    img = FootprintFalseColour(aovs, &lo, &hi);
    EXPECT_EQ(lo, 0.0);
    EXPECT_EQ(img.pixels[3], glm::vec3(0.0f));
}

}  // namespace
}  // namespace snell::render
