#include "support/diagnostics.h"

#include <sstream>

#include <gtest/gtest.h>

namespace snell::support {
namespace {

TEST(Diagnostics, GnuFormatWithUnderline) {
    SourceManager sources;
    FileId f = sources.AddBuffer("scene.pov", "sphere {\n  pigmnet { Red }\n}\n");
    Diagnostics diags(sources);
    Diagnostic d{Severity::Error, {f, 11, 18}, "unknown keyword 'pigmnet'", {}};
    d.Note({}, "did you mean 'pigment'?");
    diags.Report(d);
    ASSERT_EQ(diags.All().size(), 1u);
    EXPECT_EQ(diags.Format(diags.All()[0]),
              "scene.pov:2:3: error: unknown keyword 'pigmnet'\n"
              "   pigmnet { Red }\n"
              "   ^~~~~~~\n"
              "scene.pov:2:3: note: did you mean 'pigment'?\n");
    EXPECT_EQ(diags.ErrorCount(), 1u);
}

TEST(Diagnostics, FoldHoldsRepeatsAndCountsIterations) {
    SourceManager sources;
    FileId f = sources.AddBuffer("loop.pov", "A B C\n");
    std::ostringstream out;
    Diagnostics diags(sources, &out);
    diags.BeginFold();
    for (int i = 0; i < 3; ++i) {
        if (i > 0) diags.NextIteration();
        diags.Error({f, 0, 1}, "every time");
        if (i == 2) diags.Error({f, 2, 3}, "once");
        diags.BeginFold();  // an inner loop: its two repeats count once per outer iteration
        diags.Error({f, 4, 5}, "inner");
        diags.Error({f, 4, 5}, "inner");
        diags.EndFold();
    }
    EXPECT_EQ(out.str(), "");  // held until the outermost loop ends
    diags.EndFold();
    ASSERT_EQ(diags.All().size(), 3u);
    EXPECT_EQ(diags.All()[0].message, "every time (in each of 3 iterations)");
    EXPECT_EQ(diags.All()[1].message, "inner (in each of 3 iterations)");
    EXPECT_EQ(diags.All()[2].message, "once");
    EXPECT_EQ(diags.ErrorCount(), 3u);  // repeats do not count against the error limit
    EXPECT_FALSE(diags.ShouldStop());
}

TEST(Diagnostics, FoldStopsALoopThatOnlyRepeats) {
    SourceManager sources;
    FileId f = sources.AddBuffer("loop.pov", "A\n");
    Diagnostics diags(sources);
    diags.BeginFold();
    std::size_t iterations = 1;
    while (!diags.ShouldStop()) {
        diags.Error({f, 0, 1}, "again");
        diags.NextIteration();
        ++iterations;
        ASSERT_LT(iterations, 10 * Diagnostics::kRepeatLimit);
    }
    diags.EndAllFolds();
    ASSERT_EQ(diags.All().size(), 1u);
    EXPECT_NE(diags.All()[0].message.find("then the loop was stopped"), std::string::npos);
}

TEST(Diagnostics, TabsKeepUnderlineAligned) {
    SourceManager sources;
    FileId f = sources.AddBuffer("t.pov", "\tbox { 1 }\n");
    Diagnostics diags(sources);
    diags.Warning({f, 1, 4}, "w");
    EXPECT_EQ(diags.Format(diags.All()[0]), "t.pov:1:2: warning: w\n \tbox { 1 }\n \t^~~\n");
}

TEST(Diagnostics, IncludeStackBecomesNotes) {
    SourceManager sources;
    FileId main = sources.AddBuffer("main.pov", "#include \"inc.inc\"\n");
    FileId inc = sources.AddBuffer("inc.inc", "oops\n", {main, 9, 18});
    Diagnostics diags(sources);
    diags.Error({inc, 0, 4}, "bad");
    EXPECT_EQ(diags.Format(diags.All()[0]),
              "inc.inc:1:1: error: bad\n"
              " oops\n"
              " ^~~~\n"
              "main.pov:1:10: note: in file included from here\n"
              " #include \"inc.inc\"\n"
              "          ^~~~~~~~~\n");
}

TEST(Diagnostics, EmptyRangeAtEndOfFileStillUnderlines) {
    SourceManager sources;
    FileId f = sources.AddBuffer("e.pov", "sphere {");
    Diagnostics diags(sources);
    diags.Error({f, 8, 8}, "expected '}'");
    EXPECT_EQ(diags.Format(diags.All()[0]), "e.pov:1:9: error: expected '}'\n sphere {\n         ^\n");
}

TEST(Diagnostics, ErrorLimitStopsPrinting) {
    SourceManager sources;
    FileId f = sources.AddBuffer("x", "a\n");
    std::ostringstream out;
    Diagnostics diags(sources, &out);
    diags.SetErrorLimit(2);
    for (int i = 0; i < 5; ++i) diags.Error({f, 0, 1}, "e");
    EXPECT_TRUE(diags.ShouldStop());
    EXPECT_EQ(diags.ErrorCount(), 5u);
    EXPECT_EQ(diags.All().size(), 2u);
    EXPECT_NE(out.str().find("too many errors emitted (2)"), std::string::npos);
}

TEST(Diagnostics, BinaryBytesArePrintedSafely) {
    SourceManager sources;
    FileId f = sources.AddBuffer("b", std::string("a\x01\x7f" "b", 4));
    Diagnostics diags(sources);
    diags.Error({f, 1, 2}, "stray byte");
    EXPECT_EQ(diags.Format(diags.All()[0]), "b:1:2: error: stray byte\n a??b\n  ^\n");
}

TEST(Diagnostics, NoLocationUsesProgramName) {
    SourceManager sources;
    Diagnostics diags(sources);
    diags.Error({}, "cannot open file 'x'");
    EXPECT_EQ(diags.Format(diags.All()[0]), "snell: error: cannot open file 'x'\n");
}

}  // namespace
}  // namespace snell::support
