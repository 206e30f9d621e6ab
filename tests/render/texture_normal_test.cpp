// The normal perturbation (render/texture/normal.h): its fixed points and the scale measured
// against the reference binary (tests/povray normal_* scenes check the pictures).
#include "render/texture/normal.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace snell::render {
namespace {

scene::Normal Of(scene::PatternKind kind, double amount) {
    scene::Normal n;
    auto p = std::make_shared<scene::Pattern>();
    p->kind = kind;
    n.pattern = p;
    n.amount = amount;
    return n;
}

TEST(TextureNormal, NoPatternKeepsTheNormal) {
    scene::Normal n;
    glm::dvec3 up(0, 1, 0);
    EXPECT_EQ(PerturbNormal(n, NormalPlacement{}, {0.3, 0, 0.2}, up), up);
}

TEST(TextureNormal, GradientTiltsAgainstTheSlopeByTheMeasuredFactor) {
    // POV-Ray: gradient x with bump size 1 on a plane facing -z tilts the normal by -0.1333 x
    // (measured from a diffuse render; 4/3 accuracy * -5 for the tetrahedron's sum).
    scene::Normal n = Of(scene::PatternKind::Gradient, 1.0);
    auto g = std::make_shared<scene::Pattern>(*n.pattern);
    g->vector = {1, 0, 0};
    n.pattern = g;
    glm::dvec3 r = PerturbNormal(n, NormalPlacement{}, {0.5, 0.5, 0}, {0, 0, -1});
    EXPECT_NEAR(r.x / -r.z, -0.1333, 5e-4);
    EXPECT_NEAR(glm::length(r), 1.0, 1e-12);
    // Half the bump size, half the tilt.
    n.amount = 0.5;
    glm::dvec3 h = PerturbNormal(n, NormalPlacement{}, {0.5, 0.5, 0}, {0, 0, -1});
    EXPECT_NEAR(h.x / -h.z, -0.0667, 5e-4);
}

TEST(TextureNormal, AUniformScaleKeepsTheDepthOfTheBumps) {
    scene::Normal n = Of(scene::PatternKind::Bumps, 0.7);
    glm::dvec3 p(0.37, 0.21, -0.55), up(0, 1, 0);
    glm::dvec3 a = PerturbNormal(n, NormalPlacement{}, p, up);
    glm::dmat4 s = glm::scale(glm::dmat4(1.0), glm::dvec3(0.1));
    glm::dvec3 b = PerturbNormal(n, NormalPlacement::From(s, glm::inverse(s)), 0.1 * p, up);
    EXPECT_NEAR(glm::length(a - b), 0.0, 1e-12);
    EXPECT_GT(glm::length(a - up), 1e-3);  // it does perturb
}

TEST(TextureNormal, SlopeMapIsAHermiteCurve) {
    std::vector<scene::SlopeEntry> m = {{0, 0, 1}, {0.5, 1, 1}, {0.5, 1, -1}, {1, 0, -1}};
    EXPECT_DOUBLE_EQ(SlopeMapHeight(m, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(SlopeMapHeight(m, 0.5), 1.0);
    EXPECT_DOUBLE_EQ(SlopeMapHeight(m, 0.25), 0.5);  // linear when the slopes match the chord
    EXPECT_DOUBLE_EQ(SlopeMapHeight(m, 0.75), 0.5);
    EXPECT_DOUBLE_EQ(SlopeMapHeight(m, -1.0), 0.0);
    EXPECT_DOUBLE_EQ(SlopeMapHeight({}, 0.3), 0.3);
}

TEST(TextureNormal, NonFinitePointsKeepTheNormal) {
    scene::Normal n = Of(scene::PatternKind::Ripples, 1.0);
    glm::dvec3 up(0, 1, 0);
    glm::dvec3 r = PerturbNormal(n, NormalPlacement{}, {NAN, 0, 0}, up);
    EXPECT_TRUE(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z));
}

}  // namespace
}  // namespace snell::render
