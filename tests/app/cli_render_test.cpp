// End to end: the built `snell` binary renders, writes images, reports statistics, accepts
// POV-Ray style command lines, and exits with the documented codes (0, 1, 2, 130).

#include "tests/app/cli_util.h"
#include "tests/app/json_lite.h"

#include <signal.h>
#include <thread>

namespace snell::app {
namespace {

namespace fs = std::filesystem;
using testing::Json;
using testing::JsonReader;

using namespace testing_cli;

TEST_F(Cli, RendersPngAndJsonStats) {
    // 64x48 is four 32x32 tiles, enough work for both threads.
    Outcome r = Run({"render", Data("tiny.pov"), "-w", "64", "-h", "48", "-o", At("tiny.png"),
                     "--stats=json", "--threads", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    render::Image image = Load(At("tiny.png"));
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 48);
    Json j;
    std::string error;
    ASSERT_TRUE(JsonReader::Parse(r.out, j, error)) << error << "\n" << r.out;
    EXPECT_EQ(j["image"]["width"].number, 64);
    EXPECT_EQ(j["image"]["height"].number, 48);
    EXPECT_GE(j["rays"]["camera"].number, 64 * 48);
    EXPECT_EQ(j["nan_samples"].number, 0);
    EXPECT_EQ(j["threads"].number, 2);
    EXPECT_GT(j["rays"]["shadow"].number, 0);  // the scene has a shadow-casting light
    EXPECT_GT(j["peak_rss_bytes"].number, 0);
    EXPECT_FALSE(j["interrupted"].boolean);
    // Not everything is dark: the scene lit up.
    float brightest = 0.0f;
    for (const glm::vec3& p : image.pixels) brightest = std::max(brightest, p.x);
    EXPECT_GT(brightest, 0.2f);
}

TEST_F(Cli, PovRayStyleCommandLine) {
    // A repeated switch is allowed, the last one wins (as an .ini file and then the command
    // line give it in POV-Ray).
    Outcome r = Run({Data("tiny.pov"), "+W8", "+W32", "+H24", "-D", "+O" + At("pov.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    render::Image image = Load(At("pov.png"));
    EXPECT_EQ(image.width, 32);
    EXPECT_EQ(image.height, 24);
    // -D (display) is accepted and ignored with a note.
    EXPECT_NE(r.err.find("-D"), std::string::npos) << r.err;
}

TEST_F(Cli, PovRayStyleAntiAliasingAndExr) {
    Outcome r = Run({Data("tiny.pov"), "+W20", "+H16", "+A0.1", "+AM2", "+R2", "+FE",
                     "+O" + At("aa"), "--stats-file", At("stats.json")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::exists(At("aa.exr"))) << "a name without extension gets the format's";
    Json j;
    std::string error;
    ASSERT_TRUE(JsonReader::Parse(Slurp(At("stats.json")), j, error)) << error;
    EXPECT_EQ(j["image"]["antialias"].string, "adaptive");
    EXPECT_EQ(j["image"]["aa_method"].number, 2);
    EXPECT_EQ(j["image"]["aa_depth"].number, 2);
    EXPECT_DOUBLE_EQ(j["image"]["aa_threshold"].number, 0.1);
}

TEST_F(Cli, StratifiedSamplingCountsItsSamples) {
    Outcome r = Run({"render", Data("tiny.pov"), "-w", "16", "-h", "12", "--spp", "10",
                     "--texture-filter", "none", "--stats=json", "-o", At("spp.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    Json j;
    std::string error;
    ASSERT_TRUE(JsonReader::Parse(r.out, j, error)) << error;
    EXPECT_EQ(j["image"]["antialias"].string, "stratified");
    EXPECT_EQ(j["samples"].number, 16 * 12 * 9);  // 10 rounds to 3x3
    EXPECT_EQ(j["rays"]["camera"].number, 16 * 12 * 9);
}

TEST_F(Cli, DefaultOutputIsSceneNameInCurrentFolder) {
    Outcome r = Run({"render", Data("tiny.pov"), "-w", "8", "-h", "6"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "tiny.png"));
    EXPECT_EQ(Load(At("tiny.png")).width, 8);
}

TEST_F(Cli, ImageWidthAndHeightAreTheRenderSize) {
    // aspect.pov sets right = x*image_width/image_height: at 80x40 the sphere is round (28
    // pixels both ways) only if the interpreter saw 80 and 40, not POV-Ray's 160x120 defaults.
    Outcome r = Run({"render", Data("aspect.pov"), "-w", "80", "-h", "40", "-o", At("a.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    render::Image image = Load(At("a.png"));
    int columns = 0, rows = 0;
    for (int x = 0; x < image.width; ++x) columns += image.At(x, 20).x > 0.5f ? 1 : 0;
    for (int y = 0; y < image.height; ++y) rows += image.At(40, y).x > 0.5f ? 1 : 0;
    EXPECT_NEAR(columns, 28, 2);
    EXPECT_NEAR(rows, 28, 2);
}

TEST_F(Cli, SameBytesForAnyThreadCount) {
    for (const char* threads : {"1", "2", "3"}) {
        Outcome r = Run({"render", Data("tiny.pov"), "-w", "40", "-h", "30", "--aa", "adaptive",
                         "--threads", threads, "-o", At(std::string("t") + threads + ".png")});
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    EXPECT_EQ(Slurp(At("t1.png")), Slurp(At("t2.png")));
    EXPECT_EQ(Slurp(At("t1.png")), Slurp(At("t3.png")));
}

TEST_F(Cli, TextStatsGoToStderr) {
    Outcome r =
        Run({"render", Data("tiny.pov"), "-w", "8", "-h", "6", "--stats", "-o", At("s.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("rays"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("subsystems"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(Cli, UsageErrorsExitWith2) {
    const std::vector<std::vector<std::string>> bad = {
        {"render", Data("tiny.pov"), "--aa", "bogus"},
        {"render", Data("tiny.pov"), "--spp", "4", "--aa", "adaptive"},
        {"render", Data("tiny.pov"), "-w", "0"},
        {"render", Data("tiny.pov"), "--aa-method", "3"},
        {"render", Data("tiny.pov"), "--format", "gif"},
        {"render", Data("tiny.pov"), "--stats=yaml"},
        {"render", Data("tiny.pov"), "--start-row", "10", "--end-row", "5"},
        {"render"},
    };
    for (const auto& args : bad) {
        Outcome r = Run(args);
        std::string line;
        for (const std::string& a : args) line += a + " ";
        EXPECT_EQ(r.exitCode, 2) << line << "\n" << r.err;
        EXPECT_FALSE(fs::exists(dir / "tiny.png")) << line;
    }
}

TEST_F(Cli, SceneErrorsExitWith1) {
    Outcome missing = Run({"render", At("absent.pov")});
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
    Outcome broken = Run({"render", Data("broken.pov"), "-o", At("b.png")});
    EXPECT_EQ(broken.exitCode, 1) << broken.err;
    EXPECT_NE(broken.err.find("broken.pov:"), std::string::npos) << broken.err;
    EXPECT_FALSE(fs::exists(At("b.png")));
}

TEST_F(Cli, UnwritableOutputExitsWith1) {
    // A missing folder is created (-o DIR/x.png, issue 12), but not in place of a file.
    std::ofstream(At("plain")) << "a file, not a folder";
    Outcome r = Run({"render", Data("tiny.pov"), "-w", "8", "-h", "6", "-o", At("plain/x.png")});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
}

TEST_F(Cli, HelpDocumentsDefaults) {
    Outcome r = Run({"render", "--help"});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("640x480"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("160x120"), std::string::npos) << r.out;
}

TEST_F(Cli, CtrlCWritesThePartialImageAndExits130) {
    // Large and supersampled with one thread: minutes of work, stopped after a moment.
    pid_t pid = Start({"render", Data("slow.pov"), "-w", "2000", "-h", "1500", "--spp", "64",
                       "--threads", "1", "-o", At("partial.png")},
                      dir, dir / "stdout", dir / "stderr");
    // Wait until it has spent 0.3 s of CPU (well into the render: the scene loads in a
    // millisecond), however loaded the machine is.
    auto start = std::chrono::steady_clock::now();
    while (CpuSeconds(pid) < 0.3 &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    kill(pid, SIGINT);
    Outcome r = Wait(pid, dir / "stdout", dir / "stderr");
    ASSERT_FALSE(r.signalled) << "snell died from SIGINT instead of handling it\n" << r.err;
    EXPECT_EQ(r.exitCode, 130) << r.err;
    EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
    render::Image image = Load(At("partial.png"));
    ASSERT_EQ(image.width, 2000);
    // The first tiles (top left) were finished; the last (bottom right) were not.
    EXPECT_NE(image.At(5, 5), glm::vec3(0.0f));
    EXPECT_EQ(image.At(1995, 1495), glm::vec3(0.0f));
}

TEST_F(Cli, FootprintAovIsWrittenBesideTheImageWhichItLeavesAlone) {
    Outcome plain = Run({"render", Data("tiny.pov"), "-w", "32", "-h", "24", "--texture-filter",
                         "none", "-o", At("plain.png")});
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    Outcome r = Run({"render", Data("tiny.pov"), "-w", "32", "-h", "24", "--texture-filter",
                     "none", "--aov", "footprint", "-o", At("tiny.png"), "--stats=json"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(Slurp(At("plain.png")), Slurp(At("tiny.png"))) << "the AOV changed the picture";
    ASSERT_TRUE(fs::exists(At("tiny.footprint.exr")));
    ASSERT_TRUE(fs::exists(At("tiny.footprint.png")));
    EXPECT_NE(r.err.find("tiny.footprint.exr"), std::string::npos) << r.err;
    // The float image: the floor's footprint grows towards the horizon (rows go up the image),
    // and the background has none.
    render::Image fp = Load(At("tiny.footprint.exr"));
    ASSERT_EQ(fp.width, 32);
    EXPECT_GT(fp.At(2, 23).x, 0.0f);
    EXPECT_GT(fp.At(2, 14).x, fp.At(2, 23).x);
    EXPECT_EQ(fp.At(2, 0).x, 0.0f);
    EXPECT_EQ(Load(At("tiny.footprint.png")).width, 32);
    // Point sampling needs no differentials: here they are there for the AOV, and --stats says so.
    Json j;
    std::string error;
    ASSERT_TRUE(JsonReader::Parse(r.out, j, error)) << error;
    EXPECT_NE(r.out.find("\"differentials-for-aov\""), std::string::npos) << r.out;
    EXPECT_EQ(j["textures"]["filtered"].number, 0);
}

TEST_F(Cli, FootprintAovFileNamesAndErrors) {
    fs::create_directories(dir / "sub");
    Outcome r = Run({"render", Data("tiny.pov"), "-w", "16", "-h", "12", "--aov",
                     "footprint=" + At("sub/fp.exr"), "-o", At("x.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(At("sub/fp.exr")));
    EXPECT_TRUE(fs::exists(At("sub/fp.png")));
    EXPECT_FALSE(fs::exists(At("x.footprint.exr")));
    Outcome bad = Run({"render", Data("tiny.pov"), "-w", "16", "-h", "12", "--aov", "depthh",
                       "-o", At("y.png")});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("unknown AOV 'depthh' (known: footprint)"), std::string::npos)
        << bad.err;
    Outcome twice = Run({"render", Data("tiny.pov"), "--aov", "footprint", "--aov",
                         "footprint=a.exr", "-o", At("z.png")});
    EXPECT_EQ(twice.exitCode, 2);
    EXPECT_FALSE(fs::exists(At("y.png")));
}

}  // namespace
}  // namespace snell::app
