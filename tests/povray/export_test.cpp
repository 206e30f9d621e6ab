// Tests of the POV-Ray writer: number and matrix formatting, structure, determinism,
// extension warnings, and POV-Ray itself rendering exported cameras and transforms the way
// the scene data defines them.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "app/pov_export.h"
#include "povray_runner.h"

namespace snell::app {
namespace {

namespace fs = std::filesystem;

std::size_t Count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(PovExportNumbers, ShortestTextReadsBackExactly) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-30, 30);
    for (int i = 0; i < 20000; ++i) {
        double v = std::ldexp(mantissa(rng), exponent(rng));
        std::string s = FormatPovNumber(v);
        EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    }
    EXPECT_EQ(FormatPovNumber(0.1), "0.1");
    EXPECT_EQ(FormatPovNumber(-3), "-3");
    EXPECT_EQ(FormatPovNumber(-0.0), "0");
    EXPECT_EQ(FormatPovNumber(1.0 / 3.0), "0.3333333333333333");
}

TEST(PovExportNumbers, MatrixIsRowsOfImagesOfTheAxesThenTranslation) {
    EXPECT_EQ(FormatPovMatrix(scene::Transform::Translate({1, 2, 3})),
              "matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 2, 3>");
    // A shear x' = x + 2y: the image of the y axis is <2, 1, 0>, POV-Ray's second triple.
    glm::dmat4 shear(1.0);
    shear[1][0] = 2.0;
    EXPECT_EQ(FormatPovMatrix(scene::Transform(shear)),
              "matrix <1, 0, 0, 2, 1, 0, 0, 0, 1, 0, 0, 0>");
    EXPECT_EQ(FormatPovMatrix({}), "matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0>");
}

std::shared_ptr<const scene::Texture> SolidTexture(glm::dvec3 rgb) {
    auto t = std::make_shared<scene::Texture>();
    t->pigment.colour.rgb = rgb;
    return t;
}

scene::Scene SmallScene() {
    scene::Scene s;
    s.hasCamera = true;
    s.camera.location = {0, 1, -5};
    s.lights.push_back({{5, 5, -5}, {1, 1, 1}, false, {}});
    s.lights.push_back({{-5, 5, -5}, {0.5, 0.5, 0.5}, true, {}});
    s.background.rgb = {0.1, 0.2, 0.3};
    auto shared = SolidTexture({1, 0, 0});
    scene::Object a;
    a.shape = scene::Sphere{{0, 0, 0}, 1};
    a.texture = shared;
    scene::Object b;
    b.shape = scene::Box{{-1, -1, -1}, {1, 1, 1}};
    b.texture = shared;
    b.parentFromObject = scene::Transform::Translate({2, 0, 0});
    b.objectFromTexture = scene::Transform::Translate({-2, 0, 0});
    scene::Object hole;
    hole.shape = scene::Cylinder{{0, -2, 0}, {0, 2, 0}, 0.5, false};
    scene::Object diff;
    diff.shape = scene::Csg{scene::CsgOp::Difference, {b, hole}};
    auto glass = std::make_shared<scene::Texture>();
    glass->pigment.colour = {{1, 1, 1}, 0.9, 0.0};
    glass->finish.reflection.min = glm::dvec3(0.0);
    glass->finish.reflection.max = glm::dvec3(1.0);
    glass->finish.reflection.fresnel = true;
    auto interior = std::make_shared<scene::Interior>();
    interior->ior = 1.5;
    scene::Object lens;
    lens.shape = scene::Torus{2, 0.25, true};
    lens.texture = glass;
    lens.interior = interior;
    lens.inverse = true;
    lens.noShadow = true;
    lens.hollow = true;
    scene::Object plane;
    plane.shape = scene::Plane{{0, 2, 0}, -2};  // y = -1
    s.objects = {a, diff, lens, plane};
    return s;
}

TEST(PovExport, WritesEveryPartOnceAndDeterministically) {
    scene::Scene s = SmallScene();
    PovExport first = ExportPov(s);
    PovExport second = ExportPov(s);
    EXPECT_EQ(first.text, second.text);
    EXPECT_TRUE(first.warnings.empty());
    const std::string& t = first.text;
    EXPECT_EQ(t.rfind("#version 3.7;"), t.find("#version 3.7;"));
    EXPECT_NE(t.find("#version 3.7;"), std::string::npos);
    EXPECT_EQ(Count(t, "light_source"), 2u);
    EXPECT_EQ(Count(t, "shadowless"), 1u);
    EXPECT_NE(t.find("background { rgb <0.1, 0.2, 0.3> }"), std::string::npos);
    // The red texture is used twice: declared once, referenced twice.
    EXPECT_EQ(Count(t, "#declare SnellTexture1 = texture"), 1u);
    EXPECT_EQ(Count(t, "texture { SnellTexture1"), 2u);
    EXPECT_EQ(Count(t, "SnellTexture2"), 0u);
    // The box's texture placement follows the reference.
    EXPECT_NE(t.find("texture { SnellTexture1 matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, -2, 0, 0> }"),
              std::string::npos);
    EXPECT_NE(t.find("difference {"), std::string::npos);
    EXPECT_NE(t.find("torus { 2, 0.25 sturm"), std::string::npos);
    EXPECT_NE(t.find("reflection { rgb <0, 0, 0>, rgb <1, 1, 1> fresnel on }"),
              std::string::npos);
    EXPECT_NE(t.find("interior { ior 1.5 }"), std::string::npos);
    EXPECT_NE(t.find("inverse no_shadow hollow"), std::string::npos);
    EXPECT_NE(t.find("rgbft <1, 1, 1, 0.9, 0>"), std::string::npos);
    // Non-unit plane normals are normalised with the distance: still y = -1.
    EXPECT_NE(t.find("plane { <0, 1, 0>, -1 }"), std::string::npos);
    EXPECT_NE(t.find("location <0, 1, -5>"), std::string::npos);
    EXPECT_NE(t.find("right <1.33, 0, 0>"), std::string::npos);
}

TEST(PovExport, ExtensionsWithoutPovRayFormWarnOncePerKind) {
    scene::Scene s = SmallScene();
    s.globals.rayOffset = scene::RayOffsetMode::Fixed;
    s.globals.rayOffsetEpsilon = 1e-3;
    s.globals.textureFilter = scene::TextureFilter::Differentials;
    auto schlick = std::make_shared<scene::Texture>();
    schlick->finish.reflection.fresnel = true;
    schlick->finish.reflection.max = glm::dvec3(1.0);
    schlick->finish.fresnelMode = scene::FresnelMode::Schlick;
    for (int i = 0; i < 3; ++i) {
        scene::Object o;
        o.shape = scene::Sphere{{i * 3.0, 0, 0}, 1};
        o.texture = schlick;
        s.objects.push_back(o);
    }
    PovExport e = ExportPov(s);
    ASSERT_EQ(e.warnings.size(), 3u);
    EXPECT_NE(e.warnings[0].find("ray_offset"), std::string::npos);
    EXPECT_NE(e.warnings[1].find("texture_filter"), std::string::npos);
    EXPECT_NE(e.warnings[2].find("schlick"), std::string::npos);
    // POV-Ray's form of what can be kept: the exact fresnel.
    EXPECT_NE(e.text.find("fresnel on"), std::string::npos);
    std::istringstream lines(e.text);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("//", 0) == 0) continue;
        EXPECT_EQ(line.find("ray_offset"), std::string::npos) << line;
    }
}

TEST(PovExport, LargeSceneIsCompact) {
    scene::Scene s;
    auto shared = SolidTexture({0.8, 0.8, 0.8});
    scene::Object u;
    scene::Csg csg;
    for (int i = 0; i < 100000; ++i) {
        scene::Object o;
        o.shape = scene::Sphere{{i * 0.5, std::sin(i), std::cos(i)}, 0.1};
        csg.children.push_back(std::move(o));
    }
    u.shape = std::move(csg);
    u.texture = shared;
    s.objects.push_back(std::move(u));
    PovExport e = ExportPov(s);
    EXPECT_EQ(Count(e.text, "sphere {"), 100000u);
    EXPECT_LT(e.text.size(), 100000u * 80);
}

// ------------------------------------------------------------------- rendered by POV-Ray

/// A scene of tiny self-lit white spheres, one at each of `pixels` (fractional pixel
/// coordinates) seen through `camera` at depth `t`, optionally placed by `transformed` matrices.
struct DotScene {
    scene::Scene scene;
    std::vector<std::pair<int, int>> expected;
};

/// Where the scene camera's ray through image point (u, v) is at parameter t (scene.h).
glm::dvec3 PointOnRay(const scene::Camera& c, double u, double v, double t) {
    return c.location + t * (c.direction + (u - 0.5) * c.right + (0.5 - v) * c.up);
}

DotScene MakeDots(const scene::Camera& camera, int w, int h, bool viaMatrices) {
    DotScene d;
    d.scene.hasCamera = true;
    d.scene.camera = camera;
    auto glow = std::make_shared<scene::Texture>();
    glow->pigment.colour.rgb = glm::dvec3(1.0);
    glow->finish.ambient = glm::dvec3(1.0);
    glow->finish.diffuse = 0.0;
    // Sphere centres a quarter pixel past a pixel corner: whether POV-Ray samples pixel
    // centres or corners, the sample nearest to the centre is 0.35 px away, the next 0.75 px.
    const int targets[][2] = {{5, 4}, {w - 7, 6}, {w / 2, h / 2}, {9, h - 5}, {w - 4, h - 9}};
    const double depths[] = {3.0, 7.5, 12.0, 4.5, 20.0};
    std::mt19937 rng(7);
    for (int i = 0; i < 5; ++i) {
        double u = (targets[i][0] + 0.25) / w, v = (targets[i][1] + 0.25) / h;
        double t = depths[i];
        glm::dvec3 p = PointOnRay(camera, u, v, t);
        // At depth t a pixel spans t |right| / w in world units: this radius projects to at
        // least 0.38 px (more off-axis, never reaching a neighbour's sample 0.75 px away).
        double radius = 0.38 * t * glm::length(camera.right) / w;
        scene::Object o;
        o.texture = glow;
        if (viaMatrices) {
            // A rotation, a uniform scale and a translation; the local centre is chosen so the
            // world centre lands on p only if POV-Ray reads our 12 values as we mean them.
            std::uniform_real_distribution<double> angle(-180, 180);
            double s = 0.5 + i * 0.4;
            glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(i - 2.0, 1.5, -0.5 * i));
            m = glm::rotate(m, glm::radians(angle(rng)), glm::normalize(glm::dvec3(1, 2, 3 - i)));
            m = glm::scale(m, glm::dvec3(s));
            scene::Transform tr(m);
            o.parentFromObject = tr;
            o.shape = scene::Sphere{tr.Inverted().ApplyPoint(p), radius / s};
        } else {
            o.shape = scene::Sphere{p, radius};
        }
        d.scene.objects.push_back(o);
        d.expected.emplace_back(targets[i][0], targets[i][1]);
    }
    return d;
}

void ExpectDotsWhereSceneCameraPutsThem(const DotScene& d, int w, int h, const std::string& name) {
    std::string povray = PovrayExecutable();
    ASSERT_FALSE(povray.empty()) << "POV-Ray 3.7 not found: run scripts/install-deps";
    fs::path dir = TestOutputDir("export_" + name);
    std::string pov = (dir / "scene.pov").string();
    std::ofstream(pov) << ExportPov(d.scene).text;
    std::string ppm = (dir / "povray.ppm").string();
    std::string log;
    ASSERT_TRUE(RunPovray(povray, pov, ppm, w, h, &log)) << log;
    std::vector<unsigned char> rgb;
    ASSERT_TRUE(ReadPpm(ppm, w, h, rgb)) << ppm;
    auto red = [&](int x, int y) { return rgb[(static_cast<std::size_t>(y) * w + x) * 3]; };
    int bright = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (red(x, y) > 128) ++bright;
    EXPECT_EQ(bright, static_cast<int>(d.expected.size())) << "in " << pov;
    for (auto [x, y] : d.expected)
        EXPECT_GT(red(x, y), 128) << "no dot at pixel (" << x << ", " << y << ") in " << ppm;
}

scene::Camera Basis(glm::dvec3 location, glm::dmat3 rotation, double dirLen, double rightLen,
                    double upLen, bool rightHanded) {
    scene::Camera c;
    c.location = location;
    c.right = rotation * glm::dvec3(rightHanded ? -rightLen : rightLen, 0, 0);
    c.up = rotation * glm::dvec3(0, upLen, 0);
    c.direction = rotation * glm::dvec3(0, 0, dirLen);
    return c;
}

glm::dmat3 Rotation(double degrees, glm::dvec3 axis) {
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
}

TEST(PovExportInPovray, DefaultCameraMapsImagePointsAsSceneDataSays) {
    const int w = 64, h = 48;
    scene::Camera c = Basis({0, 0, -5}, glm::dmat3(1.0), 1.0, 4.0 / 3.0, 1.0, false);
    ExpectDotsWhereSceneCameraPutsThem(MakeDots(c, w, h, false), w, h, "default_camera");
}

TEST(PovExportInPovray, RightHandedCameraKeepsItsMirroredBasis) {
    const int w = 64, h = 48;
    scene::Camera c = Basis({1, 2, -5}, Rotation(20, {0, 1, 0}), 1.5, 4.0 / 3.0, 1.0, true);
    ExpectDotsWhereSceneCameraPutsThem(MakeDots(c, w, h, false), w, h, "right_handed_camera");
}

TEST(PovExportInPovray, ObliqueCameraWithLongVectors) {
    const int w = 60, h = 60;
    glm::dmat3 r = Rotation(-65, {1, 0.3, 0}) * Rotation(130, {0, 1, 0});
    scene::Camera c = Basis({100, -20, 30}, r, 2.5, 3.0, 3.0, false);
    ExpectDotsWhereSceneCameraPutsThem(MakeDots(c, w, h, false), w, h, "oblique_camera");
}

TEST(PovExportInPovray, ObjectMatricesPlaceShapesAsSceneDataSays) {
    const int w = 64, h = 48;
    scene::Camera c = Basis({0, 1, -6}, Rotation(10, {1, 0, 0}), 1.2, 4.0 / 3.0, 1.0, false);
    ExpectDotsWhereSceneCameraPutsThem(MakeDots(c, w, h, true), w, h, "object_matrices");
}

}  // namespace
}  // namespace snell::app
