// End to end: `snell render` runs POV-Ray's animation loop (numbered frames, one progress
// line, a failed frame keeps the frames before it), reads .ini files (`snell x.ini`,
// `render --ini x.ini[Section]`), and refuses bad animation or .ini input with exit 2 before
// writing anything.

#include "tests/app/cli_util.h"

#include <regex>

namespace snell::app {
namespace {

using namespace testing_cli;

/// The #debug lines of anim.pov in a run's stdout.
std::vector<std::string> DebugLines(const std::string& out) {
    std::vector<std::string> lines;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("clock=", 0) == 0) lines.push_back(line);
    return lines;
}

TEST_F(Cli, AnimationWritesNumberedFramesWithTheirClocks) {
    Outcome r = Run({"render", Data("anim.pov"), "-w", "16", "-h", "12", "--final-frame", "12",
                     "--start-frame", "9", "--end-frame", "11", "-o", At("out/a.png")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> lines = DebugLines(r.out);
    ASSERT_EQ(lines.size(), 3u) << r.out;
    EXPECT_EQ(lines[0], "clock=0.7273 delta=0.0909 on=1 frame=9 first=1 last=12 from=0.00 to=1.00");
    EXPECT_EQ(lines[2], "clock=0.9091 delta=0.0909 on=1 frame=11 first=1 last=12 from=0.00 to=1.00");
    for (const char* name : {"a09.png", "a10.png", "a11.png"})
        EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
    EXPECT_FALSE(fs::exists(dir / "out" / "a12.png"));
    EXPECT_FALSE(fs::exists(dir / "out" / "a.png"));
    // The clock moved the sphere: the frames differ.
    EXPECT_NE(Slurp(At("out/a09.png")), Slurp(At("out/a10.png")));
}

TEST_F(Cli, PovRayCommandLineAnimatesLikePovRay) {
    // +KFF4 +KC: four frames, clock 0 .. 0.75, final_frame 5; default names <scene><n>.png.
    Outcome r = Run({Data("anim.pov"), "+W8", "+H6", "+KFF4", "+KC", "-D"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::vector<std::string> lines = DebugLines(r.out);
    ASSERT_EQ(lines.size(), 4u) << r.out;
    EXPECT_EQ(lines[3], "clock=0.7500 delta=0.2500 on=1 frame=4 first=1 last=5 from=0.00 to=1.00");
    for (const char* name : {"anim1.png", "anim2.png", "anim3.png", "anim4.png"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    // +K alone is the external loop: clock and clock_on set, no frame numbers, one image.
    Outcome k = Run({Data("anim.pov"), "+W8", "+H6", "+K0.25", "+Ok.png"});
    ASSERT_EQ(k.exitCode, 0) << k.err;
    ASSERT_EQ(DebugLines(k.out).size(), 1u);
    EXPECT_EQ(DebugLines(k.out)[0],
              "clock=0.2500 delta=0.0000 on=1 frame=0 first=0 last=0 from=0.00 to=0.00");
    EXPECT_TRUE(fs::exists(dir / "k.png"));
}

TEST_F(Cli, FailedFrameStopsAndKeepsTheFramesBefore) {
    std::ofstream(At("f3.png")) << "an older frame 3";
    Outcome r = Run({"render", Data("anim.pov"), "-w", "8", "-h", "6", "--final-frame", "5",
                     "--declare", "FailAt=3", "-o", At("f.png")});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("frame failed on purpose"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("frame 3 (3 of 5) failed"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(At("f1.png")));
    EXPECT_TRUE(fs::exists(At("f2.png")));
    EXPECT_EQ(Slurp(At("f3.png")), "an older frame 3") << "a failed frame destroyed a file";
    EXPECT_FALSE(fs::exists(At("f4.png")));
}

TEST_F(Cli, IniFileOnTheCommandLineAndThroughRenderIni) {
    std::ofstream(At("anim.ini")) << "; test\nInput_File_Name=" << Data("anim.pov")
                                  << "\nWidth=12\nHeight=9\nOutput_File_Name=" << At("i.png")
                                  << "\nAntialias=on\nAntialias_Threshold=0.1\n"
                                     "Bogus_Key=1\n[Two]\nInitial_Frame=1\nFinal_Frame=2\n";
    Outcome plain = Run({At("anim.ini")});
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    EXPECT_EQ(Load(At("i.png")).width, 12);
    EXPECT_NE(plain.err.find("anim.ini:8: warning: unknown POV-Ray option 'Bogus_Key'"),
              std::string::npos)
        << plain.err;
    // A later +O wins over the .ini's Output_File_Name, an earlier one does not (POV-Ray).
    Outcome later = Run({At("anim.ini[two]"), "+O" + At("later.png")});
    ASSERT_EQ(later.exitCode, 0) << later.err;
    EXPECT_TRUE(fs::exists(At("later1.png")));
    EXPECT_TRUE(fs::exists(At("later2.png")));
    Outcome earlier = Run({"+O" + At("early.png"), At("anim.ini")});
    ASSERT_EQ(earlier.exitCode, 0) << earlier.err;
    EXPECT_FALSE(fs::exists(At("early.png")));
    // render --ini, with the command line's size after it winning.
    Outcome ini = Run({"render", "--ini", At("anim.ini[Two]"), "-w", "10", "-o", At("r.png")});
    ASSERT_EQ(ini.exitCode, 0) << ini.err;
    EXPECT_EQ(Load(At("r2.png")).width, 10);
    EXPECT_EQ(Load(At("r2.png")).height, 9);
}

TEST_F(Cli, BadAnimationAndIniInputExitsWith2AndWritesNothing) {
    std::ofstream(At("s.ini")) << "Input_File_Name=" << Data("anim.pov") << "\n[A]\nWidth=8\n";
    const std::vector<std::vector<std::string>> bad = {
        {"render", Data("anim.pov"), "--final-frame", "10", "--start-frame", "20"},
        {"render", Data("anim.pov"), "--final-frame", "10", "--start-frame", "4",
         "--end-frame", "2"},
        {"render", Data("anim.pov"), "--start-frame", "2"},
        {"render", Data("anim.pov"), "--frame-step", "0", "--final-frame", "3"},
        {At("s.ini[Missing]")},
        {"render", "--ini", At("s.ini[Missing]")},
        {"render", "--ini", At("absent.ini")},
        {Data("anim.pov"), "+KFF5", "+SF6"},
    };
    for (const auto& args : bad) {
        Outcome r = Run(args);
        std::string line;
        for (const std::string& a : args) line += a + " ";
        EXPECT_EQ(r.exitCode, 2) << line << "\n" << r.err;
        EXPECT_NE(r.err.find("error"), std::string::npos) << line << "\n" << r.err;
        std::size_t files = 0;
        for (const auto& entry : fs::directory_iterator(dir))
            files += entry.path().extension() == ".png" ? 1 : 0;
        EXPECT_EQ(files, 0u) << line;
    }
    Outcome missing = Run({At("s.ini[Missing]")});
    EXPECT_NE(missing.err.find("no section [Missing]"), std::string::npos) << missing.err;
    Outcome outside = Run({Data("anim.pov"), "+KFF5", "+SF6"});
    EXPECT_NE(outside.err.find("6-5 is outside the animation's frames 1-5"), std::string::npos)
        << outside.err;
}

}  // namespace
}  // namespace snell::app
