#include <gtest/gtest.h>

#include "grammar_test_util.h"

namespace snell::grammar::testing {
namespace {

TEST(Parser, SphereExampleFromTheContract) {
    EXPECT_EQ(DumpClean("sphere { <0,0,0>, 1 translate x*2 texture { T } }"),
              "1:1 Block sphere\n"
              "  1:10 Vector\n"
              "    1:11 Number 0\n"
              "    1:13 Number 0\n"
              "    1:15 Number 0\n"
              "  1:19 Number 1\n"
              "  1:21 Keyword translate\n"
              "  1:31 Binary *\n"
              "    1:31 Ident x\n"
              "    1:33 Number 2\n"
              "  1:35 Block texture\n"
              "    1:45 Ident T\n");
}

TEST(Parser, EmptyFileHasNoItems) {
    Parsed p("");
    EXPECT_TRUE(p.file->items.empty());
    EXPECT_EQ(p.diags.ErrorCount(), 0u);
    Parsed q("  // only a comment\n/* and another */\n");
    EXPECT_TRUE(q.file->items.empty());
    EXPECT_EQ(q.diags.ErrorCount(), 0u);
}

TEST(Parser, MultiplicationBindsTighterThanAddition) {
    EXPECT_EQ(DumpClean("1+2*3"),
              "1:1 Binary +\n"
              "  1:1 Number 1\n"
              "  1:3 Binary *\n"
              "    1:3 Number 2\n"
              "    1:5 Number 3\n");
}

TEST(Parser, UnaryMinusBindsTighterThanMultiplication) {
    EXPECT_EQ(DumpClean("-2*3"),
              "1:1 Binary *\n"
              "  1:1 Unary -\n"
              "    1:2 Number 2\n"
              "  1:4 Number 3\n");
}

TEST(Parser, RelationalOperatorsShareOneLeftAssociativeLevel) {
    EXPECT_EQ(DumpClean("#declare R = a<b=c;"),
              "1:1 Declare R\n"
              "  1:14 Binary =\n"
              "    1:14 Binary <\n"
              "      1:14 Ident a\n"
              "      1:16 Ident b\n"
              "    1:18 Ident c\n");
}

TEST(Parser, TernaryIsLowestAndRightAssociative) {
    EXPECT_EQ(DumpClean("a | b ? 1 : c ? 2 : 3"),
              "1:1 Ternary\n"
              "  1:1 Binary |\n"
              "    1:1 Ident a\n"
              "    1:5 Ident b\n"
              "  1:9 Number 1\n"
              "  1:13 Ternary\n"
              "    1:13 Ident c\n"
              "    1:17 Number 2\n"
              "    1:21 Number 3\n");
}

}  // namespace
}  // namespace snell::grammar::testing
