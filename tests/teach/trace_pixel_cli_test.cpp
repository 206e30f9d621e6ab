// `snell trace-pixel` end to end on the Whitted example: the JSON tree has the lecture's rays
// and its contributions sum to the pixel of `snell render` (same samples, within 1e-6).

#include "render/render_driver.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <unistd.h>
#include <string>

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

struct Output {
    int status = -1;
    std::string out;
};

/// Runs a shell command, capturing stdout (stderr discarded).
Output Shell(const std::string& command) {
    Output o;
    FILE* p = popen((command + " 2>/dev/null").c_str(), "r");
    if (!p) return o;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.out.append(buf, n);
    int status = pclose(p);
    o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return o;
}

std::string Whitted() { return std::string(SNELL_SOURCE_DIR) + "/examples/whitted.pov"; }

class TracePixelCli : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("snell-trace-" + std::to_string(getpid()));
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

void Walk(const Json& n, int parentLevel, std::map<std::string, int>* kinds, int* deepest,
          bool* cut, int* hitsWithLights) {
    (*kinds)[n["kind"]]++;
    if (n["kind"] == "shadow") return;
    int level = n["level"];
    EXPECT_GE(level, parentLevel) << n.dump();
    *deepest = std::max(*deepest, level);
    if (n["end"] == "max_trace_level") *cut = true;
    int lights = 0;
    for (const Json& k : n["children"]) {
        lights += k["kind"] == "shadow";
        Walk(k, level, kinds, deepest, cut, hitsWithLights);
    }
    if (lights == 2) ++*hitsWithLights;
}

TEST_F(TracePixelCli, WhittedGlassBallTreeSumsToTheRenderedPixel) {
    // Pixel (100, 70) of 160x120 is on the glass ball; Level 3 cuts its refraction chain.
    const std::string common = " -w 160 -h 120 --declare Level=3";
    Output trace = Shell(std::string(SNELL_BINARY) + " trace-pixel " + Whitted() + " 100 70 --json" +
                       common);
    ASSERT_EQ(trace.status, 0) << trace.out;
    Json j = Json::parse(trace.out);
    fs::path exr = dir / "whitted.exr";
    Output render = Shell(std::string(SNELL_BINARY) + " render " + Whitted() + common + " -o " +
                        exr.string());
    ASSERT_EQ(render.status, 0);
    snell::render::Image image;
    std::string error;
    ASSERT_TRUE(snell::render::ReadImage(exr.string(), image, &error)) << error;
    glm::vec3 pixel = image.At(100, 70);

    ASSERT_EQ(j["samples"].size(), 1u);
    const Json& root = j["samples"][0]["tree"];
    EXPECT_EQ(root["kind"], "camera");
    EXPECT_EQ(root["end"], "hit");
    EXPECT_EQ(root["object"], "sphere at whitted.pov:58:1");
    EXPECT_NEAR(root["fresnel"]["relativeIor"].get<double>(), 1.5, 1e-12);
    std::map<std::string, int> kinds;
    int deepest = 0, hitsWithLights = 0;
    bool cut = false;
    Walk(root, 0, &kinds, &deepest, &cut, &hitsWithLights);
    EXPECT_EQ(kinds["camera"], 1);
    EXPECT_GE(kinds["reflected"], 1);
    EXPECT_GE(kinds["refracted"], 2);
    EXPECT_GE(hitsWithLights, 3) << "shadow rays to both lights at every lit hit";
    EXPECT_EQ(deepest, 3) << "the tree goes down to max_trace_level";
    EXPECT_TRUE(cut);

    // The sum of all contributions is the pixel, in the JSON and in the rendered EXR.
    glm::dvec3 sum(0.0);
    std::function<void(const Json&)> add = [&](const Json& n) {
        for (int c = 0; c < 3; ++c) sum[c] += n["contribution"][c].get<double>();
        if (n.contains("children"))
            for (const Json& k : n["children"]) add(k);
    };
    add(root);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sum[c], pixel[c], 1e-6) << c;
        EXPECT_NEAR(j["sum"][c].get<double>(), pixel[c], 1e-6) << c;
        EXPECT_EQ(j["colour"][c].get<double>(), static_cast<double>(pixel[c])) << c;
    }
}

TEST_F(TracePixelCli, TextDotAndOverlay) {
    fs::path dot = dir / "tree.dot", overlay = dir / "overlay.png";
    Output text = Shell(std::string(SNELL_BINARY) + " trace-pixel " + Whitted() +
                      " 100 70 -w 160 -h 120 --dot " + dot.string() + " --overlay " +
                      overlay.string());
    ASSERT_EQ(text.status, 0);
    EXPECT_NE(text.out.find("camera ray, level 0"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("refracted ray, level 1"), std::string::npos);
    EXPECT_NE(text.out.find("shadow ray to light 2"), std::string::npos);
    ASSERT_TRUE(fs::exists(dot));
    EXPECT_TRUE(fs::exists(dir / "tree.svg")) << "graphviz (install-deps) renders the SVG";
    snell::render::Image with, without;
    std::string error;
    ASSERT_TRUE(snell::render::ReadImage(overlay.string(), with, &error)) << error;
    fs::path plain = dir / "plain.png";
    ASSERT_EQ(Shell(std::string(SNELL_BINARY) + " render " + Whitted() + " -w 160 -h 120 -o " +
                  plain.string())
                  .status,
              0);
    ASSERT_TRUE(snell::render::ReadImage(plain.string(), without, &error)) << error;
    int drawn = 0;
    for (std::size_t i = 0; i < with.pixels.size(); ++i) drawn += with.pixels[i] != without.pixels[i];
    EXPECT_GT(drawn, 20) << "the rays are drawn";
    EXPECT_LT(drawn, 2000) << "and nothing else";
}

TEST_F(TracePixelCli, BadPixelsAreUsageErrors) {
    EXPECT_EQ(Shell(std::string(SNELL_BINARY) + " trace-pixel " + Whitted() + " 160 0 -w 160 -h 120")
                  .status,
              2);
    EXPECT_EQ(Shell(std::string(SNELL_BINARY) + " trace-pixel " + Whitted()).status, 2);
    EXPECT_EQ(Shell(std::string(SNELL_BINARY) + " render " + Whitted() + " --pixel 3").status, 2);
}

}  // namespace
