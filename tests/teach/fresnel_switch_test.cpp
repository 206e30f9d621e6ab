// The lecture's Fresnel switches: `fresnel s`, `fresnel p` (Brewster's angle) and
// `fresnel schlick_naive` (Schlick without the total-internal-reflection handling).

#include "render/shading.h"
#include "teach_test_util.h"

#include <cmath>

namespace snell::teach::testing {
namespace {

using render::FresnelReflectance;
using scene::FresnelMode;

TEST(FresnelSwitch, BrewsterAngleZeroesRpOnly) {
    for (double n : {1.33, 1.5, 2.42}) {
        double brewster = std::atan(n);
        double c = std::cos(brewster);
        EXPECT_NEAR(FresnelReflectance(FresnelMode::P, c, n), 0.0, 1e-15) << n;
        double rs = FresnelReflectance(FresnelMode::S, c, n);
        EXPECT_GT(rs, 0.05) << n;
        // Unpolarised light is the mean of the two: at Brewster's angle exactly Rs / 2.
        EXPECT_NEAR(FresnelReflectance(FresnelMode::Exact, c, n), 0.5 * rs, 1e-12) << n;
        // Rp has its one zero there: a little to either side it is positive.
        EXPECT_GT(FresnelReflectance(FresnelMode::P, std::cos(brewster - 0.05), n), 1e-5);
        EXPECT_GT(FresnelReflectance(FresnelMode::P, std::cos(brewster + 0.05), n), 1e-5);
        // From the inside the Brewster angle is atan(1/n).
        EXPECT_NEAR(FresnelReflectance(FresnelMode::P, std::cos(std::atan(1 / n)), 1 / n), 0.0,
                    1e-15);
    }
}

TEST(FresnelSwitch, SAndPAverageToExactEverywhere) {
    for (double eta : {1.5, 1 / 1.5, 2.42, 1.0001}) {
        for (double c = 0; c <= 1.0; c += 1.0 / 128) {
            double s = FresnelReflectance(FresnelMode::S, c, eta);
            double p = FresnelReflectance(FresnelMode::P, c, eta);
            EXPECT_NEAR(0.5 * (s + p), FresnelReflectance(FresnelMode::Exact, c, eta), 1e-12);
            EXPECT_GE(s, p - 1e-15) << "Rs >= Rp for dielectrics";
        }
    }
}

TEST(FresnelSwitch, NaiveSchlickMissesTotalInternalReflection) {
    const double eta = 1 / 1.5;  // inside glass, looking out
    double critical = std::asin(eta);
    // Just before the critical angle the exact R and careful Schlick climb towards 1; the
    // naive formula, fed the incident angle inside, stays near R0.
    double c = std::cos(critical - 0.01);
    EXPECT_GT(FresnelReflectance(FresnelMode::Exact, c, eta), 0.35);
    EXPECT_GT(FresnelReflectance(FresnelMode::Schlick, c, eta), 0.35);
    EXPECT_LT(FresnelReflectance(FresnelMode::SchlickNaive, c, eta), 0.1);
    // Past it: 1 for the careful forms, still small for the naive one.
    c = std::cos(critical + 0.05);
    EXPECT_EQ(FresnelReflectance(FresnelMode::Exact, c, eta), 1.0);
    EXPECT_EQ(FresnelReflectance(FresnelMode::Schlick, c, eta), 1.0);
    EXPECT_LT(FresnelReflectance(FresnelMode::SchlickNaive, c, eta), 0.15);
    // Entering glass the two Schlick forms are the same formula.
    for (double k = 0; k <= 1.0; k += 0.125)
        EXPECT_EQ(FresnelReflectance(FresnelMode::SchlickNaive, k, 1.5),
                  FresnelReflectance(FresnelMode::Schlick, k, 1.5));
}

/// A black dielectric floor (ior 1.5, nothing but Fresnel reflection) under a white sky. The
/// camera at height 1 looks at <0, 0, 1.5>: the centre ray meets the floor at Brewster's
/// angle atan(1.5).
std::string BrewsterFloor(const std::string& mode) {
    return "camera { location <0, 1, 0> look_at <0, 0, 1.5> angle 30 }\n"
           "background { rgb 1 }\n"
           "plane { y, 0 pigment { rgb 0 } finish { ambient 0 diffuse 0 reflection { 0, 1 "
           "fresnel " +
           mode + " } } interior { ior 1.5 } }\n";
}

TEST(FresnelSwitch, BrewsterFloorIsBlackInPLight) {
    const int w = 33, h = 33;
    render::RenderResult p = RenderText(BrewsterFloor("p"), w, h);
    render::RenderResult s = RenderText(BrewsterFloor("s"), w, h);
    render::RenderResult on = RenderText(BrewsterFloor("on"), w, h);
    ASSERT_EQ(p.image.pixels.size(), static_cast<std::size_t>(w * h));
    glm::vec3 cp = p.image.At(16, 16), cs = s.image.At(16, 16), con = on.image.At(16, 16);
    double c = std::cos(std::atan(1.5));
    EXPECT_NEAR(cp.x, 0.0, 1e-6);
    EXPECT_NEAR(cs.x, FresnelReflectance(FresnelMode::S, c, 1.5), 1e-6);
    EXPECT_NEAR(con.x, 0.5 * cs.x, 1e-6);
    // Away from Brewster's angle (the bottom row looks steeper down, the top row flatter) p
    // light is reflected again.
    EXPECT_GT(p.image.At(16, h - 1).x, 1e-4);
    EXPECT_GT(p.image.At(16, 0).x, 1e-4);
}

/// A Fresnel sphere in front of a checkered wall: `fresnel p` against `fresnel on` differs
/// on the sphere and nowhere else.
std::string FresnelSphere(const std::string& mode, bool mask) {
    std::string sphereTexture = mask ? "pigment { rgb 1 } finish { ambient 1 diffuse 0 }"
                                     : "pigment { rgb <0.1, 0, 0> } finish { reflection { 0, 1 "
                                       "fresnel " +
                                           mode + " } }";
    std::string wall = mask ? "pigment { rgb 0 } finish { ambient 0 diffuse 0 }"
                            : "pigment { checker rgb 1 rgb <0, 0, 1> }";
    return "camera { location <0, 0, -4> look_at 0 angle 40 }\n"
           "light_source { <-3, 4, -5> rgb 1 }\n"
           "background { rgb <0.5, 0.7, 1> }\n"
           "sphere { 0, 1 " +
           sphereTexture +
           " interior { ior 1.5 } }\n"
           "plane { z, 3 " +
           wall + " }\n";
}

TEST(FresnelSwitch, PPolarisedPictureDiffersOnTheFresnelSphereOnly) {
    const int w = 48, h = 36;
    render::RenderResult on = RenderText(FresnelSphere("on", false), w, h);
    render::RenderResult p = RenderText(FresnelSphere("p", false), w, h);
    render::RenderResult mask = RenderText(FresnelSphere("on", true), w, h);
    ASSERT_EQ(on.image.pixels.size(), p.image.pixels.size());
    int inside = 0, differing = 0;
    for (std::size_t i = 0; i < on.image.pixels.size(); ++i) {
        bool onSphere = mask.image.pixels[i].x > 0.5f;
        inside += onSphere;
        bool differs = on.image.pixels[i] != p.image.pixels[i];
        differing += differs;
        if (!onSphere) {
            EXPECT_FALSE(differs) << "pixel " << i << " is off the sphere";
        }
    }
    EXPECT_GT(inside, 200);
    // Nearly every sphere pixel reflects a little less p light (Rp <= R everywhere).
    EXPECT_GT(differing, inside * 9 / 10);
}

TEST(FresnelSwitch, ModesAreExtensions) {
    for (const char* mode : {"s", "p", "schlick_naive"}) {
        std::optional<scene::Scene> s = LoadText(FresnelSphere(mode, false));
        ASSERT_TRUE(s);
        const auto& ext = s->features.extensions;
        EXPECT_NE(std::find(ext.begin(), ext.end(), std::string("fresnel ") + mode), ext.end());
    }
}

}  // namespace
}  // namespace snell::teach::testing
