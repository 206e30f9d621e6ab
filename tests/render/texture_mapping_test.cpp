// image_map projections: POV-Ray's conventions, derivatives against finite differences
// (across the u seam too), and the singular points.

#include "render/texture/image_mapping.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace snell::render {
namespace {

constexpr double kPi = std::numbers::pi;

/// POV-Ray 3.7's own formulas (imageutil.cpp), restated: angle from +x in the xz plane via
/// acos, flipped for z < 0; latitude via asin of the normalised y.
double PovLongitude(double x, double z) {
    double len = std::sqrt(x * x + z * z);
    double theta;
    if (z == 0.0)
        theta = x > 0 ? 0.0 : kPi;
    else {
        theta = std::acos(x / len);
        if (z < 0.0) theta = 2 * kPi - theta;
    }
    return theta / (2 * kPi);
}

double PovTorusV(const glm::dvec3& p) {
    double x = std::sqrt(p.x * p.x + p.z * p.z) - 1.0;
    double len = std::sqrt(x * x + p.y * p.y);
    double phi = std::acos(-x / len);
    if (p.y > 0.0) phi = 2 * kPi - phi;
    return phi / (2 * kPi);
}

/// Difference of two u values on a periodic axis, wrapped into (-0.5, 0.5].
double WrapDiff(double a, double b) {
    double d = a - b;
    return d - std::round(d);
}

TEST(ImageMapping, MapTypesAsPovRay) {
    EXPECT_EQ(ProjectionFromMapType(0), ImageProjection::Planar);
    EXPECT_EQ(ProjectionFromMapType(1), ImageProjection::Spherical);
    EXPECT_EQ(ProjectionFromMapType(2), ImageProjection::Cylindrical);
    EXPECT_EQ(ProjectionFromMapType(5), ImageProjection::Torus);
    EXPECT_EQ(ProjectionFromMapType(3), ImageProjection::Planar);
    EXPECT_EQ(ProjectionFromMapType(-7), ImageProjection::Planar);
    EXPECT_EQ(WrapsOf(ImageProjection::Planar, true).u, ImageWrap::Clear);
    EXPECT_EQ(WrapsOf(ImageProjection::Planar, false).v, ImageWrap::Periodic);
    EXPECT_EQ(WrapsOf(ImageProjection::Spherical, false).v, ImageWrap::Clamp);
    EXPECT_EQ(WrapsOf(ImageProjection::Cylindrical, true).u, ImageWrap::Periodic);
    EXPECT_EQ(WrapsOf(ImageProjection::Cylindrical, true).v, ImageWrap::Clear);
}

TEST(ImageMapping, PlanarIsTheXyPlaneWithTheTopRowAtVOne) {
    ImageCoords c = MapImagePoint(ImageProjection::Planar, false, {0.25, 0.75, 9.0});
    EXPECT_EQ(c.u, 0.25);
    EXPECT_EQ(c.v, 0.75);
    EXPECT_TRUE(c.onMap);
    // Repeating: returned unreduced, the lookup wraps.
    c = MapImagePoint(ImageProjection::Planar, false, {-3.25, 7.5, 0});
    EXPECT_EQ(c.u, -3.25);
    EXPECT_TRUE(c.onMap);
    // once: only the unit square.
    EXPECT_TRUE(MapImagePoint(ImageProjection::Planar, true, {0, 1, 5}).onMap);
    EXPECT_FALSE(MapImagePoint(ImageProjection::Planar, true, {1.01, 0.5, 0}).onMap);
    EXPECT_FALSE(MapImagePoint(ImageProjection::Planar, true, {0.5, -0.01, 0}).onMap);
    EXPECT_TRUE(MapImagePoint(ImageProjection::Planar, true, {0.5, -0.01, 0}).defined);
    TexCoord2D t = MapImage(ImageProjection::Planar, false, {0.1, 0.2, 0.3}, {1, 2, 3}, {4, 5, 6});
    EXPECT_EQ(t.dsdx, 1.0);
    EXPECT_EQ(t.dtdx, 2.0);
    EXPECT_EQ(t.dsdy, 4.0);
    EXPECT_EQ(t.dtdy, 5.0);
}

TEST(ImageMapping, SphericalAndCylindricalMatchPovRaysFormulas) {
    // Landmarks: u = 0 at +x, growing towards +z; v = 1 at the north pole (+y).
    ImageCoords c = MapImagePoint(ImageProjection::Spherical, false, {2, 0, 0});
    EXPECT_DOUBLE_EQ(c.u, 0.0);
    EXPECT_DOUBLE_EQ(c.v, 0.5);
    EXPECT_DOUBLE_EQ(MapImagePoint(ImageProjection::Spherical, false, {0, 0, 3}).u, 0.25);
    EXPECT_DOUBLE_EQ(MapImagePoint(ImageProjection::Spherical, false, {-1, 0, 0}).u, 0.5);
    EXPECT_DOUBLE_EQ(MapImagePoint(ImageProjection::Spherical, false, {0, 0, -1}).u, 0.75);
    EXPECT_DOUBLE_EQ(MapImagePoint(ImageProjection::Spherical, false, {0, 5, 0}).v, 1.0);
    EXPECT_DOUBLE_EQ(MapImagePoint(ImageProjection::Spherical, false, {0, -5, 0}).v, 0.0);

    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> coord(-3.0, 3.0);
    for (int i = 0; i < 2000; ++i) {
        glm::dvec3 p(coord(rng), coord(rng), coord(rng));
        ImageCoords s = MapImagePoint(ImageProjection::Spherical, false, p);
        glm::dvec3 d = p / glm::length(p);
        EXPECT_NEAR(WrapDiff(s.u, PovLongitude(d.x, d.z)), 0.0, 1e-12);
        EXPECT_NEAR(s.v, 0.5 + std::asin(d.y) / kPi, 1e-12);
        EXPECT_GE(s.u, 0.0);
        EXPECT_LT(s.u, 1.0);
        ImageCoords y = MapImagePoint(ImageProjection::Cylindrical, false, p);
        EXPECT_NEAR(WrapDiff(y.u, PovLongitude(p.x, p.z)), 0.0, 1e-12);
        EXPECT_EQ(y.v, p.y);
        ImageCoords t = MapImagePoint(ImageProjection::Torus, false, p);
        EXPECT_NEAR(WrapDiff(t.u, PovLongitude(p.x, p.z)), 0.0, 1e-12);
        EXPECT_NEAR(WrapDiff(t.v, PovTorusV(p)), 0.0, 1e-12);
    }
    // Torus landmarks (major radius 1): outer equator v = 0.5, top of the tube 0.75.
    EXPECT_DOUBLE_EQ(MapImagePoint(ImageProjection::Torus, false, {2, 0, 0}).v, 0.5);
    EXPECT_DOUBLE_EQ(MapImagePoint(ImageProjection::Torus, false, {1, 0.5, 0}).v, 0.75);
    // Cylindrical once: v limited to [0, 1], u free.
    EXPECT_FALSE(MapImagePoint(ImageProjection::Cylindrical, true, {1, 1.5, 0}).onMap);
    EXPECT_TRUE(MapImagePoint(ImageProjection::Cylindrical, true, {1, 0.5, 0}).onMap);
}

TEST(ImageMapping, DerivativesMatchFiniteDifferencesIncludingTheSeam) {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> coord(-2.0, 2.0);
    std::uniform_real_distribution<double> tiny(-1e-3, 1e-3);
    const double eps = 1e-6;
    for (ImageProjection proj : {ImageProjection::Planar, ImageProjection::Spherical,
                                 ImageProjection::Cylindrical, ImageProjection::Torus}) {
        for (int i = 0; i < 1000; ++i) {
            glm::dvec3 p(coord(rng), coord(rng), coord(rng));
            // A quarter of the points sit on the seam (u jumps from 1 to 0 at z = 0, x > 0).
            if (i % 4 == 0) p = glm::dvec3(std::abs(p.x) + 0.3, p.y, tiny(rng));
            double rho = std::hypot(p.x, p.z);
            if (rho < 0.1 || glm::length(p) < 0.1) continue;  // singular points tested below
            if (proj == ImageProjection::Torus && std::hypot(rho - 1.0, p.y) < 0.1) continue;
            glm::dvec3 dx(coord(rng), coord(rng), coord(rng)),
                dy(coord(rng), coord(rng), coord(rng));
            TexCoord2D t = MapImage(proj, false, p, dx, dy);
            auto fd = [&](const glm::dvec3& dir, bool u) {
                ImageCoords a = MapImagePoint(proj, false, p + eps * dir);
                ImageCoords b = MapImagePoint(proj, false, p - eps * dir);
                double diff = u ? a.u - b.u : a.v - b.v;
                bool periodic =
                    u ? proj != ImageProjection::Planar : proj == ImageProjection::Torus;
                if (periodic) diff = WrapDiff(diff, 0.0);  // derivatives wrap across the seam
                return diff / (2 * eps);
            };
            double scale = 1.0 + std::abs(fd(dx, true)) + std::abs(fd(dy, true));
            EXPECT_NEAR(t.dsdx, fd(dx, true), 1e-5 * scale) << "proj " << int(proj) << " i " << i;
            EXPECT_NEAR(t.dsdy, fd(dy, true), 1e-5 * scale);
            double vscale = 1.0 + std::abs(fd(dx, false)) + std::abs(fd(dy, false));
            EXPECT_NEAR(t.dtdx, fd(dx, false), 1e-5 * vscale);
            EXPECT_NEAR(t.dtdy, fd(dy, false), 1e-5 * vscale);
        }
    }
}

TEST(ImageMapping, PolesAxesAndNonFiniteInputsNeverGiveNaN) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<glm::dvec3> points = {{0, 0, 0},
                                      {0, 1, 0},
                                      {0, -1e-300, 0},
                                      {1e-300, 1, 0},
                                      {0, 1, 1e-300},
                                      {1, 0, 0},
                                      {1e300, 1e300, -1e300},
                                      {4e-320, 0, 4e-320},
                                      {nan, 0, 0},
                                      {inf, 1, 1},
                                      {1, -inf, 0}};
    std::vector<glm::dvec3> derivs = {
        {0, 0, 0}, {1, 1, 1}, {1e8, -1e8, 1e8}, {nan, 0, 0}, {inf, 0, 0}};
    for (ImageProjection proj : {ImageProjection::Planar, ImageProjection::Spherical,
                                 ImageProjection::Cylindrical, ImageProjection::Torus}) {
        for (bool once : {false, true}) {
            for (const auto& p : points) {
                for (const auto& d : derivs) {
                    TexCoord2D t = MapImage(proj, once, p, d, d);
                    for (double x : {t.s, t.t, t.dsdx, t.dtdx, t.dsdy, t.dtdy})
                        EXPECT_TRUE(std::isfinite(x))
                            << "proj " << int(proj) << " p " << p.x << "," << p.y << "," << p.z;
                }
            }
        }
    }
    // POV-Ray: the origin has no spherical coordinates, the y axis none cylindrical ones;
    // the poles are on the map with u = 0.
    EXPECT_FALSE(MapImagePoint(ImageProjection::Spherical, false, {0, 0, 0}).onMap);
    EXPECT_FALSE(MapImagePoint(ImageProjection::Cylindrical, false, {0, 0.5, 0}).defined);
    EXPECT_FALSE(MapImagePoint(ImageProjection::Torus, false, {0, 0.5, 0}).defined);
    EXPECT_FALSE(MapImagePoint(ImageProjection::Torus, false, {1, 0, 0}).defined);
    ImageCoords pole = MapImagePoint(ImageProjection::Spherical, false, {0, 2, 0});
    EXPECT_TRUE(pole.onMap);
    EXPECT_EQ(pole.u, 0.0);
    // Approaching the pole, u's derivative grows without bound (all longitudes meet there)
    // but stays finite; v's stays about 1/(pi r).
    TexCoord2D nearPole =
        MapImage(ImageProjection::Spherical, false, {1e-12, 1, 0}, {0, 0, 1e-3}, {1e-3, 0, 0});
    EXPECT_GT(std::abs(nearPole.dsdx), 1e6);
    EXPECT_TRUE(std::isfinite(nearPole.dsdx));
    EXPECT_NEAR(std::abs(nearPole.dtdy), 1e-3 / kPi, 1e-9);
}

}  // namespace
}  // namespace snell::render
