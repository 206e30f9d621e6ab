#include "render/shapes/sphere.h"

#include <gtest/gtest.h>

namespace snell::render {
namespace {

TEST(CoreSphere, HitsFromOutside) {
    Sphere s(dvec3(0.0), 1.0);
    Hit hit;
    EXPECT_TRUE(s.Intersect(Ray(dvec3(0, 0, -5), dvec3(0, 0, 1)), &hit, false));
    EXPECT_DOUBLE_EQ(hit.t, 4.0);
}

}  // namespace
}  // namespace snell::render
