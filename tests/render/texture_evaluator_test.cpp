// The TextureEvaluator entry point: scene loading and its diagnostics, filter modes and
// statistics, pigment-space contexts, degenerate inputs, and POV-Ray 3.7 itself as the
// reference for point-sampled image maps.

#include "render/texture/texture_evaluator.h"

#include "support/diagnostics.h"
#include "support/source.h"

#include <OpenImageIO/imageio.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace snell::render {
namespace {

namespace fs = std::filesystem;
using scene::TextureFilter;

double SrgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

/// A folder of this test's own: the process id keeps concurrent runs (other worktrees, other
/// ctest jobs) from removing each other's files.
fs::path TestDir() {
    fs::path dir = fs::path(testing::TempDir()) /
                   ("snell_texeval_" + std::to_string(::getpid()) + "_" +
                    std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

/// A random 8-bit RGB PNG; returns its bytes (row 0 = top row of the file).
std::vector<unsigned char> WriteRandomPng(const fs::path& path, int w, int h, unsigned seed) {
    std::vector<unsigned char> bytes(static_cast<std::size_t>(w) * h * 3);
    std::mt19937 rng(seed);
    for (auto& b : bytes) b = static_cast<unsigned char>(rng() & 255);
    auto out = OIIO::ImageOutput::create(path.string());
    EXPECT_TRUE(out);
    out->open(path.string(), OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8));
    out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    out->close();
    return bytes;
}

scene::Colour Rgb(double r, double g, double b, double transmit = 0.0) {
    scene::Colour c;
    c.rgb = {r, g, b};
    c.transmit = transmit;
    return c;
}

scene::Pigment Checker(const scene::Colour& a, const scene::Colour& b) {
    scene::Pigment p;
    p.kind = scene::PigmentKind::Checker;
    p.checker = {a, b};
    return p;
}

scene::Pigment ImagePigment(std::shared_ptr<scene::ImageMap> map) {
    scene::Pigment p;
    p.kind = scene::PigmentKind::ImageMap;
    p.image = std::move(map);
    return p;
}

/// A scene with one sphere per pigment; CSG nesting for the last one, to check the walk.
scene::Scene SceneWith(const std::vector<scene::Pigment>& pigments) {
    scene::Scene s;
    for (std::size_t i = 0; i < pigments.size(); ++i) {
        scene::Object o;
        o.shape = scene::Sphere{};
        auto t = std::make_shared<scene::Texture>();
        t->pigment = pigments[i];
        o.texture = t;
        if (i + 1 == pigments.size() && i > 0) {
            scene::Object csg;
            scene::Csg c;
            c.children.push_back(o);
            csg.shape = c;
            s.objects.push_back(csg);
        } else {
            s.objects.push_back(o);
        }
    }
    return s;
}

TextureContext Context(const glm::dvec3& p, TextureFilter filter, glm::dvec3 dpdx = {},
                       glm::dvec3 dpdy = {}) {
    TextureContext ctx;
    ctx.p = p;
    ctx.filter = filter;
    ctx.dpdx = dpdx;
    ctx.dpdy = dpdy;
    return ctx;
}

bool Finite(const scene::Colour& c) {
    return std::isfinite(c.rgb.x) && std::isfinite(c.rgb.y) && std::isfinite(c.rgb.z) &&
           std::isfinite(c.filter) && std::isfinite(c.transmit);
}

class TextureEvaluatorTest : public testing::Test {
  protected:
    void SetUp() override {
        dir = TestDir();
        options.cacheDir = (dir / "cache").string();
        file = sources.AddBuffer("scene.pov", "pigment { image_map { png \"missing.png\" } }\n");
        range = {file, 10, 41};
    }
    std::shared_ptr<scene::ImageMap> Map(const std::string& path, const std::string& resolved) {
        auto map = std::make_shared<scene::ImageMap>();
        map->format = "png";
        map->path = path;
        map->resolvedPath = resolved;
        map->range = range;
        return map;
    }
    fs::path dir;
    TextureEvaluatorOptions options;
    support::SourceManager sources;
    support::FileId file = 0;
    support::SourceRange range;
};

TEST_F(TextureEvaluatorTest, MissingImageIsAnErrorAtTheImageMapsRange) {
    support::Diagnostics diags(sources);
    auto evaluator =
        TextureEvaluator::Create(SceneWith({ImagePigment(Map("missing.png", ""))}), diags, options);
    EXPECT_EQ(evaluator, nullptr);
    ASSERT_EQ(diags.ErrorCount(), 1u);
    EXPECT_EQ(diags.All()[0].range, range);
    std::string text = diags.Format(diags.All()[0]);
    EXPECT_NE(text.find("scene.pov:1:11: error:"), std::string::npos) << text;
    EXPECT_NE(text.find("missing.png"), std::string::npos) << text;
    EXPECT_NE(text.find("^~~~"), std::string::npos) << text;

    // Resolved by the interpreter but gone (or unreadable) by build time.
    support::Diagnostics later(sources);
    std::ofstream((dir / "junk.png").string()) << "not an image";
    auto again = TextureEvaluator::Create(
        SceneWith({Checker(Rgb(1, 1, 1), Rgb(0, 0, 0)),
                   ImagePigment(Map("gone.png", (dir / "gone.png").string())),
                   ImagePigment(Map("junk.png", (dir / "junk.png").string()))}),
        later, options);
    EXPECT_EQ(again, nullptr);
    EXPECT_EQ(later.ErrorCount(), 2u);
}

/// True if the OpenImageIO texture module is mapped into this process.
bool TextureModuleLoaded() {
    std::ifstream maps("/proc/self/maps");
    std::string line;
    while (std::getline(maps, line))
        if (line.find("libsnell_texture_oiio.so") != std::string::npos) return true;
    return false;
}

TEST_F(TextureEvaluatorTest, LoadsOpenImageIOOnlyForScenesWithImageMaps) {
    // ctest runs each test in a process of its own; a run of the whole binary may have loaded
    // the module in an earlier test, and then there is nothing left to observe here.
    if (TextureModuleLoaded()) GTEST_SKIP() << "module loaded by an earlier test in this process";
    support::Diagnostics diags(sources);
    auto checkerOnly =
        TextureEvaluator::Create(SceneWith({Checker(Rgb(1, 1, 1), Rgb(0, 0, 0))}), diags, options);
    ASSERT_NE(checkerOnly, nullptr);
    TextureStats stats;
    checkerOnly->Evaluate(Checker(Rgb(1, 1, 1), Rgb(0, 0, 0)),
                          Context({0.2, 0.3, 0.4}, TextureFilter::Differentials, {1, 0, 0}), stats);
    EXPECT_FALSE(TextureModuleLoaded());
    WriteRandomPng(dir / "m.png", 4, 4, 24);
    auto withImage = TextureEvaluator::Create(
        SceneWith({ImagePigment(Map("m.png", (dir / "m.png").string()))}), diags, options);
    ASSERT_NE(withImage, nullptr);
    EXPECT_TRUE(TextureModuleLoaded());
}

TEST_F(TextureEvaluatorTest, SolidAndCheckerPigmentsWithStatistics) {
    support::Diagnostics diags(sources);
    auto evaluator = TextureEvaluator::Create(SceneWith({}), diags, options);
    ASSERT_NE(evaluator, nullptr);
    EXPECT_EQ(evaluator->ImageCount(), 0u);
    TextureStats stats;
    scene::Pigment solid;
    solid.colour = Rgb(0.2, 0.4, 0.6, 0.1);
    EXPECT_EQ(evaluator->Evaluate(
                  solid, Context({1, 2, 3}, TextureFilter::Differentials, {1, 0, 0}), stats),
              solid.colour);
    EXPECT_EQ(stats.lookups, 0u);

    scene::Pigment checker = Checker(Rgb(1, 0, 0), Rgb(0, 0, 1, 0.5));
    EXPECT_EQ(evaluator->Evaluate(checker, Context({0.5, 0.5, 0.5}, TextureFilter::None), stats),
              checker.checker[0]);
    EXPECT_EQ(evaluator->Evaluate(checker, Context({1.5, 0.5, 0.5}, TextureFilter::None), stats),
              checker.checker[1]);
    EXPECT_EQ(stats.lookups, 2u);
    EXPECT_EQ(stats.filteredLookups, 0u);
    // Differentials without any footprint: a point sample, not counted as filtered.
    EXPECT_EQ(
        evaluator->Evaluate(checker, Context({1.5, 0.5, 0.5}, TextureFilter::Differentials), stats),
        checker.checker[1]);
    EXPECT_EQ(stats.filteredLookups, 0u);
    // A footprint of many cells: the even blend, colour and transmit alike.
    scene::Colour wide = evaluator->Evaluate(
        checker, Context({1.5, 0.5, 0.5}, TextureFilter::Differentials, {5000, 0, 0}, {0, 0, 7000}),
        stats);
    EXPECT_NEAR(wide.rgb.x, 0.5, 1e-3);
    EXPECT_NEAR(wide.rgb.z, 0.5, 1e-3);
    EXPECT_NEAR(wide.transmit, 0.25, 1e-3);
    EXPECT_EQ(stats.lookups, 4u);
    EXPECT_EQ(stats.filteredLookups, 1u);
    EXPECT_DOUBLE_EQ(stats.footprintSum, 7000.0);  // box full width of the larger axis

    TextureStats other;
    other.lookups = 3;
    other.filteredLookups = 2;
    other.footprintSum = 1.5;
    stats.Merge(other);
    EXPECT_EQ(stats.lookups, 7u);
    EXPECT_EQ(stats.filteredLookups, 3u);
    EXPECT_DOUBLE_EQ(stats.footprintSum, 7001.5);
    EXPECT_NE(stats.ToString().find("lookups 7"), std::string::npos);
}

TEST_F(TextureEvaluatorTest, DistanceFootprintLiesInTheTangentPlane) {
    support::Diagnostics diags(sources);
    auto evaluator = TextureEvaluator::Create(SceneWith({}), diags, options);
    ASSERT_NE(evaluator, nullptr);
    scene::Pigment checker = Checker(Rgb(1, 1, 1), Rgb(0, 0, 0));
    TextureStats stats;
    // A plane y = 0 seen at a cell centre: a footprint 0.5 wide in the plane stays inside
    // the cell. A cube of the same size would reach the boundary at y = -1e-10 below.
    TextureContext ctx = Context({0.5, 0.0, 0.5}, TextureFilter::Distance);
    ctx.distanceWidth = 0.5;
    ctx.n = {0, 3, 0};
    EXPECT_EQ(evaluator->Evaluate(checker, ctx, stats), checker.checker[0]);
    EXPECT_EQ(stats.filteredLookups, 1u);
    ctx.n = {0, 0, 0};
    scene::Colour cube = evaluator->Evaluate(checker, ctx, stats);
    EXPECT_GT(cube.rgb.x, 0.4);
    EXPECT_LT(cube.rgb.x, 0.6);
    // Distance with no width is a point sample.
    ctx.distanceWidth = 0.0;
    EXPECT_EQ(evaluator->Evaluate(checker, ctx, stats), checker.checker[0]);
}

TEST_F(TextureEvaluatorTest, FromWorldMapsIntoPigmentSpace) {
    scene::Transform worldFromPigment =
        scene::Transform::Translate({10, 0, 0}) * scene::Transform::Scale({2, 1, 1});
    TextureContext c = TextureContext::FromWorld(worldFromPigment, {12, 3, 4}, {2, 0, 0}, {0, 0, 1},
                                                 {1, 1, 0}, TextureFilter::Differentials, 0.0);
    EXPECT_NEAR(glm::length(c.p - glm::dvec3(1, 3, 4)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(c.dpdx - glm::dvec3(1, 0, 0)), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(c.dpdy - glm::dvec3(0, 0, 1)), 0.0, 1e-12);
    // Normals by the inverse transpose: still perpendicular to mapped tangents.
    glm::dvec3 tangentWorld(1, -1, 0);  // perpendicular to n = (1, 1, 0)
    glm::dvec3 tangentPigment = glm::dvec3(0.5, -1, 0);
    EXPECT_NEAR(glm::dot(c.n, tangentPigment), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(glm::dvec3(1, 1, 0), tangentWorld), 0.0, 1e-12);

    // The matrix overload agrees.
    TextureContext m =
        TextureContext::FromWorld(worldFromPigment.Inverse(), {12, 3, 4}, {2, 0, 0}, {0, 0, 1},
                                  {1, 1, 0}, TextureFilter::Differentials, 0.0);
    EXPECT_NEAR(glm::length(m.p - c.p), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(m.dpdx - c.dpdx), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(m.n - c.n), 0.0, 1e-12);

    // Distance: a world-isotropic footprint in the tangent plane, stretched by the scale.
    TextureContext d = TextureContext::FromWorld(worldFromPigment, {12, 0, 4}, {}, {}, {0, 1, 0},
                                                 TextureFilter::Distance, 1.0);
    EXPECT_EQ(d.dpdx.y, 0.0);
    EXPECT_EQ(d.dpdy.y, 0.0);
    double a = glm::length(d.dpdx), b = glm::length(d.dpdy);
    EXPECT_NEAR(std::min(a, b), 0.5, 1e-12);
    EXPECT_NEAR(std::max(a, b), 1.0, 1e-12);
    // Bad inputs are dropped, not propagated.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    TextureContext bad =
        TextureContext::FromWorld(worldFromPigment, {1, 2, 3}, {nan, 1, 0}, {inf, -inf, 1e300},
                                  {nan, 0, 0}, TextureFilter::Differentials, nan);
    for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(std::isfinite(bad.dpdx[i]));
        EXPECT_TRUE(std::isfinite(bad.dpdy[i]));
        EXPECT_LE(std::abs(bad.dpdy[i]), kMaxDerivative);
        EXPECT_TRUE(std::isfinite(bad.n[i]));
    }
    EXPECT_NE(bad.ToString().find("differentials"), std::string::npos);
}

TEST_F(TextureEvaluatorTest, WhichPigmentsNeedDifferentials) {
    scene::Pigment solid;
    scene::Pigment checker = Checker(Rgb(1, 1, 1), Rgb(0, 0, 0));
    EXPECT_FALSE(NeedsDifferentials(solid, TextureFilter::Differentials));
    EXPECT_TRUE(NeedsDifferentials(checker, TextureFilter::Differentials));
    EXPECT_TRUE(NeedsDifferentials(checker, TextureFilter::Default));
    EXPECT_FALSE(NeedsDifferentials(checker, TextureFilter::None));
    EXPECT_FALSE(NeedsDifferentials(checker, TextureFilter::Distance));
    EXPECT_TRUE(NeedsDistanceWidth(checker, TextureFilter::Distance));
    EXPECT_FALSE(NeedsDistanceWidth(solid, TextureFilter::Distance));
    // Procedural patterns are point-sampled: no ray differentials are carried for them.
    scene::Pigment marble;
    marble.kind = scene::PigmentKind::Pattern;
    EXPECT_FALSE(NeedsDifferentials(marble, TextureFilter::Differentials));
    EXPECT_FALSE(NeedsDistanceWidth(marble, TextureFilter::Distance));
    EXPECT_EQ(EffectiveTextureFilter(TextureFilter::None, TextureFilter::Distance),
              TextureFilter::None);
    EXPECT_EQ(EffectiveTextureFilter(TextureFilter::Default, TextureFilter::Distance),
              TextureFilter::Distance);
    EXPECT_EQ(EffectiveTextureFilter(TextureFilter::Default, TextureFilter::Default),
              TextureFilter::Differentials);
}

TEST_F(TextureEvaluatorTest, ImageMapsThroughTheEvaluator) {
    auto bytes = WriteRandomPng(dir / "img.png", 32, 16, 21);
    auto texel = [&](int col, int row) {
        glm::dvec3 v;
        for (int c = 0; c < 3; ++c) v[c] = SrgbToLinear(bytes[(row * 32 + col) * 3 + c] / 255.0);
        return v;
    };
    auto planar = Map("img.png", (dir / "img.png").string());
    planar->filterAll = 0.25;
    planar->transmitAll = 0.125;
    auto once = Map("img.png", (dir / "img.png").string());
    once->once = true;
    auto sphere = Map("img.png", (dir / "img.png").string());
    sphere->mapType = 1;
    support::Diagnostics diags(sources);
    auto evaluator = TextureEvaluator::Create(
        SceneWith({ImagePigment(planar), ImagePigment(once), ImagePigment(sphere)}), diags,
        options);
    ASSERT_NE(evaluator, nullptr) << diags.ErrorCount();
    EXPECT_EQ(evaluator->ImageCount(), 1u);  // three image_maps, one file
    TextureStats stats;
    scene::Colour c = evaluator->Evaluate(
        ImagePigment(planar), Context({2.0 + 3.5 / 32, -1.0 + 12.5 / 16, 7}, TextureFilter::None),
        stats);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.rgb[k], texel(3, 3)[k], 1e-6);
    EXPECT_DOUBLE_EQ(c.filter, 0.25);
    EXPECT_DOUBLE_EQ(c.transmit, 0.125);
    EXPECT_EQ(stats.lookups, 1u);
    // Off a `once` image: POV-Ray's clear.
    scene::Colour off =
        evaluator->Evaluate(ImagePigment(once), Context({1.5, 0.5, 0}, TextureFilter::None), stats);
    EXPECT_EQ(off.rgb, glm::dvec3(1.0));
    EXPECT_EQ(off.transmit, 1.0);
    // Spherical: +x on the equator is u = 0, v = 0.5: column 0, the row below the middle.
    scene::Colour eq = evaluator->Evaluate(ImagePigment(sphere),
                                           Context({3, 0.01, 0.001}, TextureFilter::None), stats);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(eq.rgb[k], texel(0, 7)[k], 1e-6);
    // Filtered lookups are counted with their width in texels.
    TextureStats filtered;
    evaluator->Evaluate(
        ImagePigment(planar),
        Context({0.5, 0.5, 0}, TextureFilter::Differentials, {4.0 / 32, 0, 0}, {0, 1.0 / 16, 0}),
        filtered);
    EXPECT_EQ(filtered.filteredLookups, 1u);
    EXPECT_NEAR(filtered.footprintSum, 4.0, 1e-6);
    // An image_map the evaluator was not built with: clear, not a crash.
    scene::Colour stranger = evaluator->Evaluate(ImagePigment(Map("x.png", "/x.png")),
                                                 Context({0, 0, 0}, TextureFilter::None), stats);
    EXPECT_EQ(stranger.transmit, 1.0);
}

TEST_F(TextureEvaluatorTest, DegenerateContextsGiveFiniteColours) {
    WriteRandomPng(dir / "d.png", 8, 8, 22);
    std::vector<scene::Pigment> pigments = {Checker(Rgb(1, 0, 0), Rgb(0, 1, 0))};
    for (int mapType : {0, 1, 2, 5}) {
        for (bool once : {false, true}) {
            auto map = Map("d.png", (dir / "d.png").string());
            map->mapType = mapType;
            map->once = once;
            map->interpolate = mapType == 1 ? 2 : 0;
            pigments.push_back(ImagePigment(map));
        }
    }
    support::Diagnostics diags(sources);
    auto evaluator = TextureEvaluator::Create(SceneWith(pigments), diags, options);
    ASSERT_NE(evaluator, nullptr);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<glm::dvec3> points = {{0, 0, 0},   {0, 1, 0},          {1, 0, 0},      {nan, 0, 0},
                                      {inf, 1, 2}, {1e300, -1e300, 1}, {0.3, 0.4, 0.5}};
    std::vector<glm::dvec3> derivs = {{0, 0, 0},     {nan, nan, nan}, {inf, 0, 0},
                                      {1e300, 1, 0}, {1e-300, 0, 0},  {0.01, 0.02, 0.03}};
    TextureStats stats;
    for (const auto& pigment : pigments) {
        for (TextureFilter f : {TextureFilter::None, TextureFilter::Distance,
                                TextureFilter::Differentials, TextureFilter::Default}) {
            for (const auto& p : points) {
                for (const auto& d : derivs) {
                    TextureContext ctx = Context(p, f, d, d);
                    ctx.n = d;
                    ctx.distanceWidth = d.x;
                    scene::Colour c = evaluator->Evaluate(pigment, ctx, stats);
                    EXPECT_TRUE(Finite(c)) << ctx.ToString();
                }
            }
        }
    }
    EXPECT_TRUE(std::isfinite(stats.footprintSum));
}

/// Mean of point lookups over the pixel parallelogram p + a*dpdx + b*dpdy, |a|,|b| < 1/2: what
/// dense supersampling of a point-sampled texture converges to.
scene::Colour Supersampled(const TextureEvaluator& evaluator, const scene::Pigment& pigment,
                           const glm::dvec3& p, const glm::dvec3& dpdx, const glm::dvec3& dpdy,
                           int n) {
    scene::Colour sum;
    TextureStats stats;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            double a = (i + 0.5) / n - 0.5, b = (j + 0.5) / n - 0.5;
            scene::Colour c = evaluator.Evaluate(
                pigment, Context(p + a * dpdx + b * dpdy, TextureFilter::None), stats);
            sum.rgb += c.rgb;
        }
    }
    sum.rgb /= double(n * n);
    return sum;
}

glm::dvec3 RandomUnit(std::mt19937_64& rng, bool planar) {
    std::normal_distribution<double> g;
    glm::dvec3 v(g(rng), g(rng), planar ? 0.0 : g(rng));
    return glm::normalize(v);
}

TEST_F(TextureEvaluatorTest, FilteredCheckerApproachesTheSupersampledFootprint) {
    support::Diagnostics diags(sources);
    auto evaluator = TextureEvaluator::Create(SceneWith({}), diags, options);
    ASSERT_NE(evaluator, nullptr);
    scene::Pigment checker = Checker(Rgb(1, 1, 1), Rgb(0, 0, 0));
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> coord(-5.0, 5.0), logLen(std::log(0.05), std::log(3.0));
    const int n = 64;
    TextureStats stats;
    // Axis-aligned pixels: the box filter is exactly the pixel, so only the supersampling
    // grid's own error remains (1/n per cell boundary crossed, per axis).
    for (int trial = 0; trial < 40; ++trial) {
        glm::dvec3 p(coord(rng), coord(rng), coord(rng));
        double wx = std::exp(logLen(rng)), wy = std::exp(logLen(rng));
        glm::dvec3 dpdx(wx, 0, 0), dpdy(0, wy, 0);
        double ref = Supersampled(*evaluator, checker, p, dpdx, dpdy, n).rgb.x;
        double filtered =
            evaluator
                ->Evaluate(checker, Context(p, TextureFilter::Differentials, dpdx, dpdy), stats)
                .rgb.x;
        double tolerance = (std::ceil(wx) + std::ceil(wy) + 2.0) / n;
        EXPECT_NEAR(filtered, ref, tolerance) << "wx " << wx << " wy " << wy;
    }
    // Any orientation: the separable box only approximates a rotated pixel, but it must be
    // far closer to the supersampled answer than a point sample is.
    double filteredError = 0.0, pointError = 0.0;
    for (int trial = 0; trial < 150; ++trial) {
        glm::dvec3 p(coord(rng), coord(rng), coord(rng));
        glm::dvec3 dpdx = std::exp(logLen(rng)) * RandomUnit(rng, false);
        glm::dvec3 dpdy = std::exp(logLen(rng)) * RandomUnit(rng, false);
        double ref = Supersampled(*evaluator, checker, p, dpdx, dpdy, n).rgb.x;
        filteredError += std::abs(
            evaluator
                ->Evaluate(checker, Context(p, TextureFilter::Differentials, dpdx, dpdy), stats)
                .rgb.x -
            ref);
        pointError += std::abs(
            evaluator->Evaluate(checker, Context(p, TextureFilter::None), stats).rgb.x - ref);
    }
    EXPECT_LT(filteredError, 0.3 * pointError)
        << "mean error filtered " << filteredError / 150 << ", point " << pointError / 150;
}

TEST_F(TextureEvaluatorTest, FilteredImageApproachesTheSupersampledFootprint) {
    WriteRandomPng(dir / "ss.png", 64, 64, 41);
    auto nearest = Map("ss.png", (dir / "ss.png").string());
    auto bilinear = Map("ss.png", (dir / "ss.png").string());
    bilinear->interpolate = 2;
    support::Diagnostics diags(sources);
    auto evaluator = TextureEvaluator::Create(
        SceneWith({ImagePigment(nearest), ImagePigment(bilinear)}), diags, options);
    ASSERT_NE(evaluator, nullptr);
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> coord(-3.0, 3.0);
    // Footprints from a third of a texel (magnified) to 20 texels (minified), any orientation.
    std::uniform_real_distribution<double> logTexels(std::log(0.3), std::log(20.0));
    const int n = 40;
    TextureStats stats;
    for (const auto& map : {nearest, bilinear}) {
        scene::Pigment pigment = ImagePigment(map);
        double filteredError = 0.0, pointError = 0.0;
        for (int trial = 0; trial < 120; ++trial) {
            glm::dvec3 p(coord(rng), coord(rng), 0.0);
            glm::dvec3 dpdx = std::exp(logTexels(rng)) / 64.0 * RandomUnit(rng, true);
            glm::dvec3 dpdy = std::exp(logTexels(rng)) / 64.0 * RandomUnit(rng, true);
            glm::dvec3 ref = Supersampled(*evaluator, pigment, p, dpdx, dpdy, n).rgb;
            glm::dvec3 filtered =
                evaluator
                    ->Evaluate(pigment, Context(p, TextureFilter::Differentials, dpdx, dpdy), stats)
                    .rgb;
            glm::dvec3 point =
                evaluator->Evaluate(pigment, Context(p, TextureFilter::None), stats).rgb;
            filteredError += glm::length(filtered - ref);
            pointError += glm::length(point - ref);
        }
        EXPECT_LT(filteredError, 0.5 * pointError)
            << "interpolate " << map->interpolate << ": mean error filtered " << filteredError / 120
            << ", point " << pointError / 120;
    }
}

// ------------------------------------------------------------------ POV-Ray 3.7 as reference

bool HavePovray() { return std::system("command -v povray > /dev/null 2>&1") == 0; }

/// Renders `scene` with POV-Ray to a linear EXR (+FE) and reads it back.
std::vector<float> RenderWithPovray(const fs::path& dir, const std::string& scene, int size) {
    fs::path pov = dir / "reference.pov", exr = dir / "reference.exr";
    std::ofstream(pov.string()) << scene;
    std::string cmd = "cd '" + dir.string() + "' && povray +I'" + pov.string() + "' +O'" +
                      exr.string() + "' +FE +W" + std::to_string(size) + " +H" +
                      std::to_string(size) + " -D -V -A > povray.log 2>&1";
    if (std::system(cmd.c_str()) != 0) return {};
    auto in = OIIO::ImageInput::open(exr.string());
    if (!in) return {};
    std::vector<float> pixels(static_cast<std::size_t>(size) * size * 3);
    in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pixels.data());
    return pixels;
}

TEST_F(TextureEvaluatorTest, PointSampledPatternsMatchPovRay) {
    if (!HavePovray()) GTEST_FAIL() << "povray (the reference renderer) is not installed (scripts/install-deps)";
    WriteRandomPng(dir / "card.png", 16, 12, 23);
    std::string png = (dir / "card.png").string();
    auto imageMap = [&](int mapType, int interpolate) {
        auto map = Map("card.png", png);
        map->mapType = mapType;
        map->interpolate = interpolate;
        return map;
    };
    enum class Surface { Plane, Sphere, Cylinder };
    struct Case {
        std::string name;
        scene::Pigment pigment;
        std::string povPigment;
        Surface surface;
        glm::dvec2 centre;  ///< of the orthographic view, looking along +z
        double extent;      ///< its width and height
    };
    auto imageCase = [&](std::string name, int mapType, int interpolate, Surface surface,
                         glm::dvec2 centre, double extent) {
        std::string pov = "image_map { png \"" + png + "\" map_type " + std::to_string(mapType) +
                          (interpolate ? " interpolate " + std::to_string(interpolate) : "") + " }";
        return Case{name,  ImagePigment(imageMap(mapType, interpolate)), pov, surface, centre,
                    extent};
    };
    const int n = 96;
    std::vector<Case> cases = {
        imageCase("planar", 0, 0, Surface::Plane, {0.5, 0.5}, 1.0),
        imageCase("planar bilinear", 0, 2, Surface::Plane, {0.5, 0.5}, 1.0),
        imageCase("planar repeated", 0, 0, Surface::Plane, {0.0, 0.0}, 3.0),
        imageCase("spherical", 1, 0, Surface::Sphere, {0.0, 0.0}, 2.0),
        imageCase("cylindrical", 2, 0, Surface::Cylinder, {0.0, 0.0}, 2.0),
        // POV-Ray's offset: the cell boundary near x = 1 is at 1 - 1e-10, 19 pixels left of
        // x = 1 at this zoom; a checker without the offset (or with 0.001) fails there.
        {"checker at a boundary",
         Checker(Rgb(1, 1, 1), Rgb(0.1, 0.2, 0.3)),
         "checker colour rgb 1 colour rgb <0.1, 0.2, 0.3>",
         Surface::Plane,
         {1.0 - 1e-10, 0.5},
         5e-10},
        {"checker",
         Checker(Rgb(1, 1, 1), Rgb(0.1, 0.2, 0.3)),
         "checker colour rgb 1 colour rgb <0.1, 0.2, 0.3> scale 0.25",
         Surface::Plane,
         {0.3, -0.2},
         3.0},
    };
    cases.back().pigment.textureFromPigment = scene::Transform::Scale(glm::dvec3(0.25));
    const char* objects[] = {"plane { z, 0", "sphere { 0, 1", "cylinder { -y, y, 1"};
    for (const Case& c : cases) {
        support::Diagnostics diags(sources);
        auto evaluator = TextureEvaluator::Create(SceneWith({c.pigment}), diags, options);
        ASSERT_NE(evaluator, nullptr);
        std::ostringstream camera;
        camera.precision(17);
        camera << "location <" << c.centre.x << ", " << c.centre.y << ", -3> right " << c.extent
               << "*x up " << c.extent << "*y";
        std::string scene =
            "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
            "camera { orthographic " +
            camera.str() + " }\n" + objects[static_cast<int>(c.surface)] + " pigment { " +
            c.povPigment + " } finish { ambient 1 diffuse 0 } }\n";
        std::vector<float> ref = RenderWithPovray(dir, scene, n);
        ASSERT_FALSE(ref.empty()) << c.name << ": povray failed, see " << dir / "povray.log";
        int compared = 0, matched = 0;
        TextureStats stats;
        for (int j = 0; j < n; ++j) {
            for (int i = 0; i < n; ++i) {
                double x = c.centre.x + c.extent * ((i + 0.5) / n - 0.5);
                double y = c.centre.y + c.extent * (0.5 - (j + 0.5) / n);
                glm::dvec3 p(x, y, 0.0);
                if (c.surface == Surface::Sphere) {
                    if (x * x + y * y > 0.9) continue;
                    p.z = -std::sqrt(1.0 - x * x - y * y);
                } else if (c.surface == Surface::Cylinder) {
                    if (x * x > 0.9 || std::abs(y) > 0.95) continue;
                    p.z = -std::sqrt(1.0 - x * x);
                }
                // Pigment space: undo the pigment's own transform.
                TextureContext ctx = TextureContext::FromWorld(c.pigment.textureFromPigment, p, {},
                                                               {}, {}, TextureFilter::None, 0.0);
                scene::Colour ours = evaluator->Evaluate(c.pigment, ctx, stats);
                const float* theirs = &ref[(static_cast<std::size_t>(j) * n + i) * 3];
                bool same = true;
                for (int k = 0; k < 3; ++k) {
                    // EXR half floats: 11 significant bits.
                    if (std::abs(ours.rgb[k] - theirs[k]) > 1.5e-3 * ours.rgb[k] + 2e-4)
                        same = false;
                }
                ++compared;
                matched += same;
            }
        }
        ASSERT_GT(compared, n * n / 3) << c.name;
        // On curved surfaces POV-Ray's hit points differ from ours in the last bits, which
        // can only matter within a hair of a texel boundary.
        EXPECT_GE(double(matched) / compared, c.surface == Surface::Plane ? 1.0 : 0.999)
            << c.name << ": " << matched << " of " << compared << " pixels match";
    }
}

}  // namespace
}  // namespace snell::render
