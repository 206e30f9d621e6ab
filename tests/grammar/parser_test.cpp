#include "grammar_test_util.h"

#include <gtest/gtest.h>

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

TEST(Parser, NotAndAndOr) {
    EXPECT_EQ(DumpClean("#declare B = !a = b & c | d;"),
              "1:1 Declare B\n"
              "  1:14 Binary |\n"
              "    1:14 Binary &\n"
              "      1:14 Binary =\n"
              "        1:14 Unary !\n"
              "          1:15 Ident a\n"
              "        1:19 Ident b\n"
              "      1:23 Ident c\n"
              "    1:27 Ident d\n");
}

TEST(Parser, UnaryAppliesToTheWholePostfixChain) {
    EXPECT_EQ(DumpClean("-A[1].x"),
              "1:1 Unary -\n"
              "  1:2 Member .x\n"
              "    1:2 Index\n"
              "      1:2 Ident A\n"
              "      1:4 Number 1\n");
}

TEST(Parser, ParenthesesGroupAndWidenTheRange) {
    Parsed p("(1+2)*3");
    EXPECT_EQ(p.Dump(),
              "1:1 Binary *\n"
              "  1:1 Binary +\n"
              "    1:2 Number 1\n"
              "    1:4 Number 2\n"
              "  1:7 Number 3\n");
    const Expr& product = *p.file->items.at(0).expr;
    EXPECT_EQ(product.range, (support::SourceRange{p.id, 0, 7}));
    EXPECT_EQ(product.args[0]->range, (support::SourceRange{p.id, 0, 5}));
}

TEST(Parser, VectorComparisonsNeedParentheses) {
    EXPECT_EQ(DumpClean("<(a > b), a < b, (c >= d)>"),
              "1:1 Vector\n"
              "  1:2 Binary >\n"
              "    1:3 Ident a\n"
              "    1:7 Ident b\n"
              "  1:11 Binary <\n"
              "    1:11 Ident a\n"
              "    1:15 Ident b\n"
              "  1:18 Binary >=\n"
              "    1:19 Ident c\n"
              "    1:24 Ident d\n");
    // Unparenthesised, the first '>' closes the vector: V = <a>, then `b >` is left over.
    Parsed p("#declare V = <a > b>;");
    EXPECT_EQ(p.Messages(),
              std::vector<std::string>{"1:20: error: unexpected '>', expected an expression"});
    EXPECT_EQ(p.file->items.at(0).expr->args.size(), 1u);
}

TEST(Parser, VectorCommasAreOptionalAndComponentsAreGreedy) {
    EXPECT_EQ(DumpClean("< -1 0 0 > <1 -1>"),
              "1:1 Vector\n"
              "  1:3 Unary -\n"
              "    1:4 Number 1\n"
              "  1:6 Number 0\n"
              "  1:8 Number 0\n"
              "1:12 Vector\n"
              "  1:13 Binary -\n"
              "    1:13 Number 1\n"
              "    1:16 Number 1\n");
}

TEST(Parser, VectorMemberAccess) {
    EXPECT_EQ(DumpClean("<1,2,3>.y"),
              "1:1 Member .y\n"
              "  1:1 Vector\n"
              "    1:2 Number 1\n"
              "    1:4 Number 2\n"
              "    1:6 Number 3\n");
}

TEST(Parser, EveryMemberName) {
    Parsed p(
        "#declare M = <V.x, V.y, V.z, V.t, V.u, V.v, C.red, C.green, C.blue, C.filter, "
        "C.transmit, C.gray, C.hf>;");
    ASSERT_EQ(p.diags.All().size(), 0u) << p.FullText();
    const Expr& v = *p.file->items.at(0).expr;
    std::vector<std::string> names;
    for (const ExprPtr& member : v.args) {
        EXPECT_EQ(member->kind, Expr::Kind::Member);
        names.push_back(member->text);
    }
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "t", "u", "v", "red", "green", "blue",
                                               "filter", "transmit", "gray", "hf"}));
}

TEST(Parser, Calls) {
    Parsed p("f() g(1, h(2)) vlength(<1,0,0>)");
    EXPECT_EQ(p.Dump(),
              "1:1 Call f\n"
              "1:5 Call g\n"
              "  1:7 Number 1\n"
              "  1:10 Call h\n"
              "    1:12 Number 2\n"
              "1:16 Call vlength\n"
              "  1:24 Vector\n"
              "    1:25 Number 1\n"
              "    1:27 Number 0\n"
              "    1:29 Number 0\n");
    const Expr& g = *p.file->items.at(1).expr;
    EXPECT_EQ(g.range, (support::SourceRange{p.id, 4, 14}));
    EXPECT_EQ(g.nameRange, (support::SourceRange{p.id, 4, 5}));
}

// `color` and the rgb words start a new colour after a complete one (`checker rgb 0.9 rgb 0.2`
// is two colours in POV-Ray); red, green, blue, filter and transmit add parts to the current one.
TEST(Parser, ColourForms) {
    EXPECT_EQ(DumpClean("rgb 1 rgbf <1,1,1,0.9> rgbt V rgbft <1,1,1,0,0>"),
              "1:1 Colour\n"
              "  1:1 Rgb\n"
              "    1:5 Number 1\n"
              "1:7 Colour\n"
              "  1:7 Rgbf\n"
              "    1:12 Vector\n"
              "      1:13 Number 1\n"
              "      1:15 Number 1\n"
              "      1:17 Number 1\n"
              "      1:19 Number 0.9\n"
              "1:24 Colour\n"
              "  1:24 Rgbt\n"
              "    1:29 Ident V\n"
              "1:31 Colour\n"
              "  1:31 Rgbft\n"
              "    1:37 Vector\n"
              "      1:38 Number 1\n"
              "      1:40 Number 1\n"
              "      1:42 Number 1\n"
              "      1:44 Number 0\n"
              "      1:46 Number 0\n");
    EXPECT_EQ(DumpClean("color red 1 green 0.5 blue 0.25 filter 0.1 transmit 0.2"),
              "1:1 Colour\n"
              "  1:7 Red\n"
              "    1:11 Number 1\n"
              "  1:13 Green\n"
              "    1:19 Number 0.5\n"
              "  1:23 Blue\n"
              "    1:28 Number 0.25\n"
              "  1:33 Filter\n"
              "    1:40 Number 0.1\n"
              "  1:44 Transmit\n"
              "    1:53 Number 0.2\n");
    EXPECT_EQ(DumpClean("color Red filter 0.5 colour rgb <1,0,0> transmit 1"),
              "1:1 Colour\n"
              "  1:7 Base\n"
              "    1:7 Ident Red\n"
              "  1:11 Filter\n"
              "    1:18 Number 0.5\n"
              "1:22 Colour\n"
              "  1:29 Rgb\n"
              "    1:33 Vector\n"
              "      1:34 Number 1\n"
              "      1:36 Number 0\n"
              "      1:38 Number 0\n"
              "  1:41 Transmit\n"
              "    1:50 Number 1\n");
}

TEST(Parser, ColourKeywordTakesAFullExpressionUpToTheNextColourWord) {
    EXPECT_EQ(DumpClean("rgb 1 + 2 filter x*0.5"),
              "1:1 Colour\n"
              "  1:1 Rgb\n"
              "    1:5 Binary +\n"
              "      1:5 Number 1\n"
              "      1:9 Number 2\n"
              "  1:11 Filter\n"
              "    1:18 Binary *\n"
              "      1:18 Ident x\n"
              "      1:20 Number 0.5\n");
}

TEST(Parser, ColourRangeCoversAllParts) {
    Parsed p("color Red filter 0.5");
    const Expr& c = *p.file->items.at(0).expr;
    EXPECT_EQ(c.range, (support::SourceRange{p.id, 0, 20}));
    EXPECT_EQ(c.colour.at(0).range, (support::SourceRange{p.id, 6, 9}));
    EXPECT_EQ(c.colour.at(1).range, (support::SourceRange{p.id, 10, 16}));
}

TEST(Parser, CheckerWithTwoJuxtaposedColours) {
    EXPECT_EQ(DumpClean("pigment { checker color Red color Blue }"),
              "1:1 Block pigment\n"
              "  1:11 Keyword checker\n"
              "  1:19 Colour\n"
              "    1:25 Base\n"
              "      1:25 Ident Red\n"
              "  1:29 Colour\n"
              "    1:35 Base\n"
              "      1:35 Ident Blue\n");
}

TEST(Parser, JuxtaposedExpressionsContinueWhereTheyCan) {
    // `-1` continues the vector expression (POV-Ray is greedy)...
    EXPECT_EQ(DumpClean("sphere { <0,0,0> -1 }"),
              "1:1 Block sphere\n"
              "  1:10 Binary -\n"
              "    1:10 Vector\n"
              "      1:11 Number 0\n"
              "      1:13 Number 0\n"
              "      1:15 Number 0\n"
              "    1:19 Number 1\n");
    // ...and two expressions that cannot join stay two items.
    EXPECT_EQ(DumpClean("sphere { <0,0,0> 1 }"),
              "1:1 Block sphere\n"
              "  1:10 Vector\n"
              "    1:11 Number 0\n"
              "    1:13 Number 0\n"
              "    1:15 Number 0\n"
              "  1:18 Number 1\n");
}

TEST(Parser, AtItemLevelALessThanStartsAVector) {
    EXPECT_EQ(DumpClean("box { <0,0,0> <1,1,1> } warp { offset <0.5, 5, 0> }"),
              "1:1 Block box\n"
              "  1:7 Vector\n"
              "    1:8 Number 0\n"
              "    1:10 Number 0\n"
              "    1:12 Number 0\n"
              "  1:15 Vector\n"
              "    1:16 Number 1\n"
              "    1:18 Number 1\n"
              "    1:20 Number 1\n"
              "1:25 Block warp\n"
              "  1:32 Ident offset\n"
              "  1:39 Vector\n"
              "    1:40 Number 0.5\n"
              "    1:45 Number 5\n"
              "    1:48 Number 0\n");
    // Elsewhere it is less-than.
    EXPECT_EQ(DumpClean("scale (a < b) f(a < b)"),
              "1:1 Keyword scale\n"
              "1:7 Binary <\n"
              "  1:8 Ident a\n"
              "  1:12 Ident b\n"
              "1:15 Call f\n"
              "  1:17 Binary <\n"
              "    1:17 Ident a\n"
              "    1:21 Ident b\n");
}

TEST(Parser, BlocksAreNotOperands) {
    EXPECT_EQ(DumpClean("pigment { P } <1,0,0> - 1"),
              "1:1 Block pigment\n"
              "  1:11 Ident P\n"
              "1:15 Binary -\n"
              "  1:15 Vector\n"
              "    1:16 Number 1\n"
              "    1:18 Number 0\n"
              "    1:20 Number 0\n"
              "  1:25 Number 1\n");
}

TEST(Parser, MisspeltKeywordStillMakesABlock) {
    Parsed p("sphere { pigmnet { rgb 1 } }");
    ASSERT_EQ(p.diags.All().size(), 0u);
    const Expr& sphere = *p.file->items.at(0).expr;
    const Expr& inner = *sphere.body.at(0).expr;
    EXPECT_EQ(inner.kind, Expr::Kind::Block);
    EXPECT_EQ(inner.text, "pigmnet");
    EXPECT_EQ(inner.nameRange, (support::SourceRange{p.id, 9, 16}));
    EXPECT_EQ(inner.range, (support::SourceRange{p.id, 9, 26}));
    EXPECT_EQ(sphere.range, (support::SourceRange{p.id, 0, 28}));
    EXPECT_EQ(sphere.nameRange, (support::SourceRange{p.id, 0, 6}));
}

TEST(Parser, KeywordItemRangeIsTheWord) {
    Parsed p("object { O translate x no_shadow }");
    const Body& body = p.file->items.at(0).expr->body;
    ASSERT_EQ(body.size(), 4u);
    EXPECT_EQ(body[1].kind, Item::Kind::Keyword);
    EXPECT_EQ(body[1].name, "translate");
    EXPECT_EQ(body[1].range, (support::SourceRange{p.id, 11, 20}));
    EXPECT_EQ(body[1].nameRange, body[1].range);
    EXPECT_EQ(body[3].name, "no_shadow");
}

TEST(Parser, SeparatorsAreNotStored) {
    EXPECT_EQ(DumpClean(",;sphere { ,0,, 1;, } ;"),
              "1:3 Block sphere\n"
              "  1:13 Number 0\n"
              "  1:17 Number 1\n");
}

TEST(Parser, ColourWordBeforeAKeywordIsABareWord) {
    EXPECT_EQ(DumpClean("image_map { png \"a.png\" filter all 0.5 transmit 2, 0.3 }"),
              "1:1 Block image_map\n"
              "  1:13 Keyword png\n"
              "  1:17 String \"a.png\"\n"
              "  1:25 Keyword filter\n"
              "  1:32 Keyword all\n"
              "  1:36 Number 0.5\n"
              "  1:40 Colour\n"
              "    1:40 Transmit\n"
              "      1:49 Number 2\n"
              "  1:52 Number 0.3\n");
}

TEST(Parser, MapEntries) {
    EXPECT_EQ(DumpClean("color_map { [0 rgb 1] [0.5, 1 color Red] }"),
              "1:1 Block color_map\n"
              "  1:13 Entry\n"
              "    1:14 Number 0\n"
              "    1:16 Colour\n"
              "      1:16 Rgb\n"
              "        1:20 Number 1\n"
              "  1:23 Entry\n"
              "    1:24 Number 0.5\n"
              "    1:29 Number 1\n"
              "    1:31 Colour\n"
              "      1:37 Base\n"
              "        1:37 Ident Red\n");
}

TEST(Parser, ArraysAndIndexing) {
    EXPECT_EQ(DumpClean("#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} }\n"
                        "#declare B = array[4];\n#declare C = A[1][2] + B[0];"),
              "1:1 Declare A\n"
              "  1:14 Array\n"
              "    1:20 Number 2\n"
              "    1:23 Number 3\n"
              "    init:\n"
              "      1:28 List\n"
              "        1:29 Number 1\n"
              "        1:32 Number 2\n"
              "        1:35 Number 3\n"
              "      1:39 List\n"
              "        1:40 Number 4\n"
              "        1:43 Number 5\n"
              "        1:46 Number 6\n"
              "2:1 Declare B\n"
              "  2:14 Array\n"
              "    2:20 Number 4\n"
              "3:1 Declare C\n"
              "  3:14 Binary +\n"
              "    3:14 Index\n"
              "      3:14 Index\n"
              "        3:14 Ident A\n"
              "        3:16 Number 1\n"
              "      3:19 Number 2\n"
              "    3:24 Index\n"
              "      3:24 Ident B\n"
              "      3:26 Number 0\n");
}

TEST(Parser, FunctionWithParameters) {
    Parsed p("#declare F = function(x, y) { x * x + y }");
    ASSERT_EQ(p.diags.All().size(), 0u) << p.FullText();
    EXPECT_EQ(p.Dump(),
              "1:1 Declare F\n"
              "  1:14 Block function\n"
              "    1:23 Ident x\n"
              "    1:26 Ident y\n"
              "    1:31 Binary +\n"
              "      1:31 Binary *\n"
              "        1:31 Ident x\n"
              "        1:35 Ident x\n"
              "      1:39 Ident y\n");
    const Expr& f = *p.file->items.at(0).expr;
    EXPECT_EQ(f.args.size(), 2u);
    EXPECT_EQ(f.body.size(), 1u);
}

TEST(Parser, ExpressionRangesCoverTheirFullExtent) {
    Parsed p("#declare X = a ? b : c + <1, 2>.x;");
    const Expr& t = *p.file->items.at(0).expr;
    EXPECT_EQ(t.kind, Expr::Kind::Ternary);
    EXPECT_EQ(t.range, (support::SourceRange{p.id, 13, 33}));
    const Expr& sum = *t.args[2];
    EXPECT_EQ(sum.range, (support::SourceRange{p.id, 21, 33}));
    EXPECT_EQ(sum.args[1]->range, (support::SourceRange{p.id, 25, 33}));
    EXPECT_EQ(sum.args[1]->args[0]->range, (support::SourceRange{p.id, 25, 31}));
}

}  // namespace
}  // namespace snell::grammar::testing
