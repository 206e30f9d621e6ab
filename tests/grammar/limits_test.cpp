// Hostile nesting: a clear error at the limit, never a stack overflow, and a tree that stays
// within ParseLimits::maxDepth.

#include "grammar_test_util.h"

#include <gtest/gtest.h>

#include <string>

namespace snell::grammar::testing {
namespace {

using Strings = std::vector<std::string>;

std::string Repeat(const std::string& piece, int times) {
    std::string out;
    for (int i = 0; i < times; ++i) out += piece;
    return out;
}

int Depth(const Expr& e);

int Depth(const Body& body) {
    int deepest = 0;
    for (const Item& item : body) {
        int d = 0;
        if (item.expr) d = Depth(*item.expr);
        d = std::max(d, Depth(item.body));
        deepest = std::max(deepest, d + 1);
    }
    return deepest;
}

int Depth(const Expr& e) {
    int deepest = Depth(e.body);
    for (const ExprPtr& a : e.args) deepest = std::max(deepest, Depth(*a));
    return deepest + 1;
}

TEST(Limits, BlocksNestedExactlyToTheLimitParse) {
    Parsed p(Repeat("union { ", 256) + Repeat("}", 256));
    EXPECT_EQ(p.diags.All().size(), 0u) << p.Messages().at(0);
    EXPECT_EQ(Depth(p.file->items), 2 * 256);
    EXPECT_FALSE(p.Dump().empty());
}

TEST(Limits, OneBlockTooManyIsOneError) {
    Parsed p(Repeat("union { ", 257) + Repeat("}", 257));
    EXPECT_EQ(p.Messages(),
              Strings{"1:2055: error: nesting too deep: more than 256 blocks, parentheses, "
                      "brackets and directives are open here"});
}

TEST(Limits, HundredThousandParenthesesAreOneError) {
    Parsed p("#declare X = " + Repeat("(", 100000) + "1" + Repeat(")", 100000) + ";");
    EXPECT_EQ(p.Messages(),
              Strings{"1:270: error: nesting too deep: more than 256 blocks, parentheses, "
                      "brackets and directives are open here"});
}

TEST(Limits, DirectivesCountTowardsNesting) {
    Parsed p(Repeat("#if (1) ", 300) + Repeat("#end ", 300));
    ASSERT_EQ(p.diags.ErrorCount(), 1u);
    EXPECT_NE(p.Messages()[0].find("nesting too deep"), std::string::npos);
}

TEST(Limits, VectorsNestedPastTheLimit) {
    Parsed ok("#declare V = " + Repeat("<", 256) + "1" + Repeat(",1>", 256) + ";");
    EXPECT_EQ(ok.diags.All().size(), 0u);
    Parsed p("#declare V = " + Repeat("<", 257) + "1" + Repeat(",1>", 257) + ";");
    EXPECT_EQ(p.Messages(), Strings{"1:270: error: vectors nested too deeply (the limit is 256)"});
}

// Left-recursive chains are bounded by the tree depth: the broken declaration is dropped and
// the rest of the file still parses.
TEST(Limits, LongLeftRecursiveChainsAreBoundedByTreeDepth) {
    for (const std::string& text : {"#declare X = " + Repeat("1+", 30000) + "1;",
                                    "#declare X = A" + Repeat(".x", 10000) + ";",
                                    "#declare X = A" + Repeat("[1]", 10000) + ";"}) {
        Parsed p(text + "\nsphere { 0, 1 }");
        ASSERT_EQ(p.diags.ErrorCount(), 1u) << text.substr(0, 20);
        EXPECT_EQ(p.Messages()[0], "1:14: error: expression nested too deeply (the limit is 2048 "
                                   "levels)");
        EXPECT_LE(Depth(p.file->items), ParseLimits{}.maxDepth + 2);
        ASSERT_EQ(p.file->items.size(), 1u);
        EXPECT_FALSE(p.Dump().empty());
        EXPECT_FALSE(DumpAstJson(*p.file, p.sources).empty());
    }
}

// Right-recursive chains shift without reducing: the parser stops them by its stack height,
// long before they could eat memory.
TEST(Limits, LongRightRecursiveChainsStopTheParse) {
    for (const std::string& text : {"#declare X = " + Repeat("-", 1000000) + "1;",
                                    "#declare X = " + Repeat("!", 30000) + "1;",
                                    "#declare X = 1" + Repeat("?1:1", 300000) + ";"}) {
        Parsed p(text);
        ASSERT_EQ(p.diags.ErrorCount(), 1u) << text.substr(0, 20);
        EXPECT_NE(p.Messages()[0].find(
                      "error: expression nested too deeply (the limit is 2048 levels)"),
                  std::string::npos);
    }
    // Just below the tree limit is fine.
    Parsed ok("#declare X = " + Repeat("-", 2040) + "1;");
    EXPECT_EQ(ok.diags.All().size(), 0u);
    EXPECT_LE(Depth(ok.file->items), ParseLimits{}.maxDepth);
}

TEST(Limits, ChainsBelowTheLimitAreKept) {
    Parsed p("#declare X = " + Repeat("1+", 1000) + "1;");
    EXPECT_EQ(p.diags.All().size(), 0u);
    EXPECT_EQ(Depth(p.file->items), 1002);
}

TEST(Limits, CustomLimits) {
    ParseLimits limits;
    limits.maxNesting = 4;
    limits.maxDepth = 16;
    EXPECT_EQ(Parsed("a { b { c { d { } } } }", limits).diags.ErrorCount(), 0u);
    EXPECT_EQ(Parsed("a { b { c { d { e { } } } } }", limits).Messages(),
              Strings{"1:19: error: nesting too deep: more than 4 blocks, parentheses, brackets "
                      "and directives are open here"});
    EXPECT_EQ(Parsed("#declare X = " + Repeat("1+", 20) + "1;", limits).Messages(),
              Strings{"1:14: error: expression nested too deeply (the limit is 16 levels)"});
}

TEST(Limits, EmptyAndWhitespaceOnlyFiles) {
    for (const char* text : {"", " ", "\n\n\n", "\t\r\n", "//", "/**/"}) {
        Parsed p(text);
        EXPECT_TRUE(p.file->items.empty()) << text;
        EXPECT_EQ(p.diags.All().size(), 0u) << text;
        EXPECT_EQ(p.Dump(), "");
        EXPECT_EQ(DumpAstJson(*p.file, p.sources), "{\"items\":[]}\n");
    }
}

}  // namespace
}  // namespace snell::grammar::testing
