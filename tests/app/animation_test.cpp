// The animation loop's frames and clocks (the values Debian's povray 3.7 prints for the same
// switches) and the POV-Ray command-line / .ini translation.

#include "app/animation.h"
#include "app/pov_args.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace snell::app {
namespace {

AnimationPlan Plan(const AnimationOptions& o) {
    AnimationPlan plan;
    std::string error;
    EXPECT_TRUE(PlanAnimation(o, &plan, &error)) << error;
    return plan;
}

std::string PlanError(const AnimationOptions& o) {
    AnimationPlan plan;
    std::string error;
    EXPECT_FALSE(PlanAnimation(o, &plan, &error));
    return error;
}

std::vector<int> Frames(const AnimationPlan& plan) {
    std::vector<int> frames;
    for (const interp::AnimationValues& v : plan.frames) frames.push_back(v.frameNumber);
    return frames;
}

TEST(Animation, NoFinalFrameIsNoLoop) {
    AnimationPlan plan = Plan({});
    EXPECT_FALSE(plan.active);
    EXPECT_TRUE(plan.frames.empty());
}

TEST(Animation, ClockRunsFromInitialToFinalClock) {
    AnimationOptions o;
    o.finalFrame = 3;  // povray +KFF3: clock 0, 0.5, 1; delta 0.5
    AnimationPlan plan = Plan(o);
    ASSERT_TRUE(plan.active);
    EXPECT_EQ(Frames(plan), (std::vector<int>{1, 2, 3}));
    EXPECT_DOUBLE_EQ(plan.frames[1].clock, 0.5);
    EXPECT_DOUBLE_EQ(plan.frames[2].clock, 1.0);
    EXPECT_DOUBLE_EQ(plan.frames[0].clockDelta, 0.5);
    EXPECT_TRUE(plan.frames[0].clockOn);
    EXPECT_EQ(plan.frames[0].initialFrame, 1);
    EXPECT_EQ(plan.frames[0].finalFrame, 3);
    EXPECT_EQ(plan.digits, 1);
    o.initialClock = 2;  // +KI2 +KF4 +KFF3: 2, 3, 4
    o.finalClock = 4;
    plan = Plan(o);
    EXPECT_DOUBLE_EQ(plan.frames[1].clock, 3.0);
    EXPECT_DOUBLE_EQ(plan.frames[0].clockDelta, 1.0);
}

TEST(Animation, CyclicCountsOneFrameMore) {
    AnimationOptions o;
    o.finalFrame = 4;  // povray +KFF4 +KC: clock 0 .. 0.75, delta 0.25, final_frame 5
    o.cyclic = true;
    AnimationPlan plan = Plan(o);
    EXPECT_EQ(Frames(plan), (std::vector<int>{1, 2, 3, 4}));
    EXPECT_DOUBLE_EQ(plan.frames[3].clock, 0.75);
    EXPECT_DOUBLE_EQ(plan.frames[0].clockDelta, 0.25);
    EXPECT_EQ(plan.frames[0].finalFrame, 5);
    o.finalFrame = 9;  // +KFF9 +KC names frames with two digits (final_frame 10)
    EXPECT_EQ(Plan(o).digits, 2);
}

TEST(Animation, SubsetsAndSteps) {
    AnimationOptions o;
    o.initialFrame = 5;  // +KFI5 +KFF12 +SF7 +EF9: clock 2/7, 3/7, 4/7
    o.finalFrame = 12;
    o.startFrame = "7";
    o.endFrame = "9";
    AnimationPlan plan = Plan(o);
    EXPECT_EQ(Frames(plan), (std::vector<int>{7, 8, 9}));
    EXPECT_NEAR(plan.frames[0].clock, 2.0 / 7.0, 1e-15);
    EXPECT_EQ(plan.digits, 2);
    // Fractions: floor(f * frame count), clamped into the animation (+SF0.99 -> 7 here).
    o.startFrame = "0.99";
    o.endFrame = "0.99";
    EXPECT_EQ(Frames(Plan(o)), (std::vector<int>{7}));
    o.startFrame = "0.3";  // floor(2.4) = 2, clamped to 5
    o.endFrame = "";
    EXPECT_EQ(Frames(Plan(o)).front(), 5);
    AnimationOptions s;
    s.finalFrame = 5;  // +KFF5 +STP2: 1, 3, 5
    s.frameStep = 2;
    EXPECT_EQ(Frames(Plan(s)), (std::vector<int>{1, 3, 5}));
    AnimationOptions neg;
    neg.initialFrame = -2;  // POV-Ray clamps it to 0
    neg.finalFrame = 2;
    EXPECT_EQ(Frames(Plan(neg)), (std::vector<int>{0, 1, 2}));
}

TEST(Animation, OneFrameHasTheInitialClock) {
    AnimationOptions o;
    o.finalFrame = 1;  // POV-Ray's clock is NaN here (0/0)
    o.initialClock = 0.25;
    AnimationPlan plan = Plan(o);
    ASSERT_EQ(plan.frames.size(), 1u);
    EXPECT_DOUBLE_EQ(plan.frames[0].clock, 0.25);
    EXPECT_DOUBLE_EQ(plan.frames[0].clockDelta, 0.0);
}

TEST(Animation, BadRangesAreErrors) {
    AnimationOptions o;
    o.finalFrame = 10;
    o.startFrame = "20";
    EXPECT_NE(PlanError(o).find("20-10 is outside the animation's frames 1-10"),
              std::string::npos);
    o.startFrame = "5";
    o.endFrame = "3";
    EXPECT_NE(PlanError(o).find("empty"), std::string::npos);
    o.endFrame = "x";
    EXPECT_NE(PlanError(o).find("'x'"), std::string::npos);
    AnimationOptions still;
    still.startFrame = "2";
    EXPECT_NE(PlanError(still).find("need an animation"), std::string::npos);
}

TEST(Animation, FrameNamesArePaddedBeforeTheExtension) {
    EXPECT_EQ(FrameOutputPath("out/x.png", 7, 3), "out/x007.png");
    EXPECT_EQ(FrameOutputPath("x.exr", 12, 2), "x12.exr");
    EXPECT_EQ(FrameOutputPath("x.png", 123, 2), "x123.png");
}

// ---------------------------------------------------------------- POV-Ray options and .ini

class PovArgs : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = std::filesystem::temp_directory_path() /
              ("snell-povargs-" + std::to_string(getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(dir);
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string Write(const std::string& name, const std::string& text) {
        std::string path = (dir / name).string();
        std::ofstream(path) << text;
        return path;
    }
    bool Translate(const std::vector<std::string>& in) {
        out = {"render"};
        notes.clear();
        error.clear();
        return TranslatePovArguments(in, out, error, notes);
    }
    std::string Joined() const {
        std::string s;
        for (const std::string& a : out) s += (s.empty() ? "" : " ") + a;
        return s;
    }

    std::filesystem::path dir;
    std::vector<std::string> out;
    std::vector<std::string> notes;
    std::string error;
};

TEST_F(PovArgs, AnimationSwitches) {
    ASSERT_TRUE(Translate({"s.pov", "+KFI2", "+KFF20", "+KI0.5", "+KF2", "+KC", "+SF3", "+EF0.5",
                           "+STP2", "+K0.7", "-KC"}));
    EXPECT_EQ(Joined(),
              "render s.pov --initial-frame 2 --final-frame 20 --initial-clock 0.5 "
              "--final-clock 2 --cyclic --start-frame 3 --end-frame 0.5 --frame-step 2 "
              "--clock 0.7 --cyclic=false");
}

TEST_F(PovArgs, IniSectionsKeysSwitchLinesAndUnknownKeys) {
    std::string ini = Write("a.ini",
                            "; a comment\n"
                            "Input_File_Name = \"my scene.pov\"\n"
                            "Width=80\n"
                            "Pause_When_Done=off\n"
                            "Bogus_Key=3\n"
                            "[Low]\n"
                            "+W40 +H30 +kff20 +kc declare=fp=0 ; switches and a key\n"
                            "[High]\n"
                            "Width=640\n");
    ASSERT_TRUE(Translate({ini + "[low]", "+W50"})) << error;
    EXPECT_EQ(Joined(),
              "render my scene.pov -w 80 -w 40 -h 30 --final-frame 20 --cyclic --declare fp=0 "
              "-w 50");
    ASSERT_EQ(notes.size(), 2u);
    EXPECT_EQ(notes[0], ini + ":4: note: ignored POV-Ray option 'Pause_When_Done=off'");
    EXPECT_EQ(notes[1], ini + ":5: warning: unknown POV-Ray option 'Bogus_Key', ignored");
    // Without a section only the unlabelled part is read.
    ASSERT_TRUE(Translate({ini}));
    EXPECT_EQ(Joined(), "render my scene.pov -w 80");
}

TEST_F(PovArgs, IniErrors) {
    std::string ini = Write("b.ini", "Width=8\n[Low]\nWidth=4\n");
    EXPECT_FALSE(Translate({ini + "[Nope]"}));
    EXPECT_EQ(error, "no section [Nope] in '" + ini + "' (it has: Low)");
    EXPECT_FALSE(Translate({(dir / "absent.ini").string()}));
    EXPECT_NE(error.find("cannot open .ini file"), std::string::npos);
    std::string bad = Write("c.ini", "Width=8\n+Zap\n");
    EXPECT_FALSE(Translate({bad}));
    EXPECT_EQ(error, bad + ":2: unknown POV-Ray option '+Zap'");
    std::string loop = (dir / "loop.ini").string();
    Write("loop.ini", loop + "\n");  // includes itself
    EXPECT_FALSE(Translate({loop}));
    EXPECT_NE(error.find("too deeply nested"), std::string::npos);
}

TEST_F(PovArgs, RenderIniOptionIsExpandedWhereItStands) {
    std::string ini = Write("d.ini", "Input_File_Name=x.pov\nWidth=8\n[S]\nHeight=6\n");
    std::vector<std::string> args = {"render", "-w", "4", "--ini", ini + "[S]", "-h", "3"};
    std::vector<std::string> messages;
    ASSERT_TRUE(ExpandIniOptions(args, error, messages)) << error;
    EXPECT_EQ(args, (std::vector<std::string>{"render", "-w", "4", "x.pov", "-w", "8", "-h",
                                              "6", "-h", "3"}));
    args = {"render", "--ini=" + ini + "[T]"};
    EXPECT_FALSE(ExpandIniOptions(args, error, messages));
    EXPECT_NE(error.find("no section [T]"), std::string::npos);
    args = {"check", "--ini", "whatever"};  // only render reads .ini files
    EXPECT_TRUE(ExpandIniOptions(args, error, messages));
    EXPECT_EQ(args.size(), 3u);
}

}  // namespace
}  // namespace snell::app
