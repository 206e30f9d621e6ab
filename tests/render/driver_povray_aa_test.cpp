// Parity of the sampling itself with POV-Ray 3.7: a scene whose radiance the test knows in
// closed form (a white triangle and an orange disc facing the camera, ambient 1, black
// background) is rendered by `povray` and by the driver with a fake tracer computing the same
// picture. With jitter off, anti-aliasing off, +AM1 and +AM2 must agree to half-float precision:
// same sample positions, same choice of supersampled pixels, same averaging.

#include "tests/render/driver_fake_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace snell::render {
namespace {

namespace fs = std::filesystem;
using testing::FakeTracer;

constexpr int kWidth = 64;  // the triangle's edge crosses POV-Ray's block boundary at x = 32
constexpr int kHeight = 48;

const char* kScene = R"(#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0,0,0> direction <0,0,1> right <1,0,0> up <0,1,0> }
triangle { <-0.3,-2,1>, <3,-2,1>, <0.2,2,1> pigment { rgb 1 } finish { ambient 1 diffuse 0 } }
disc { <-0.25,0.2,0.9>, -z, 0.12 pigment { rgb <1,0.5,0.2> } finish { ambient 1 diffuse 0 } }
)";

// The same picture: image point (u, v) looks along (u - 0.5, 0.5 - v, 1).
glm::dvec3 Picture(double u, double v) {
    double x = u - 0.5, y = 0.5 - v;
    double dx = 0.9 * x + 0.25, dy = 0.9 * y - 0.2;  // the disc lies at z = 0.9
    if (dx * dx + dy * dy < 0.12 * 0.12) return {1.0, 0.5, 0.2};
    if (0.5 * (y + 2.0) - 4.0 * (x + 0.3) < 0.0) return glm::dvec3(1.0);  // right of the edge
    return glm::dvec3(0.0);
}

bool HavePovray() { return std::system("povray --version >/dev/null 2>&1") == 0; }

struct AaCase {
    std::string name;
    std::string povOptions;
    AntiAlias mode;
    int method;
    int depth;
    double threshold;
};

class PovRayAaParity : public ::testing::TestWithParam<AaCase> {};

TEST_P(PovRayAaParity, SameImageAsPovRay) {
    if (!HavePovray()) GTEST_FAIL() << "povray 3.7 is not installed (scripts/install-deps)";
    const AaCase& c = GetParam();
    fs::path dir =
        fs::temp_directory_path() / ("snell-pov-aa-" + std::to_string(getpid()) + "-" + c.name);
    fs::create_directories(dir);
    std::ofstream(dir / "edge.pov") << kScene;
    std::string command = "cd '" + dir.string() + "' && povray +Iedge.pov +Oedge.exr +FE +W" +
                          std::to_string(kWidth) + " +H" + std::to_string(kHeight) + " -D " +
                          c.povOptions + " >log.txt 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    Image pov;
    std::string error;
    ASSERT_TRUE(ReadImage((dir / "edge.exr").string(), pov, &error)) << error;
    ASSERT_EQ(pov.width, kWidth);

    FakeTracer tracer(Picture);
    RenderSettings s;
    s.width = kWidth;
    s.height = kHeight;
    s.antiAlias = c.mode;
    s.aaMethod = c.method;
    s.aaDepth = c.depth;
    s.aaThreshold = c.threshold;
    s.jitter = 0.0;
    RenderResult ours = RenderImage(tracer, s);
    if (c.mode == AntiAlias::Adaptive) {
        EXPECT_GT(ours.supersampledPixels, 50u);
    }

    int differing = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
            for (int ch = 0; ch < 3; ++ch) {
                // POV-Ray's EXR is half float: 11 significant bits.
                float a = pov.At(x, y)[ch], b = ours.image.At(x, y)[ch];
                if (std::abs(a - b) > 1e-3f) {
                    if (++differing <= 10)
                        ADD_FAILURE() << c.name << " pixel " << x << "," << y << " channel " << ch
                                      << ": povray " << a << ", snell " << b;
                }
            }
    EXPECT_EQ(differing, 0) << c.name;
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Methods, PovRayAaParity,
    ::testing::Values(AaCase{"off", "-A", AntiAlias::Off, 1, 3, 0.3},
                      AaCase{"am1_r3", "+A0.3 +AM1 +R3 -J", AntiAlias::Adaptive, 1, 3, 0.3},
                      AaCase{"am1_r2_t01", "+A0.1 +AM1 +R2 -J", AntiAlias::Adaptive, 1, 2, 0.1},
                      AaCase{"am2_r3", "+A0.3 +AM2 +R3 -J", AntiAlias::Adaptive, 2, 3, 0.3},
                      AaCase{"am2_r4_t01", "+A0.1 +AM2 +R4 -J", AntiAlias::Adaptive, 2, 4, 0.1}),
    [](const ::testing::TestParamInfo<AaCase>& p) { return p.param.name; });

}  // namespace
}  // namespace snell::render
