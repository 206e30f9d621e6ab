// `--stats=json` is valid JSON with stable keys; the text form names the subsystems.

#include "app/render_stats.h"

#include "tests/app/json_lite.h"

#include <gtest/gtest.h>

namespace snell::app {
namespace {

using testing::Json;
using testing::JsonReader;

struct Fixture {
    Fixture() {
        result.stats.cameraRays = 1200;
        result.stats.shadowRays = 800;
        result.stats.reflectedRays = 30;
        result.stats.refractedRays = 7;
        result.stats.transmittedRays = 5;
        result.stats.intersectionTests = 99999;
        result.stats.maxDepth = 4;
        result.stats.filteredLookups = 4;
        result.stats.textureLookups = 10;
        result.stats.footprintSum = 2.0;
        result.traceSeconds = 0.5;
        result.threadsUsed = 2;
        result.samples = 1200;
        result.tilesDone = result.tilesTotal = 6;
        features.shadowRays = true;
        features.boundedPrimitives = 1;
        report.sceneFile = "dir/a \"quoted\" scene.pov";
        report.outputFile = "out.png";
        report.objects = 2;
        report.lights = 1;
        report.settings.width = 40;
        report.settings.height = 30;
        report.settings.antiAlias = render::AntiAlias::Adaptive;
        report.result = &result;
        report.features = &features;
        report.peakRssBytes = 12345678;
    }
    render::RenderResult result;
    render::FeatureReport features;
    RenderReport report;
};

Json Parse(const std::string& text) {
    Json j;
    std::string error;
    EXPECT_TRUE(JsonReader::Parse(text, j, error)) << error << "\n" << text;
    return j;
}

TEST(RenderStatsJson, IsValidWithStableKeys) {
    Fixture f;
    Json j = Parse(FormatStatsJson(f.report));
    EXPECT_EQ(j["scene"].string, "dir/a \"quoted\" scene.pov");
    EXPECT_EQ(j["image"]["width"].number, 40);
    EXPECT_EQ(j["image"]["antialias"].string, "adaptive");
    EXPECT_EQ(j["rays"]["camera"].number, 1200);
    EXPECT_EQ(j["rays"]["total"].number, 1200 + 800 + 30 + 7 + 5);
    EXPECT_DOUBLE_EQ(j["rays_per_second"].number, 2042 / 0.5);
    EXPECT_DOUBLE_EQ(j["rays_per_second_per_thread"].number, 2042 / 0.5 / 2);
    EXPECT_EQ(j["nan_samples"].number, 0);
    EXPECT_DOUBLE_EQ(j["textures"]["mean_footprint"].number, 0.5);
    EXPECT_TRUE(j["subsystems"]["shadow_rays"].boolean);
    EXPECT_FALSE(j["subsystems"]["bvh"].boolean);
    EXPECT_EQ(j["peak_rss_bytes"].number, 12345678);
    EXPECT_FALSE(j["interrupted"].boolean);
    for (const char* key : {"time", "intersection_tests", "bvh_node_visits", "max_depth",
                            "total_internal_reflections", "trace_level_cutoffs", "adc_bailouts",
                            "features", "samples", "supersampled_pixels", "threads"})
        EXPECT_TRUE(j.Has(key)) << key;
    for (const char* key : {"parse_s", "build_s", "trace_s", "write_s", "total_s"})
        EXPECT_TRUE(j["time"].Has(key)) << key;
}

TEST(RenderStatsJson, ZeroTraceTimeStaysFinite) {
    Fixture f;
    f.result.traceSeconds = 0.0;
    f.result.stats.filteredLookups = 0;
    Json j = Parse(FormatStatsJson(f.report));
    EXPECT_EQ(j["rays_per_second"].number, 0.0);
    EXPECT_EQ(j["textures"]["mean_footprint"].number, 0.0);
}

TEST(RenderStatsJson, WithoutFeaturesStillParses) {
    Fixture f;
    f.report.features = nullptr;
    Json j = Parse(FormatStatsJson(f.report));
    EXPECT_FALSE(j.Has("subsystems"));
}

TEST(RenderStatsText, NamesTimesRaysAndSubsystems) {
    Fixture f;
    std::string text = FormatStatsText(f.report);
    for (const char* part :
         {"parse", "build", "trace", "camera", "shadow", "reflected", "refracted", "NaN/Inf",
          "peak RSS", "bvh: no (1 object)", "shadow rays: yes", "mean footprint"})
        EXPECT_NE(text.find(part), std::string::npos) << part << "\n" << text;
}

TEST(RenderStatsText, BvhLineCountsNodes) {
    render::FeatureReport f;
    f.bvh = true;
    f.bvhNodes = 9;
    f.boundedPrimitives = 5;
    f.unboundedPrimitives = 1;
    std::string s = SubsystemSummary(f);
    EXPECT_NE(s.find("bvh: yes (9 nodes over 5 bounded primitives)"), std::string::npos) << s;
    EXPECT_NE(s.find("unbounded list: 1 object"), std::string::npos) << s;
}

TEST(JsonLite, RejectsBrokenJson) {
    auto parses = [](const std::string& text) {
        Json j;
        std::string error;
        return JsonReader::Parse(text, j, error);
    };
    EXPECT_FALSE(parses("{\"a\": nan}"));
    EXPECT_FALSE(parses("{\"a\": 1,}"));
    EXPECT_FALSE(parses("{\"a\": 1} x"));
    EXPECT_FALSE(parses("{\"a\": 01}"));
    EXPECT_FALSE(parses("{\"a\": 1, \"a\": 2}"));
    EXPECT_TRUE(parses("{\"a\": [1, -2.5e3, true, null, \"x\\n\"]}"));
}

}  // namespace
}  // namespace snell::app
