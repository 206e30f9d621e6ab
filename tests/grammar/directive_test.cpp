// Every directive, at top level and inside blocks.

#include "grammar_test_util.h"

#include <gtest/gtest.h>

namespace snell::grammar::testing {
namespace {

TEST(Directives, DeclareAndLocal) {
    EXPECT_EQ(DumpClean("#declare A = 1;\n#local B = A * 2"),
              "1:1 Declare A\n"
              "  1:14 Number 1\n"
              "2:1 Local B\n"
              "  2:12 Binary *\n"
              "    2:12 Ident A\n"
              "    2:16 Number 2\n");
    Parsed p("#local B = 2;");
    const Item& item = p.file->items.at(0);
    EXPECT_TRUE(item.isLocal);
    EXPECT_EQ(item.name, "B");
    EXPECT_EQ(item.range, (support::SourceRange{p.id, 0, 6}));
    EXPECT_EQ(item.nameRange, (support::SourceRange{p.id, 7, 8}));
}

TEST(Directives, DeclareOfABlockNeedsNoSemicolon) {
    EXPECT_EQ(DumpClean("#declare S = sphere { 0, 1 }\n#declare T = texture { pigment { P } }"),
              "1:1 Declare S\n"
              "  1:14 Block sphere\n"
              "    1:23 Number 0\n"
              "    1:26 Number 1\n"
              "2:1 Declare T\n"
              "  2:14 Block texture\n"
              "    2:24 Block pigment\n"
              "      2:34 Ident P\n");
}

TEST(Directives, DeclareOfAnArrayElement) {
    EXPECT_EQ(DumpClean("#declare A[1][J] = 7;"),
              "1:1 Declare A\n"
              "  index:\n"
              "    1:12 Number 1\n"
              "    1:15 Ident J\n"
              "  1:20 Number 7\n");
}

TEST(Directives, Undef) { EXPECT_EQ(DumpClean("#undef A"), "1:1 Undef A\n"); }

TEST(Directives, IfElseifElse) {
    EXPECT_EQ(DumpClean("#if (A) a #elseif (B) b #elseif (C) c #else d #end"),
              "1:1 If\n"
              "  1:1 Branch If\n"
              "    1:6 Ident A\n"
              "    body:\n"
              "      1:9 Ident a\n"
              "  1:11 Branch If\n"
              "    1:20 Ident B\n"
              "    body:\n"
              "      1:23 Ident b\n"
              "  1:25 Branch If\n"
              "    1:34 Ident C\n"
              "    body:\n"
              "      1:37 Ident c\n"
              "  else:\n"
              "    1:45 Ident d\n");
    Parsed p("#if (1) #end");
    const Item& item = p.file->items.at(0);
    EXPECT_EQ(item.kind, Item::Kind::If);
    EXPECT_FALSE(item.hasElse);
    ASSERT_EQ(item.branches.size(), 1u);
    EXPECT_TRUE(item.branches[0].body.empty());
}

TEST(Directives, IfdefAndIfndef) {
    EXPECT_EQ(DumpClean("#ifdef (A) a #else b #end #ifndef (Arr[2]) c #end"),
              "1:1 Ifdef A\n"
              "  body:\n"
              "    1:12 Ident a\n"
              "  else:\n"
              "    1:20 Ident b\n"
              "1:27 Ifndef Arr\n"
              "  1:40 Number 2\n"
              "  body:\n"
              "    1:44 Ident c\n");
}

TEST(Directives, While) {
    EXPECT_EQ(DumpClean("#while (I < 3) #local I = I + 1; #end"),
              "1:1 While\n"
              "  1:9 Binary <\n"
              "    1:9 Ident I\n"
              "    1:13 Number 3\n"
              "  body:\n"
              "    1:16 Local I\n"
              "      1:27 Binary +\n"
              "        1:27 Ident I\n"
              "        1:31 Number 1\n");
}

TEST(Directives, ForWithAndWithoutStep) {
    EXPECT_EQ(DumpClean("#for (I, 0, 10) #end #for (J, 10, 0, -2) x #end"),
              "1:1 For I\n"
              "  1:10 Number 0\n"
              "  1:13 Number 10\n"
              "  body:\n"
              "1:22 For J\n"
              "  1:31 Number 10\n"
              "  1:35 Number 0\n"
              "  1:38 Unary -\n"
              "    1:39 Number 2\n"
              "  body:\n"
              "    1:42 Ident x\n");
}

TEST(Directives, SwitchCaseRangeBreakElse) {
    EXPECT_EQ(DumpClean("#switch (X)\n#case (1) a #break\n#range (2, 3) b\n#else c\n#end"),
              "1:1 Switch\n"
              "  1:10 Ident X\n"
              "  2:1 Branch Case\n"
              "    2:8 Number 1\n"
              "    body:\n"
              "      2:11 Ident a\n"
              "      2:13 Break\n"
              "  3:1 Branch Range\n"
              "    3:9 Number 2\n"
              "    3:12 Number 3\n"
              "    body:\n"
              "      3:15 Ident b\n"
              "  else:\n"
              "    4:7 Ident c\n");
}

TEST(Directives, MacroDefinitionAndCall) {
    EXPECT_EQ(DumpClean("#macro M(A, B) sphere { A, B } #end\n#macro N() #end\nM(1, <0,0,0>) N()"),
              "1:1 Macro M(A, B)\n"
              "  body:\n"
              "    1:16 Block sphere\n"
              "      1:25 Ident A\n"
              "      1:28 Ident B\n"
              "2:1 Macro N()\n"
              "  body:\n"
              "3:1 Call M\n"
              "  3:3 Number 1\n"
              "  3:6 Vector\n"
              "    3:7 Number 0\n"
              "    3:9 Number 0\n"
              "    3:11 Number 0\n"
              "3:15 Call N\n");
    Parsed p("#macro M(Alpha) #end");
    const Item& m = p.file->items.at(0);
    ASSERT_EQ(m.params.size(), 1u);
    EXPECT_EQ(m.params[0].range, (support::SourceRange{p.id, 9, 14}));
}

TEST(Directives, IncludeVersionDebugWarningError) {
    EXPECT_EQ(DumpClean("#include \"colors.inc\"\n#version 3.7;\n#debug concat(\"a\", \"b\")\n"
                        "#warning \"careful\"\n#error \"stop\""),
              "1:1 Include\n"
              "  1:10 String \"colors.inc\"\n"
              "2:1 Version\n"
              "  2:10 Number 3.7\n"
              "3:1 Debug\n"
              "  3:8 Call concat\n"
              "    3:15 String \"a\"\n"
              "    3:20 String \"b\"\n"
              "4:1 Warning\n"
              "  4:10 String \"careful\"\n"
              "5:1 Error\n"
              "  5:8 String \"stop\"\n");
}

TEST(Directives, Default) {
    EXPECT_EQ(DumpClean("#default { finish { ambient 0.1 } }"),
              "1:1 Default\n"
              "  body:\n"
              "    1:12 Block finish\n"
              "      1:21 Keyword ambient\n"
              "      1:29 Number 0.1\n");
}

TEST(Directives, AllowedInsideBlocks) {
    EXPECT_EQ(DumpClean("union { #for (I, 1, 2) sphere { I, 1 } #end #declare Q = 1; }"),
              "1:1 Block union\n"
              "  1:9 For I\n"
              "    1:18 Number 1\n"
              "    1:21 Number 2\n"
              "    body:\n"
              "      1:24 Block sphere\n"
              "        1:33 Ident I\n"
              "        1:36 Number 1\n"
              "  1:45 Declare Q\n"
              "    1:58 Number 1\n");
}

TEST(Directives, NestedDirectives) {
    EXPECT_EQ(DumpClean("#if (1) #while (0) #if (2) #end #end #end"),
              "1:1 If\n"
              "  1:1 Branch If\n"
              "    1:6 Number 1\n"
              "    body:\n"
              "      1:9 While\n"
              "        1:17 Number 0\n"
              "        body:\n"
              "          1:20 If\n"
              "            1:20 Branch If\n"
              "              1:25 Number 2\n"
              "              body:\n");
}

}  // namespace
}  // namespace snell::grammar::testing
