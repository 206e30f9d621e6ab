// Syntax errors: exact messages and positions, and recovery that reports each mistake once.

#include "grammar_test_util.h"

#include <gtest/gtest.h>

namespace snell::grammar::testing {
namespace {

using Strings = std::vector<std::string>;

TEST(Errors, FullGnuTextWithUnderline) {
    Parsed p("sphere {\n  <0, 0, 0>, 1 +\n}\n");
    EXPECT_EQ(p.FullText(),
              "t.pov:3:1: error: unexpected '}', expected an expression\n"
              " }\n"
              " ^\n");
}

TEST(Errors, MissingOperand) {
    EXPECT_EQ(Parsed("sphere { 1 + }").Messages(),
              Strings{"1:14: error: unexpected '}', expected an expression"});
    EXPECT_EQ(Parsed("#declare X = ;").Messages(),
              Strings{"1:14: error: unexpected ';', expected an expression"});
}

TEST(Errors, UnclosedVector) {
    EXPECT_EQ(Parsed("camera { look_at <0, 0, 0 }").Messages(),
              Strings{"1:27: error: unexpected '}', expected '>', ',' or an expression"});
}

TEST(Errors, MissingPunctuationInDirectives) {
    EXPECT_EQ(Parsed("#declare = 3;").Messages(),
              Strings{"1:10: error: unexpected '=', expected an identifier after '#declare'"});
    EXPECT_EQ(Parsed("#declare X 3;").Messages(),
              Strings{"1:12: error: unexpected number '3', expected '=' after the name"});
    // POV-Ray accepts `#macro M(A B)` and `#macro M(A, B,)` (shapes3.inc has both).
    EXPECT_EQ(Parsed("#macro M(A B) #end").Messages(), Strings{});
    EXPECT_EQ(Parsed("#macro M(A 3) #end").Messages(),
              Strings{"1:12: error: unexpected number '3', expected an identifier as a macro parameter"});
    EXPECT_EQ(Parsed("#for (I 1) #end").Messages(),
              Strings{"1:9: error: unexpected number '1', expected ',' after the #for variable"});
    EXPECT_EQ(Parsed("#declare X = a ? 1 2;").Messages(),
              Strings{"1:20: error: unexpected number '2', expected ':' in '?:'"});
    // `V.5` is V followed by the number .5, not a member access.
    EXPECT_EQ(Parsed("#declare X = V.5;").Dump(),
              "1:1 Declare X\n  1:14 Ident V\n1:15 Number 0.5\n");
    EXPECT_EQ(Parsed("#declare X = V. 5;").Messages(),
              Strings{"1:17: error: unexpected number '5', expected a component name after '.'"});
}

TEST(Errors, KeywordWhereAnExpressionIsNeeded) {
    // A keyword in an expression can only open a block.
    EXPECT_EQ(Parsed("#declare X = translate;").Messages(),
              Strings{"1:14: error: unexpected keyword 'translate', expected an expression"});
    EXPECT_EQ(Parsed("#declare C = color;").Messages(),
              Strings{"1:19: error: unexpected ';', expected an expression"});
}

TEST(Errors, UnterminatedBlockIsReportedAtItsBrace) {
    Parsed p("sphere {\n  <0,0,0>, 1\n");
    EXPECT_EQ(p.Messages(), Strings{"1:8: error: expected '}' to close 'sphere' opened here"});
    EXPECT_EQ(p.diags.All()[0].range, (support::SourceRange{p.id, 7, 8}));
    EXPECT_EQ(p.FullText(),
              "t.pov:1:8: error: expected '}' to close 'sphere' opened here\n"
              " sphere {\n"
              "        ^\n");
}

TEST(Errors, UnterminatedInnerBlockIsTheOneReported) {
    EXPECT_EQ(Parsed("union { sphere { 0 1 } box { 0 1 ").Messages(),
              Strings{"1:28: error: expected '}' to close 'box' opened here"});
}

TEST(Errors, UnterminatedParenthesisAndBracket) {
    EXPECT_EQ(Parsed("f(1, 2").Messages(),
              Strings{"1:2: error: expected ')' to close '(' opened here"});
    EXPECT_EQ(Parsed("color_map { [0 rgb 1").Messages(),
              Strings{"1:13: error: expected ']' to close '[' opened here"});
}

TEST(Errors, UnterminatedDirective) {
    EXPECT_EQ(Parsed("#while (1) x").Messages(),
              Strings{"1:1: error: expected '#end' to close '#while' opened here"});
    EXPECT_EQ(Parsed("#macro M() sphere { 0 1 }").Messages(),
              Strings{"1:1: error: expected '#end' to close '#macro' opened here"});
}

TEST(Errors, ClosingBraceWithoutOpener) {
    Parsed p("sphere { 0, 1 } }\nbox { 0 1 }");
    EXPECT_EQ(p.Messages(), Strings{"1:17: error: unexpected '}' without a matching '{'"});
    EXPECT_EQ(p.file->items.size(), 2u);
}

TEST(Errors, StrayClosers) {
    EXPECT_EQ(Parsed("#end").Messages(),
              Strings{"1:1: error: unexpected '#end' without an open #if, #while, #for, #switch "
                      "or #macro"});
    EXPECT_EQ(Parsed(") x").Messages(),
              Strings{"1:1: error: unexpected ')' without a matching '('"});
    EXPECT_EQ(Parsed("x ]").Messages(),
              Strings{"1:3: error: unexpected ']' without a matching '['"});
    EXPECT_EQ(Parsed("#else x").Messages(), Strings{"1:1: error: unexpected '#else'"});
    EXPECT_EQ(Parsed("#if (1) #else #else #end").Messages(),
              Strings{"1:15: error: unexpected '#else', expected '#end' to close '#if'"});
}

TEST(Errors, MissingEndInsideABlockPointsAtTheDirective) {
    EXPECT_EQ(Parsed("union { #if (1) sphere { 0, 1 } }").Messages(),
              (Strings{"1:33: error: unexpected '}', expected '#end' to close '#if'",
                       "1:7: error: expected '}' to close 'union' opened here"}));
}

TEST(Errors, BrokenDirectiveHeadDoesNotCascade) {
    Parsed p("#if (1\nsphere { 0 1 }\n#end\nbox { 0 1 }");
    EXPECT_EQ(p.Messages(), Strings{"2:1: error: unexpected keyword 'sphere', expected ')' to close the #if condition"});
    EXPECT_EQ(p.Dump(), "4:1 Block box\n  4:7 Number 0\n  4:9 Number 1\n");
}

TEST(Errors, RecoveryReportsEachMistakeOnceAndKeepsTheRest) {
    Parsed p(
        "sphere { 1 + }\n"
        "box { <1, 2 }\n"
        "cone { 0, 1 , ) }\n"
        "plane { y 0 }\n");
    EXPECT_EQ(p.Messages(),
              (Strings{"1:14: error: unexpected '}', expected an expression",
                       "2:13: error: unexpected '}', expected '>', ',' or an expression",
                       "3:15: error: unexpected ')' without a matching '('"}));
    EXPECT_EQ(p.Dump(),
              "1:1 Block sphere\n"
              "2:1 Block box\n"
              "3:1 Block cone\n"
              "  3:8 Number 0\n"
              "  3:11 Number 1\n"
              "4:1 Block plane\n"
              "  4:9 Ident y\n"
              "  4:11 Number 0\n");
}

TEST(Errors, RecoveryInsideNestedBlocks) {
    Parsed p(
        "sphere { 0, 1\n"
        "  pigment { color rgb <1, 0 0 }\n"
        "  finish { phong 1 }\n"
        "}\n");
    EXPECT_EQ(p.Messages(),
              Strings{"2:31: error: unexpected '}', expected '>', ',' or an expression"});
    ASSERT_EQ(p.file->items.size(), 1u);
    const Body& body = p.file->items[0].expr->body;
    ASSERT_EQ(body.size(), 4u);
    EXPECT_EQ(body[3].expr->text, "finish");
}

TEST(Errors, ErrorLimitStopsTheParse) {
    std::string text;
    for (int i = 0; i < 100; ++i) text += "sphere { 1 + }\n";
    support::SourceManager sources;
    support::Diagnostics diags(sources);
    diags.SetErrorLimit(5);
    support::FileId id = sources.AddBuffer("t.pov", text);
    auto file = Parse(sources, id, diags);
    EXPECT_EQ(diags.All().size(), 5u);
    EXPECT_TRUE(diags.ShouldStop());
    EXPECT_LE(file->items.size(), 6u);
}

TEST(Errors, LexerAndParserErrorsLookTheSame) {
    Parsed p("sphere { 0 @ 1 }");
    EXPECT_EQ(p.FullText(),
              "t.pov:1:12: error: unexpected character '@'\n"
              " sphere { 0 @ 1 }\n"
              "            ^\n");
}

}  // namespace
}  // namespace snell::grammar::testing
