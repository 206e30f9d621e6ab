// What a newcomer meets first: --version, help, -h, -o into a new folder, the texture-filter
// note, and `make install`'s layout (an installed binary finds its stdlib).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct Output {
    int status = -1;
    std::string out;  ///< stdout and stderr
};

Output Shell(const std::string& command) {
    Output o;
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return o;
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) o.out.append(buf, n);
    int status = pclose(p);
    o.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return o;
}

const std::string kSnell = SNELL_BINARY;

class Newcomer : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = fs::temp_directory_path() / ("snell-newcomer-" + std::to_string(getpid()));
        fs::create_directories(dir);
        checker = dir / "checker.pov";
        std::ofstream(checker) << "camera { location <0, 2, -3> look_at 0 }\n"
                                  "light_source { <2, 4, -3> rgb 1 }\n"
                                  "plane { y, 0 pigment { checker rgb 1 rgb 0 } }\n";
        solid = dir / "solid.pov";
        std::ofstream(solid) << "#include \"colors.inc\"\n"
                                "camera { location <0, 2, -3> look_at 0 }\n"
                                "light_source { <2, 4, -3> rgb 1 }\n"
                                "sphere { 0, 1 pigment { Red } }\n";
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir, checker, solid;
};

TEST_F(Newcomer, VersionAndHelp) {
    Output v = Shell(kSnell + " --version");
    EXPECT_EQ(v.status, 0);
    EXPECT_EQ(v.out.rfind("snell ", 0), 0u) << v.out;
    EXPECT_NE(v.out.find("stdlib: "), std::string::npos);
    Output h = Shell(kSnell + " help");
    EXPECT_EQ(h.status, 0);
    for (const char* command : {"render", "trace-pixel", "compare", "help"})
        EXPECT_NE(h.out.find(command), std::string::npos) << command;
    Output k = Shell(kSnell + " help fresnel");
    EXPECT_EQ(k.status, 0);
    EXPECT_NE(k.out.find("schlick_naive"), std::string::npos) << k.out;
    Output r = Shell(kSnell + " help render");
    EXPECT_NE(r.out.find("--texture-filter"), std::string::npos);
    Output bad = Shell(kSnell + " help fresnl");
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.out.find("did you mean 'fresnel'"), std::string::npos) << bad.out;
}

TEST_F(Newcomer, DashHIsTheHeight) {
    Output o = Shell(kSnell + " render " + solid.string() + " -h");
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.out.find("-h is the height; help is --help"), std::string::npos) << o.out;
    // With a value it is the height, as POV-Ray's +H.
    fs::path out = dir / "h.png";
    EXPECT_EQ(Shell(kSnell + " render " + solid.string() + " -w 8 -h 6 -o " + out.string()).status,
              0);
}

TEST_F(Newcomer, OutputFolderIsCreatedAndTheFilterNoteIsSaidOnce) {
    fs::path out = dir / "new" / "deeper" / "x.png";
    Output o = Shell(kSnell + " render " + checker.string() + " -w 16 -h 12 -o " + out.string());
    ASSERT_EQ(o.status, 0) << o.out;
    EXPECT_TRUE(fs::exists(out));
    const std::string note =
        "texture filter: differentials (POV-Ray point-samples; --texture-filter none to match)";
    std::size_t at = o.out.find(note);
    EXPECT_NE(at, std::string::npos) << o.out;
    EXPECT_EQ(o.out.find(note, at + 1), std::string::npos) << "once";
    // Not when the filter was chosen, nor when nothing is filtered.
    Output none = Shell(kSnell + " render " + checker.string() +
                        " -w 16 -h 12 --texture-filter none -o " + out.string());
    EXPECT_EQ(none.out.find("texture filter"), std::string::npos) << none.out;
    Output plain = Shell(kSnell + " render " + solid.string() + " -w 16 -h 12 -o " + out.string());
    EXPECT_EQ(plain.out.find("texture filter"), std::string::npos) << plain.out;
}

TEST_F(Newcomer, InstalledBinaryFindsItsStdlib) {
    fs::path prefix = dir / "prefix";
    Output install = Shell("cmake --install " + std::string(SNELL_BUILD_DIR) + " --prefix " +
                           prefix.string());
    ASSERT_EQ(install.status, 0) << install.out;
    fs::path bin = prefix / "bin" / "snell";
    ASSERT_TRUE(fs::exists(bin));
    EXPECT_TRUE(fs::exists(prefix / "share" / "snell" / "stdlib" / "colors.inc"));
    Output v = Shell("env -u SNELL_STDLIB " + bin.string() + " --version");
    EXPECT_NE(v.out.find("stdlib: " + (prefix / "share" / "snell" / "stdlib").string()),
              std::string::npos)
        << v.out;
    Output check = Shell("env -u SNELL_STDLIB " + bin.string() + " check " + solid.string());
    EXPECT_EQ(check.status, 0) << check.out;
    // EXR goes through the OpenImageIO module installed beside the binary.
    fs::path exr = dir / "x.exr";
    Output render = Shell("env -u SNELL_STDLIB " + bin.string() + " render " + solid.string() +
                          " -w 8 -h 6 -o " + exr.string());
    EXPECT_EQ(render.status, 0) << render.out;
    EXPECT_TRUE(fs::exists(exr));
}

}  // namespace
