// The core's use of the texture module: pattern pigments evaluated by TextureEvaluator (built
// with the tracer), image maps rendered, lookups counted in RayStats, and point sampling under
// texture_filter none identical to POV-Ray's checker rule.

#include "tests/render/core_test_util.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

namespace snell::render {
namespace {

namespace fs = std::filesystem;
using testing::LookAt;
using testing::MakeObject;
using testing::TracePixel;

std::unique_ptr<Tracer> Build(const scene::Scene& s, scene::TextureFilter filter,
                              int* errors = nullptr) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    TraceOptions options;
    options.textureFilter = filter;
    auto t = Tracer::Build(s, options, diags);
    if (errors) *errors = static_cast<int>(diags.ErrorCount());
    return t;
}

/// A texture that shows its pigment unlit: ambient 1, no diffuse.
std::shared_ptr<scene::Texture> Unlit(scene::Pigment pigment) {
    auto t = std::make_shared<scene::Texture>();
    t->pigment = std::move(pigment);
    t->finish.ambient = dvec3(1.0);
    t->finish.diffuse = 0.0;
    return t;
}

scene::Pigment CheckerPigment() {
    scene::Pigment p;
    p.kind = scene::PigmentKind::Checker;
    p.checker[0].rgb = dvec3(1.0, 0.5, 0.25);
    p.checker[1].rgb = dvec3(0.1, 0.2, 0.6);
    return p;
}

/// POV-Ray's checker rule, written out independently of both the core and the module.
dvec3 PovChecker(const dvec3& q) {
    long sum = static_cast<long>(std::floor(q.x + 1e-10)) +
               static_cast<long>(std::floor(q.y + 1e-10)) +
               static_cast<long>(std::floor(q.z + 1e-10));
    return (sum & 1) ? dvec3(0.1, 0.2, 0.6) : dvec3(1.0, 0.5, 0.25);
}

TEST(CoreTexture, PointSampledCheckerFollowsPovRaysRuleAndIsCounted) {
    scene::Scene s;
    s.camera = LookAt({0.3, 3, -5}, {0, 0, 2});
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, Unlit(CheckerPigment())));
    auto tracer = Build(s, scene::TextureFilter::None);
    ASSERT_TRUE(tracer);
    EXPECT_TRUE(tracer->Features().textures);
    EXPECT_FALSE(tracer->Features().differentials);
    const int w = 48, h = 36;
    RayStats stats;
    int floorPixels = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            dvec3 c = TracePixel(*tracer, x, y, w, h, stats);
            if (c == dvec3(0.0)) continue;  // sky
            ++floorPixels;
            // The hit point itself is not exposed; every lit pixel shows exactly one of the
            // two colours (no blend: point sampling).
            EXPECT_TRUE(c == dvec3(1.0, 0.5, 0.25) || c == dvec3(0.1, 0.2, 0.6))
                << x << "," << y << ": " << c.x << " " << c.y << " " << c.z;
        }
    }
    EXPECT_GT(floorPixels, w * h / 3);
    EXPECT_EQ(stats.textureLookups, static_cast<std::uint64_t>(floorPixels));
    EXPECT_EQ(stats.filteredLookups, 0u);
    EXPECT_EQ(stats.footprintSum, 0.0);
}

TEST(CoreTexture, CheckerCellsSitWhereThePovRayRulePutsThem) {
    // Looking straight down at the plane y = 0 from above, the pixel centre's hit point is
    // known in closed form, so each pixel's colour can be checked against the rule.
    scene::Scene s;
    scene::Camera cam;
    cam.location = dvec3(0.37, 4.0, 0.21);
    cam.direction = dvec3(0, -1, 0);
    cam.right = dvec3(1.0, 0, 0);
    cam.up = dvec3(0, 0, 1);
    s.camera = cam;
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, 0}, Unlit(CheckerPigment())));
    auto tracer = Build(s, scene::TextureFilter::None);
    ASSERT_TRUE(tracer);
    const int w = 40, h = 40;
    RayStats stats;
    int checked = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            double u = (x + 0.5) / w, v = (y + 0.5) / h;
            // Image point (u, v) looks along direction + (u-1/2) right + (1/2-v) up, so the
            // hit on y = 0 lies 4 units along it.
            dvec3 q = cam.location + 4.0 * dvec3(u - 0.5, -1.0, 0.5 - v);
            // Skip pixels within rounding of a cell edge.
            if (std::abs(q.x - std::round(q.x)) < 1e-6 || std::abs(q.z - std::round(q.z)) < 1e-6)
                continue;
            dvec3 c = TracePixel(*tracer, x, y, w, h, stats);
            EXPECT_EQ(c, PovChecker(dvec3(q.x, 0.0, q.z))) << x << "," << y;
            ++checked;
        }
    }
    EXPECT_GT(checked, w * h / 2);
}

class CoreImageMap : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() /
              ("snell_core_texture_" + std::to_string(::getpid()) + "_" +
               std::to_string(::testing::UnitTest::GetInstance()
                                                         ->current_test_info()
                                                         ->line()));
        fs::create_directories(dir);
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
    /// A w x h 8-bit RGB PNG of one colour (0 or 255 per channel: exact in any gamma).
    void WritePng(const fs::path& path, int w, int h, const unsigned char rgb[3]) {
        std::vector<unsigned char> pixels(static_cast<std::size_t>(w * h * 3));
        for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = rgb[i % 3];
        auto out = OIIO::ImageOutput::create(path.string());
        ASSERT_TRUE(out);
        OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
        ASSERT_TRUE(out->open(path.string(), spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
        out->close();
    }
    scene::Scene Card(const std::string& path, const std::string& resolved) {
        auto map = std::make_shared<scene::ImageMap>();
        map->format = "png";
        map->path = path;
        map->resolvedPath = resolved;
        map->once = true;
        scene::Pigment p;
        p.kind = scene::PigmentKind::ImageMap;
        p.image = map;
        scene::Scene s;
        // The planar map spans (0,0)-(1,1) in the xy plane; the camera sees it in the middle
        // of a blue background.
        s.camera = LookAt({0.5, 0.5, -3}, {0.5, 0.5, 0});
        s.background.rgb = dvec3(0, 0, 1);
        s.objects.push_back(MakeObject(scene::Plane{{0, 0, -1}, 0}, Unlit(p)));
        return s;
    }
    fs::path dir;
};

TEST_F(CoreImageMap, ImageCardRendersItsImageAndIsClearOffIt) {
    const unsigned char white[3] = {255, 255, 255};
    fs::path file = dir / "card.png";
    WritePng(file, 4, 4, white);
    auto tracer = Build(Card("card.png", file.string()), scene::TextureFilter::None);
    ASSERT_TRUE(tracer);
    RayStats stats;
    dvec3 centre = TracePixel(*tracer, 16, 12, 32, 24, stats);
    EXPECT_NEAR(centre.x, 1.0, 1e-6);
    EXPECT_NEAR(centre.y, 1.0, 1e-6);
    EXPECT_NEAR(centre.z, 1.0, 1e-6);
    EXPECT_EQ(stats.textureLookups, 1u);
    // Off a `once` image the pigment is clear: the background shows through the plane.
    dvec3 corner = TracePixel(*tracer, 1, 1, 32, 24, stats);
    EXPECT_EQ(corner, dvec3(0, 0, 1));
}

TEST_F(CoreImageMap, MissingImageFailsTheBuildWithAnError) {
    int errors = 0;
    auto tracer = Build(Card("nowhere.png", ""), scene::TextureFilter::None, &errors);
    EXPECT_FALSE(tracer);
    EXPECT_EQ(errors, 1);
}

}  // namespace
}  // namespace snell::render
