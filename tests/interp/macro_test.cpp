// Macros: token-level expansion, values, recursion, arity, call stacks in diagnostics.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Macro, ExpandsToItsTokensAtTheCallSite) {
    // POV-Ray substitutes the body's tokens: 3 * 3 + 2 * 2 (and rejects `Sq(v).z`).
    Eval e(
        "#macro Sq(X) X * X #end\n#declare A = Sq(3) + Sq(2);\n"
        "#debug str(A, 0, 0)\n");
    EXPECT_EQ(e.Debug(), "13");
}

TEST(Macro, RecursionAsAFunction) {
    Eval e(
        "#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end\n"
        "#debug str(Fact(10), 0, 0)\n");
    EXPECT_EQ(e.Debug(), "3628800");
}

TEST(Macro, EmitsModifiersIntoTheEnclosingBlock) {
    Eval e(
        "#macro Lift(H) translate <0, H, 0> #end\n"
        "#macro Shiny() finish { phong 1 } #end\n"
        "sphere { 0, 1 Lift(2) Shiny() }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Object& o = e.Object(0);
    EXPECT_EQ(o.parentFromObject.ApplyPoint({0, 0, 0}), glm::dvec3(0, 2, 0));
    ASSERT_TRUE(o.texture);
    EXPECT_EQ(o.texture->finish.phong, 1.0);
}

TEST(Macro, KeywordAndArgumentMaySplitAcrossTheMacroBoundary) {
    Eval e("#macro T() translate #end\nsphere { 0, 1 T() <1, 0, 0> }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Object(0).parentFromObject.ApplyPoint({0, 0, 0}), glm::dvec3(1, 0, 0));
}

TEST(Macro, EmitsObjectsWithLoopsAndLocals) {
    Eval e(
        "#macro Row(N, R)\n"
        "  #local I = 0;\n"
        "  #while (I < N) sphere { <I, 0, 0>, R } #local I = I + 1; #end\n"
        "#end\n"
        "union { Row(3, 0.25) pigment { rgb <1, 0, 0> } }\n"
        "#ifdef (I) #debug \"leaked\" #end\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.scene->objects.size(), 1u);
    const scene::Csg* csg = e.Object(0).AsCsg();
    ASSERT_TRUE(csg);
    ASSERT_EQ(csg->children.size(), 3u);
    EXPECT_EQ(std::get<scene::Sphere>(csg->children[2].shape).center, glm::dvec3(2, 0, 0));
    EXPECT_EQ(e.Debug(), "");
}

TEST(Macro, ArgumentsAreEvaluatedOnceInTheCallersScope) {
    Eval e(
        "#declare Count = 0;\n"
        "#macro Next() #declare Count = Count + 1; Count #end\n"
        "#macro Twice(V) V + V #end\n"
        "#declare R = Twice(Next());\n"
        "#debug concat(str(R, 0, 0), \" \", str(Count, 0, 0))\n");
    EXPECT_EQ(e.Debug(), "2 1");
}

TEST(Macro, DeclaredObjectIsCopiedPerUse) {
    Eval e(
        "#declare Ball = sphere { 0, 1 }\n"
        "object { Ball translate x }\nobject { Ball translate -x }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.scene->objects.size(), 2u);
    EXPECT_EQ(e.Object(0).parentFromObject.ApplyPoint({0, 0, 0}), glm::dvec3(1, 0, 0));
    EXPECT_EQ(e.Object(1).parentFromObject.ApplyPoint({0, 0, 0}), glm::dvec3(-1, 0, 0));
}

TEST(Macro, WrongArgumentCountShowsTheDefinition) {
    Eval e("#macro Ball(C, R) sphere { C, R } #end\nBall(<0, 0, 0>)\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:2:1: error: macro 'Ball' takes 2 arguments, not 1\n"
              " Ball(<0, 0, 0>)\n"
              " ^~~~~~~~~~~~~~~\n"
              "test.pov:1:8: note: macro 'Ball' is defined here\n"
              " #macro Ball(C, R) sphere { C, R } #end\n"
              "        ^~~~\n");
}

TEST(Macro, ErrorsCarryTheCallStack) {
    Eval e(
        "#macro Inner(R) sphere { 0, R / Zero } #end\n"
        "#macro Outer(R) Inner(R * 2) #end\n"
        "Outer(1)\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:33: error: undeclared identifier 'Zero'\n"
              " #macro Inner(R) sphere { 0, R / Zero } #end\n"
              "                                 ^~~~\n"
              "test.pov:2:17: note: in macro 'Inner' called from here\n"
              " #macro Outer(R) Inner(R * 2) #end\n"
              "                 ^~~~~~~~~~~~\n"
              "test.pov:3:1: note: in macro 'Outer' called from here\n"
              " Outer(1)\n"
              " ^~~~~~~~\n");
}

TEST(Macro, ValueMacroThatEmitsTwoValuesLeavesTheSecondOver) {
    // Token level: A = 1, then the 2 stands where the #declare ended.
    Eval e("#macro Two() 1 2 #end\n#declare A = Two();\n");
    EXPECT_EQ(e.Headlines(), "test.pov:1:16: error: a float cannot stand at the top level of a scene\n");
}

TEST(Macro, ValueMacroThatEmitsNothingIsAnError) {
    Eval e("#macro None() #end\n#declare A = None();\n");
    EXPECT_EQ(e.Headlines(), "test.pov:2:20: error: unexpected ';', expected an expression\n");
}

TEST(Macro, MacroNameWithoutParentheses) {
    Eval e("#macro M() 1 #end\n#declare A = M;\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:2:14: error: macro 'M' is called with parentheses: M(...)\n");
}

TEST(Macro, CallingSomethingThatIsNotAMacro) {
    Eval e("#declare V = 1;\n#declare A = V(2);\n");
    EXPECT_EQ(e.Headlines(), "test.pov:2:14: error: 'V' is a float, not a macro\n");
}

}  // namespace
}  // namespace snell::interp::testing

namespace snell::interp::testing {
namespace {

TEST(Macro, TheSphereflakeBenchmarkSceneEvaluates) {
    // bench/sphereflake.pov at depth 3: 1 + 9 + 81 + 729 spheres in one union, each child
    // touching its parent.
    Options o;
    o.declares = {{"Depth", "3"}};
    Eval e(OnDisk{std::filesystem::path(SNELL_BENCH_DIR) / "sphereflake.pov"}, o);
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.diags.WarningCount(), 0u) << e.Messages();
    ASSERT_EQ(e.scene->objects.size(), 2u);  // the floor and the flake
    const scene::Csg* flake = e.Object(1).AsCsg();
    ASSERT_TRUE(flake);
    ASSERT_EQ(flake->children.size(), 820u);
    const auto& root = std::get<scene::Sphere>(flake->children[0].shape);
    const auto& child = std::get<scene::Sphere>(flake->children[1].shape);
    EXPECT_NEAR(glm::length(child.center - root.center), root.radius + child.radius, 1e-12);
    EXPECT_NEAR(child.radius, root.radius / 3, 1e-15);
}

}  // namespace
}  // namespace snell::interp::testing
