// #include: search path, scoping, cycles, depth, caching, errors inside included files.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Include, SearchesSceneFolderThenLibraryPathsThenStdlib) {
    TempDir t;
    t.Write("scene/here.inc", "#declare Where = \"scene\";\n");
    t.Write("lib/here.inc", "#declare Where = \"lib\";\n");
    t.Write("lib/lib_only.inc", "#declare Where2 = \"lib\";\n");
    t.Write("std/lib_only.inc", "#declare Where2 = \"std\";\n");
    t.Write("std/std_only.inc", "#declare Where3 = \"std\";\n");
    auto main =
        t.Write("scene/main.pov",
                "#include \"here.inc\"\n#include \"lib_only.inc\"\n#include \"std_only.inc\"\n"
                "#debug concat(Where, \" \", Where2, \" \", Where3)\n");
    Options o;
    o.libraryPaths = {(t.path / "lib").string()};
    o.stdlibPath = (t.path / "std").string();
    Eval e(OnDisk{main}, o);
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Debug(), "scene lib std");
}

TEST(Include, NestedIncludesAreRelativeToTheIncludingFile) {
    TempDir t;
    t.Write("sub/a.inc", "#include \"b.inc\"\n");
    t.Write("sub/b.inc", "#declare B = 2;\n");
    auto main = t.Write("main.pov", "#include \"sub/a.inc\"\n#debug str(B, 0, 0)\n");
    Eval e(OnDisk{main}, {});
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Debug(), "2");
}

TEST(Include, LocalsStayInTheIncludedFile) {
    TempDir t;
    t.Write("shapes.inc",
            "#declare Ball = sphere { <0, 1, 0>, 0.5 }\n#local Hidden = 42;\n"
            "#declare Visible = 7;\n");
    auto main = t.Write("main.pov",
                        "#include \"shapes.inc\"\nobject { Ball translate x }\n"
                        "#ifdef (Hidden) #debug \"leak \" #end\n"
                        "#debug str(Visible, 0, 0)\n");
    Eval e(OnDisk{main}, {});
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Debug(), "7");
    EXPECT_EQ(e.scene->objects.size(), 1u);
}

TEST(Include, EachFileIsParsedOnce) {
    TempDir t;
    t.Write("count.inc", "#declare Count = Count + 1;\n");
    auto main = t.Write("main.pov",
                        "#declare Count = 0;\n#include \"count.inc\"\n"
                        "#include \"count.inc\"\n#include \"./count.inc\"\n"
                        "#debug str(Count, 0, 0)\n");
    Eval e(OnDisk{main}, {});
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Debug(), "3");
    EXPECT_EQ(e.sources.FileCount(), 2u);  // main.pov and one count.inc
}

TEST(Include, CycleIsAnErrorWithTheIncludeChain) {
    TempDir t;
    t.Write("a.inc", "#include \"b.inc\"\n");
    t.Write("b.inc", "#include \"a.inc\"\n");
    auto main = t.Write("main.pov", "#include \"a.inc\"\n");
    Eval e(OnDisk{main}, {});
    EXPECT_FALSE(e.Ok());
    std::string dir = t.path.string();
    EXPECT_EQ(e.Messages(),
              dir +
                  "/b.inc:1:10: error: #include cycle: 'a.inc' is already being included\n"
                  " #include \"a.inc\"\n"
                  "          ^~~~~~~\n" +
                  dir +
                  "/a.inc:1:1: note: in file included from here\n"
                  " #include \"b.inc\"\n"
                  " ^~~~~~~~\n" +
                  dir +
                  "/main.pov:1:1: note: in file included from here\n"
                  " #include \"a.inc\"\n"
                  " ^~~~~~~~\n");
}

TEST(Include, NestingDepthIsLimited) {
    TempDir t;
    for (int i = 0; i < 14; ++i)
        t.Write("f" + std::to_string(i) + ".inc",
                "#include \"f" + std::to_string(i + 1) + ".inc\"\n");
    t.Write("f14.inc", "#declare Deep = 1;\n");
    auto main = t.Write("main.pov", "#include \"f0.inc\"\n");
    Eval e(OnDisk{main}, {});
    EXPECT_FALSE(e.Ok());
    EXPECT_NE(e.Headlines().find("error: #include nested more than 10 files deep"),
              std::string::npos)
        << e.Headlines();
}

TEST(Include, MissingFileIsReportedAndEvaluationGoesOn) {
    TempDir t;
    auto main = t.Write("main.pov", "#include \"nope.inc\"\n#declare A = 1 / 0;\n");
    Options o;
    o.stdlibPath = (t.path / "std").string();
    Eval e(OnDisk{main}, o);
    std::string dir = t.path.string();
    EXPECT_EQ(
        e.Messages(),
        dir +
            "/main.pov:1:10: error: cannot find include file 'nope.inc'\n"
            " #include \"nope.inc\"\n"
            "          ^~~~~~~~~~\n" +
            dir +
            "/main.pov:1:10: note: searched the including file's folder, the current folder and snell's stdlib\n" +
            dir +
            "/main.pov:2:18: error: division by zero\n"
            " #declare A = 1 / 0;\n"
            "                  ^\n");
}

TEST(Include, ErrorsInsideShowWhereTheFileWasIncluded) {
    TempDir t;
    t.Write("bad.inc", "#declare Fine = 1;\n#declare Broken = Fine / 0;\n");
    auto main = t.Write("main.pov", "#include \"bad.inc\"\n");
    Eval e(OnDisk{main}, {});
    std::string dir = t.path.string();
    EXPECT_EQ(e.Messages(), dir +
                                "/bad.inc:2:26: error: division by zero\n"
                                " #declare Broken = Fine / 0;\n"
                                "                          ^\n" +
                                dir +
                                "/main.pov:1:1: note: in file included from here\n"
                                " #include \"bad.inc\"\n"
                                " ^~~~~~~~\n");
}

TEST(Include, FileNameMustBeAString) {
    Eval e("#include 5\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:10: error: #include needs a file name string, not a float\n");
}

TEST(Include, StdlibFilesIncludeCleanly) {
    Options o;
    o.stdlibPath = SNELL_STDLIB_DIR;
    Eval e(
        "#include \"colors.inc\"\n#include \"finish.inc\"\n#include \"glass.inc\"\n"
        "#include \"metals.inc\"\n#include \"textures.inc\"\n#include \"ior.inc\"\n"
        "sphere { 0, 1 texture { pigment { color Clear } finish { F_Glass1 } } interior { I_Glass1 "
        "} }\n"
        "sphere { x * 2, 1 pigment { P_Chrome1 } finish { F_MetalA } }\n"
        "#debug str(Gray50.red, 0, 2)\n",
        o);
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.diags.WarningCount(), 0u) << e.Messages();
    EXPECT_EQ(e.Debug(), "0.50");
}

}  // namespace
}  // namespace snell::interp::testing
