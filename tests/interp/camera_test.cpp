// The camera after POV-Ray 3.7's rules (Parse_Camera, language version >= 3.5). The same
// rules were cross-checked against povray 3.7 renders of marker spheres (sub-pixel agreement).
#include "interp_test_util.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>

namespace snell::interp::testing {
namespace {

void ExpectNear(const glm::dvec3& a, const glm::dvec3& b, const char* what) {
    EXPECT_NEAR(a.x, b.x, 1e-9) << what;
    EXPECT_NEAR(a.y, b.y, 1e-9) << what;
    EXPECT_NEAR(a.z, b.z, 1e-9) << what;
}

scene::Camera CameraOf(const std::string& body) {
    Eval e("camera { " + body + " }\n");
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_TRUE(e.scene && e.scene->hasCamera);
    return e.scene ? e.scene->camera : scene::Camera{};
}

TEST(Camera, Defaults) {
    scene::Camera c = CameraOf("");
    ExpectNear(c.location, {0, 0, 0}, "location");
    ExpectNear(c.direction, {0, 0, 1}, "direction");
    ExpectNear(c.right, {1.33, 0, 0}, "right");
    ExpectNear(c.up, {0, 1, 0}, "up");
}

TEST(Camera, NoCameraKeepsTheDefaults) {
    Eval e("sphere { 0, 1 }\n");
    ASSERT_TRUE(e.Ok());
    EXPECT_FALSE(e.scene->hasCamera);
    ExpectNear(e.scene->camera.right, {1.33, 0, 0}, "right");
}

TEST(Camera, LookAtWithAngle) {
    scene::Camera c = CameraOf("location <0, 2, -5> look_at <0, 0, 0> angle 60");
    // angle: |direction| = 0.5 * |right| / tan(30 deg); look_at keeps the lengths.
    double len = 0.5 * 1.33 / std::tan(M_PI / 6);
    glm::dvec3 d = glm::normalize(glm::dvec3(0, -2, 5));
    ExpectNear(c.location, {0, 2, -5}, "location");
    ExpectNear(c.direction, d * len, "direction");
    ExpectNear(c.right, {1.33, 0, 0}, "right");
    ExpectNear(c.up, glm::cross(d, glm::dvec3(1, 0, 0)), "up");
}

TEST(Camera, SettingsApplyInPovRaysFixedOrder) {
    // look_at before location, angle before right: the same camera as the usual order.
    scene::Camera a = CameraOf("look_at <1, 0, 0> angle 40 location <0, 1, -4> right x * 2");
    scene::Camera b = CameraOf("location <0, 1, -4> right x * 2 angle 40 look_at <1, 0, 0>");
    ExpectNear(a.location, b.location, "location");
    ExpectNear(a.direction, b.direction, "direction");
    ExpectNear(a.right, b.right, "right");
    ExpectNear(a.up, b.up, "up");
    EXPECT_NEAR(glm::length(a.right), 2.0, 1e-12);
    EXPECT_NEAR(glm::length(a.direction), 0.5 * 2 / std::tan(M_PI * 20 / 180), 1e-12);
}

TEST(Camera, LeftHandedRightStaysMirroredThroughLookAt) {
    scene::Camera c = CameraOf("location <0, 0, -5> right -x * 1.33 look_at <0, 0, 1>");
    ExpectNear(c.right, {-1.33, 0, 0}, "right");
    ExpectNear(c.up, {0, 1, 0}, "up");
}

TEST(Camera, SkyTiltsTheImage) {
    scene::Camera c = CameraOf("location <0, 0, -5> sky <1, 1, 0> look_at <0, 0, 0>");
    glm::dvec3 d(0, 0, 1);
    glm::dvec3 r = glm::normalize(glm::cross(glm::dvec3(1, 1, 0), d));
    ExpectNear(c.direction, d, "direction");
    ExpectNear(c.right, r * 1.33, "right");
    ExpectNear(c.up, glm::cross(d, r), "up");
}

TEST(Camera, DirectionUpAndRightLengthsSurviveLookAt) {
    scene::Camera c = CameraOf(
        "location <0, 0, -4> direction <0, 0, 1.5> right <1.6, 0, 0> up <0, 1.2, 0> "
        "look_at <1, 0, 0>");
    EXPECT_NEAR(glm::length(c.direction), 1.5, 1e-12);
    EXPECT_NEAR(glm::length(c.right), 1.6, 1e-12);
    EXPECT_NEAR(glm::length(c.up), 1.2, 1e-12);
    ExpectNear(glm::normalize(c.direction), glm::normalize(glm::dvec3(1, 0, 4)), "direction");
}

TEST(Camera, TransformsApplyAfterLookAt) {
    scene::Camera c = CameraOf("location <0, 0, -5> look_at <0, 0, 0> rotate <0, 90, 0>");
    ExpectNear(c.location, {-5, 0, 0}, "location");
    ExpectNear(c.direction, {1, 0, 0}, "direction");
    ExpectNear(c.right, {0, 0, -1.33}, "right");
    ExpectNear(c.up, {0, 1, 0}, "up");
}

TEST(Camera, DeclaredCameraTakesTransforms) {
    Eval e(
        "#declare C = camera { location <0, 0, -5> look_at 0 }\n"
        "camera { C translate <1, 2, 3> }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ExpectNear(e.scene->camera.location, {1, 2, -2}, "location");
    ExpectNear(e.scene->camera.direction, {0, 0, 1}, "direction");
}

TEST(Camera, DeclaredCameraRefusesOtherSettings) {
    Eval e("#declare C = camera { location <0, 0, -5> }\ncamera { C angle 30 }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:2:12: error: only transforms may follow a declared camera, not 'angle'\n");
}

TEST(Camera, LookAtTheLocationIsAnError) {
    Eval e("camera { location <1, 1, 1> look_at <1, 1, 1> }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:37: error: the camera location and look_at point must differ\n");
}

TEST(Camera, AngleMustBeBelow180) {
    Eval e("camera { angle 180 }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:16: error: the viewing angle must be smaller than 180 degrees\n");
}

TEST(Camera, SkewedVectorsWarn) {
    Eval e("camera { up <0, 1, 1> }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:1: warning: the camera vectors are not perpendicular (the image is "
              "sheared); a look_at re-aims them\n");
}

TEST(Camera, OtherProjectionsWarn) {
    Eval e("camera { fisheye location <0, 0, -3> }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:10: warning: the 'fisheye' camera is not supported by snell; "
              "rendered as perspective\n");
}

TEST(Camera, OrthographicSizesAsPovRay) {
    // Default right and up with look_at: the perspective view's size at the look_at distance.
    Eval a("camera { orthographic location <0, 0, -5> look_at 0 }\n");
    ASSERT_TRUE(a.Ok()) << a.Messages();
    EXPECT_TRUE(a.scene->camera.orthographic);
    EXPECT_NEAR(glm::length(a.scene->camera.right), 1.33 * 5, 1e-12);
    EXPECT_NEAR(glm::length(a.scene->camera.up), 5, 1e-12);
    // Explicit right and up are the view's size.
    Eval b("camera { orthographic location <0, 0, -5> right 4*x up 3*y look_at 0 }\n");
    ASSERT_TRUE(b.Ok());
    EXPECT_NEAR(glm::length(b.scene->camera.right), 4, 1e-12);
    // An angle sets the width to 2 d tan(angle / 2) whatever right says.
    Eval c("camera { orthographic location <0, 0, -5> right 2*x look_at 0 angle 40 }\n");
    ASSERT_TRUE(c.Ok());
    EXPECT_NEAR(glm::length(c.scene->camera.right), 10 * std::tan(glm::radians(20.0)), 1e-12);
}

TEST(Camera, ASecondCameraReplacesTheFirst) {
    Eval e("camera { location <0, 0, -1> }\ncamera { location <0, 0, -2> }\n");
    ASSERT_TRUE(e.Ok());
    ExpectNear(e.scene->camera.location, {0, 0, -2}, "location");
    EXPECT_EQ(e.diags.WarningCount(), 1u);
}

}  // namespace
}  // namespace snell::interp::testing

namespace snell::interp::testing {
namespace {

TEST(Camera, WideAnglesOfOtherProjectionsAreNotErrors) {
    Eval e("camera { fisheye angle 360 location <0, 0, -3> }\n");
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.diags.WarningCount(), 1u);
}

}  // namespace
}  // namespace snell::interp::testing
