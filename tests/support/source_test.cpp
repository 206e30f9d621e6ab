#include "support/source.h"

#include <gtest/gtest.h>

#include "support/spelling.h"

namespace snell::support {
namespace {

TEST(SourceManager, PositionsCountLinesAndCodePoints) {
    SourceManager sources;
    FileId f = sources.AddBuffer("a.scene", "ab\ncd\n\xC3\xA9x\n");
    EXPECT_EQ(sources.Position(f, 0).line, 1u);
    EXPECT_EQ(sources.Position(f, 0).column, 1u);
    EXPECT_EQ(sources.Position(f, 4).line, 2u);
    EXPECT_EQ(sources.Position(f, 4).column, 2u);
    // 'x' follows a two-byte code point: column 2, not 3.
    EXPECT_EQ(sources.Position(f, 8).line, 3u);
    EXPECT_EQ(sources.Position(f, 8).column, 2u);
    EXPECT_EQ(sources.LineText(f, 2), "cd");
}

TEST(SourceManager, CarriageReturnsEndLines) {
    SourceManager sources;
    FileId f = sources.AddBuffer("crlf", "a\r\nb\rc");
    EXPECT_EQ(sources.LineText(f, 1), "a");
    EXPECT_EQ(sources.LineText(f, 2), "b");
    EXPECT_EQ(sources.LineText(f, 3), "c");
    EXPECT_EQ(sources.Position(f, 5).line, 3u);
}

TEST(SourceManager, OffsetsPastTheEndClamp) {
    SourceManager sources;
    FileId f = sources.AddBuffer("x", "abc");
    LineColumn p = sources.Position(f, 1000);
    EXPECT_EQ(p.line, 1u);
    EXPECT_EQ(p.column, 4u);
    EXPECT_EQ(sources.Position(0, 3).line, 0u);
    EXPECT_TRUE(sources.LineText(f, 9).empty());
}

TEST(SourceManager, MissingFileReportsError) {
    SourceManager sources;
    std::string error;
    EXPECT_EQ(sources.Load("/nonexistent/file.pov", {}, &error), 0u);
    EXPECT_EQ(error, "cannot open file '/nonexistent/file.pov'");
}

TEST(SourceRange, MergeCoversBoth) {
    SourceRange a{1, 5, 7}, b{1, 2, 3};
    EXPECT_EQ(a.Merge(b), (SourceRange{1, 2, 7}));
    EXPECT_EQ(SourceRange{}.Merge(b), b);
}

TEST(Spelling, SuggestsCloseWordsOnly) {
    std::vector<std::string_view> words{"pigment", "finish", "texture", "translate"};
    EXPECT_EQ(ClosestMatch("pigmnet", words), "pigment");
    EXPECT_EQ(ClosestMatch("texure", words), "texture");
    EXPECT_EQ(ClosestMatch("banana", words), "");
    EXPECT_EQ(EditDistance("ab", "ba"), 1u);
    EXPECT_EQ(EditDistance("", "abc"), 3u);
}

}  // namespace
}  // namespace snell::support
