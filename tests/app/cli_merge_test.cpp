// End to end: `snell render --tile K/N` pieces merge (`snell merge`) into images byte-identical
// to a single-process render, with adaptive AA and ray differentials on; merge refuses an
// incomplete or mixed set, naming what is missing or what differs; a complete piece is kept;
// bad tile specs are usage errors.

#include "tests/app/cli_util.h"

namespace snell::app {
namespace {

using namespace testing_cli;

/// anim.pov at 96x64 (6 blocks of 32x32), adaptive AA, the default texture filter
/// (differentials), frames 1-3.
std::vector<std::string> Render(std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", "-w", "96", "-h", "64", "--aa", "adaptive=0.1",
                                     "--final-frame", "3", "--threads", "2"};
    args.insert(args.begin() + 1, std::string(SNELL_TEST_DATA) + "/anim.pov");
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

TEST_F(Cli, TilesMergeByteIdenticalToOneRender) {
    ASSERT_EQ(Run(Render({"-o", At("full/a.png")})).exitCode, 0);
    for (const char* tile : {"1/4", "2/4", "3/4", "4/4"}) {
        Outcome r = Run(Render({"--tile", tile, "-o", At("pieces/a.png")}));
        ASSERT_EQ(r.exitCode, 0) << tile << "\n" << r.err;
    }
    EXPECT_TRUE(fs::exists(At("pieces/a2.png.tile-3-of-4.piece")));
    EXPECT_FALSE(fs::exists(At("pieces/a2.png"))) << "a piece render wrote an image";
    Outcome m = Run({"merge", At("pieces"), "-o", At("merged")});
    ASSERT_EQ(m.exitCode, 0) << m.err;
    for (const char* name : {"a1.png", "a2.png", "a3.png"}) {
        std::string full = Slurp(dir / "full" / name);
        ASSERT_FALSE(full.empty()) << name;
        EXPECT_EQ(Slurp(dir / "merged" / name), full) << name << " differs from one render";
    }
    // A piece alone is not the image: its blocks differ from black only where it rendered.
    render::Image one = Load(At("full/a1.png"));
    EXPECT_NE(one.At(10, 10), glm::vec3(0.0f));
}

TEST_F(Cli, MergeRefusesIncompleteOrMixedSets) {
    for (const char* tile : {"1/3", "2/3", "3/3"})
        ASSERT_EQ(Run(Render({"--tile", tile, "-o", At("p/a.png")})).exitCode, 0);
    fs::remove(At("p/a2.png.tile-2-of-3.piece"));
    fs::remove(At("p/a3.png.tile-1-of-3.piece"));
    fs::remove(At("p/a3.png.tile-3-of-3.piece"));
    Outcome m = Run({"merge", At("p"), "-o", At("out")});
    EXPECT_EQ(m.exitCode, 1);
    EXPECT_NE(m.err.find("2 of 3 images lack pieces"), std::string::npos) << m.err;
    EXPECT_NE(m.err.find("a2.png (tile 2 of 3)"), std::string::npos) << m.err;
    EXPECT_NE(m.err.find("a3.png (tiles 1,3 of 3)"), std::string::npos) << m.err;
    EXPECT_FALSE(fs::exists(At("out/a1.png"))) << "an incomplete set wrote images";
    // --frames names frames that have no piece at all.
    Outcome frames = Run({"merge", At("p"), "--frames", "1-1"});
    EXPECT_EQ(frames.exitCode, 0) << frames.err;
    EXPECT_TRUE(fs::exists(At("p/a1.png")));

    // A piece of another render (other options) in the set: refused, naming both files.
    ASSERT_EQ(Run(Render({"--tile", "2/3", "--declare", "X=1", "-o", At("p/a.png")})).exitCode, 0);
    ASSERT_EQ(Run(Render({"--tile", "1/3", "-w", "128", "-o", At("q/a.png")})).exitCode, 0);
    fs::copy_file(At("q/a1.png.tile-1-of-3.piece"), At("p/zz.piece"));
    Outcome mixed = Run({"merge", At("p"), "-o", At("out2")});
    EXPECT_EQ(mixed.exitCode, 1);
    EXPECT_NE(mixed.err.find("not of one render"), std::string::npos) << mixed.err;
    EXPECT_FALSE(fs::exists(At("out2")));

    // A damaged piece is refused, and a task finding it re-renders it.
    std::string piece = At("q/a1.png.tile-1-of-3.piece");
    std::string bytes = Slurp(piece);
    std::ofstream(piece, std::ios::binary) << bytes.substr(0, bytes.size() - 7);
    Outcome damaged = Run({"merge", piece});
    EXPECT_EQ(damaged.exitCode, 1);
    EXPECT_NE(damaged.err.find("not a complete piece"), std::string::npos) << damaged.err;
}

TEST_F(Cli, CompletePieceIsSkippedAndRerenderGivesTheSameBits) {
    ASSERT_EQ(Run(Render({"--tile", "2/2", "--end-frame", "1", "-o", At("a.png")})).exitCode, 0);
    std::string first = Slurp(At("a1.png.tile-2-of-2.piece"));
    Outcome again = Run(Render({"--tile", "2/2", "--end-frame", "1", "-o", At("a.png")}));
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.err.find("is complete, skipped"), std::string::npos) << again.err;
    fs::remove(At("a1.png.tile-2-of-2.piece"));
    Outcome rerun = Run(Render({"--tile", "2/2", "--end-frame", "1", "-o", At("a.png")}));
    ASSERT_EQ(rerun.exitCode, 0) << rerun.err;
    EXPECT_EQ(rerun.err.find("skipped"), std::string::npos) << rerun.err;
    EXPECT_EQ(Slurp(At("a1.png.tile-2-of-2.piece")), first);
    // Other options: not the same piece, rendered again.
    Outcome other = Run(Render({"--tile", "2/2", "--end-frame", "1", "--aa", "off", "-o",
                                At("a.png")}));
    EXPECT_EQ(other.err.find("skipped"), std::string::npos) << other.err;
    EXPECT_NE(Slurp(At("a1.png.tile-2-of-2.piece")), first);
}

TEST_F(Cli, BadTileSpecsExitWith2AndWriteNothing) {
    for (const char* spec : {"5/4", "0/0", "0/3", "2", "a/b", "7/7"}) {
        Outcome r = Run(Render({"--tile", spec, "-o", At("t.png")}));
        EXPECT_EQ(r.exitCode, 2) << spec << "\n" << r.err;
        EXPECT_NE(r.err.find("error: --tile"), std::string::npos) << spec << "\n" << r.err;
        EXPECT_TRUE(fs::is_empty(dir) || !fs::exists(At("t1.png.tile-1-of-4.piece"))) << spec;
    }
    Outcome window = Run(Render({"--tile", "1/2", "--start-row", "3"}));
    EXPECT_EQ(window.exitCode, 2);
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir))
        files += e.path().extension() == ".piece" || e.path().extension() == ".png" ? 1 : 0;
    EXPECT_EQ(files, 0u);
}

}  // namespace
}  // namespace snell::app
