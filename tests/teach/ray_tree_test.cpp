// trace-pixel's recorder: the ray tree of a pixel is the render's own (same samples, same
// code path), its contributions sum to the pixel, and recording changes no pixel.

#include "app/trace_pixel_command.h"
#include "render/ray_tree.h"
#include "teach_test_util.h"

#include <fstream>
#include <sstream>

namespace snell::teach::testing {
namespace {

using render::RayEnd;
using render::RayKind;
using render::RayNode;
using render::RayTreeRecorder;

std::string ReadFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string Whitted() { return ReadFile(std::string(SNELL_SOURCE_DIR) + "/examples/whitted.pov"); }

struct Traced {
    render::RenderResult full;      ///< the whole picture, without recording
    render::RenderResult recorded;  ///< trace-pixel's render: the pixel's tile, recorded
    RayTreeRecorder rec;
    int x = 0, y = 0;
};

/// Renders `text` as `snell render` does and as `snell trace-pixel` does for pixel (x, y)
/// (PreparePixelTrace: the recorder attached, only the pixel's tile rendered).
void RenderAndTrace(const render::Tracer& tracer, const render::RenderResult& full, int w, int h,
                    render::RenderSettings settings, int x, int y, Traced* out) {
    settings.width = w;
    settings.height = h;
    settings.threads = 2;
    out->full = full;
    out->x = x;
    out->y = y;
    app::PixelTraceOptions trace;
    trace.pixel = std::to_string(x) + "," + std::to_string(y);
    trace.only = true;
    app::PreparePixelTrace(trace, &settings, &out->rec);
    out->recorded = render::RenderImage(tracer, settings);
    out->rec.Resolve();
}

void RenderAndTrace(const std::string& text, int w, int h, render::RenderSettings settings, int x,
                    int y, Traced* out, render::TraceOptions options = {}) {
    std::unique_ptr<render::Tracer> tracer = TracerFor(text, w, h, options);
    ASSERT_TRUE(tracer);
    settings.width = w;
    settings.height = h;
    settings.threads = 2;
    render::RenderResult full = render::RenderImage(*tracer, settings);
    RenderAndTrace(*tracer, full, w, h, settings, x, y, out);
}

void ExpectSumIsPixel(const Traced& t, int x, int y) {
    glm::dvec3 pixel(t.full.image.At(x, y));
    glm::dvec3 sum = t.rec.Sum();
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], pixel[c], 1e-6) << "channel " << c;
    // The recorded render is the pixel's tile: bit-identical to the full picture there.
    int differing = 0, rendered = 0;
    for (int py = 0; py < t.full.image.height; ++py)
        for (int px = 0; px < t.full.image.width; ++px) {
            glm::vec3 c = t.recorded.image.At(px, py);
            if (px / 32 != x / 32 || py / 32 != y / 32) {
                EXPECT_EQ(c, glm::vec3(0.0f)) << "outside the tile";
                continue;
            }
            ++rendered;
            differing += c != t.full.image.At(px, py);
        }
    EXPECT_GT(rendered, 0);
    EXPECT_EQ(differing, 0) << "recording changed pixels";
    double weights = 0;
    for (const render::RaySample& s : t.rec.Samples()) weights += s.weight;
    EXPECT_NEAR(weights, 1.0, 1e-12);
}

int Count(const RayTreeRecorder& rec, RayKind kind) {
    int n = 0;
    for (const RayNode& node : rec.Nodes()) n += node.kind == kind;
    return n;
}

TEST(RayTree, SumIsThePixelForEveryWhittedPixelInARow) {
    // Row 40 of a 96x72 Whitted render crosses the floor, the mirror and the glass ball.
    const int w = 96, h = 72;
    std::unique_ptr<render::Tracer> tracer = TracerFor(Whitted(), w, h);
    ASSERT_TRUE(tracer);
    render::RenderSettings settings;
    settings.width = w;
    settings.height = h;
    render::RenderResult full = render::RenderImage(*tracer, settings);
    for (int x = 0; x < w; x += 7) {
        Traced t;
        RenderAndTrace(*tracer, full, w, h, settings, x, 40, &t);
        ASSERT_EQ(t.rec.Samples().size(), 1u);
        ExpectSumIsPixel(t, x, 40);
    }
}

TEST(RayTree, SumIsThePixelUnderEveryAntiAliasingMethod) {
    const int w = 64, h = 48;
    render::RenderSettings am1;
    am1.width = w;
    am1.height = h;
    am1.antiAlias = render::AntiAlias::Adaptive;
    am1.aaThreshold = 0.05;
    render::RenderSettings am2 = am1;
    am2.aaMethod = 2;
    render::RenderSettings strat = am1;
    strat.antiAlias = render::AntiAlias::Stratified;
    strat.samplesPerPixel = 4;
    // Differentials, the renders' default filter; pixels on silhouettes and inside the glass
    // ball, where AA supersamples; one in the first column and row of a tile (its corners
    // and neighbours come from the tile's frame).
    std::unique_ptr<render::Tracer> tracer = TracerFor(Whitted(), w, h);
    ASSERT_TRUE(tracer);
    for (const render::RenderSettings& s : {am1, am2, strat}) {
        render::RenderResult full = render::RenderImage(*tracer, s);
        bool supersampled = false;
        for (auto [x, y] : {std::pair{40, 30}, {20, 20}, {45, 36}, {33, 25}, {32, 32}}) {
            Traced t;
            RenderAndTrace(*tracer, full, w, h, s, x, y, &t);
            ExpectSumIsPixel(t, x, y);
            supersampled = supersampled || t.rec.Samples().size() > 1;
        }
        EXPECT_TRUE(supersampled) << "no pixel was supersampled: the test shows nothing";
    }
}

TEST(RayTree, GlassBallTreeHasTheLecturesRays) {
    // The centre of the glass ball: refracted in, refracted out (or internally reflected),
    // reflected off the front, shadow rays to both lights at every hit.
    const int w = 96, h = 72;
    Traced t;
    RenderAndTrace(Whitted(), w, h, {}, 62, 52, &t);
    ExpectSumIsPixel(t, 62, 52);
    const auto& nodes = t.rec.Nodes();
    ASSERT_FALSE(nodes.empty());
    const RayNode& root = nodes[0];
    EXPECT_EQ(root.kind, RayKind::Camera);
    EXPECT_EQ(root.end, RayEnd::Hit);
    EXPECT_TRUE(root.fresnel);
    EXPECT_NEAR(root.relativeIor, 1.5, 1e-12);
    EXPECT_NEAR(0.5 * (root.rs + root.rp), root.r, 1e-12);
    EXPECT_GT(Count(t.rec, RayKind::Refracted), 1);
    EXPECT_GT(Count(t.rec, RayKind::Reflected), 0);
    // Every shaded hit asks about both lights.
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i].end != RayEnd::Hit) continue;
        int lights = 0;
        for (const RayNode& n : nodes) lights += n.parent == static_cast<int>(i) && n.kind == RayKind::Shadow;
        // Surfaces with diffuse 0 and no highlight need no light; the glass has specular.
        EXPECT_TRUE(lights == 0 || lights == 2) << "node " << i;
    }
    // The first refracted ray travels inside the glass.
    for (const RayNode& n : nodes)
        if (n.kind == RayKind::Refracted && n.parent == 0) {
            ASSERT_EQ(n.interiors.size(), 1u);
            EXPECT_NEAR(n.interiors[0].second, 1.5, 1e-12);
        }
}

TEST(RayTree, FacingMirrorsGoDownToMaxTraceLevel) {
    const std::string scene =
        "global_settings { max_trace_level 4 }\n"
        "camera { location <0, 0, -0.5> look_at <0, 0, 1> angle 20 }\n"
        "light_source { <0, 0, 0> rgb 1 }\n"
        "plane { z, 1 pigment { rgb 1 } finish { ambient 0.1 diffuse 0.3 reflection 0.9 } }\n"
        "plane { z, -1 pigment { rgb 1 } finish { ambient 0.1 diffuse 0.3 reflection 0.9 } }\n";
    Traced t;
    RenderAndTrace(scene, 16, 16, {}, 8, 8, &t);
    ExpectSumIsPixel(t, 8, 8);
    int deepest = 0;
    bool cutoff = false;
    for (const RayNode& n : t.rec.Nodes()) {
        if (n.kind == RayKind::Shadow) continue;
        deepest = std::max(deepest, n.level);
        cutoff = cutoff || n.end == RayEnd::MaxTraceLevel;
    }
    EXPECT_EQ(deepest, 4);  // levels 0..3 traced, the ray at level 4 is cut off
    EXPECT_TRUE(cutoff);
    EXPECT_EQ(Count(t.rec, RayKind::Reflected), 4);
}

TEST(RayTree, ShadowRaysNameTheirBlockerAndFilter) {
    const std::string scene =
        "camera { location <3, 1, -3> look_at 0 angle 10 }\n"
        "light_source { <0, 10, 0> rgb 1 }\n"
        "light_source { <0, 10, 0> rgb 0.5 shadowless }\n"
        "plane { y, 0 pigment { rgb 1 } }\n"
        "sphere { <0, 2, 0>, 0.5 pigment { rgbf <1, 0.5, 0.25, 0.8> } }\n"
        "box { <-1, 3, -1>, <1, 3.1, 1> pigment { rgbt <1, 1, 1, 0.5> } }\n";
    Traced t;
    RenderAndTrace(scene, 9, 9, {}, 4, 4, &t);
    ExpectSumIsPixel(t, 4, 4);
    const RayNode* shadow = nullptr;
    const RayNode* fill = nullptr;
    for (const RayNode& n : t.rec.Nodes()) {
        if (n.kind != RayKind::Shadow) continue;
        (n.light == 0 ? shadow : fill) = &n;
    }
    ASSERT_TRUE(shadow && fill);
    EXPECT_EQ(shadow->end, RayEnd::Filtered);
    EXPECT_EQ(shadow->occluders.size(), 4u);  // in and out of the ball, through both box faces
    EXPECT_EQ(fill->end, RayEnd::Unshadowed);
    EXPECT_GT(fill->local.x, 0.0);
}

}  // namespace
}  // namespace snell::teach::testing
