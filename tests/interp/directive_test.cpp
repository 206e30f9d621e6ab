// Directives: conditionals, loops, #switch, scoping of #declare and #local.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Directive, IfElseifElse) {
    Eval e(
        "#for (I, 0, 3)\n"
        "  #if (I = 0) #debug \"zero \"\n"
        "  #elseif (I = 1) #debug \"one \"\n"
        "  #elseif (I = 2) #debug \"two \"\n"
        "  #else #debug \"many \"\n"
        "  #end\n"
        "#end\n");
    EXPECT_EQ(e.Debug(), "zero one two many ");
}

TEST(Directive, ConditionMustBeAFloat) {
    // POV-Ray: "Float expected but vector or color expression found".
    Eval e("#if (<0, 1, 0>) #end\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:6: error: the #if condition must be a float, not a 3-component vector\n");
}

TEST(Directive, IfdefIfndefUndef) {
    Eval e(
        "#declare D = 1;\n"
        "#ifdef (D) #debug \"a\" #else #debug \"b\" #end\n"
        "#undef D\n"
        "#ifdef (D) #debug \"c\" #else #debug \"d\" #end\n"
        "#ifndef (Missing) #debug \"e\" #end\n");
    EXPECT_EQ(e.Debug(), "ade");
}

TEST(Directive, While) {
    Eval e(
        "#declare I = 0; #declare Sum = 0;\n"
        "#while (I < 10) #declare Sum = Sum + I; #declare I = I + 1; #end\n"
        "#debug str(Sum, 0, 0)\n");
    EXPECT_EQ(e.Debug(), "45");
}

TEST(Directive, ForWithSteps) {
    Eval e(
        "#for (I, 1, 10, 3) #debug str(I, 0, 0) #end #debug \"|\"\n"
        "#for (J, 3, 1, -1) #debug str(J, 0, 0) #end #debug \"|\"\n"
        "#for (K, 0, 1, 0.25) #debug concat(str(K, 0, 2), \" \") #end\n");
    EXPECT_EQ(e.Debug(), "14710|321|0.00 0.25 0.50 0.75 1.00 ");
}

TEST(Directive, ForToleratesRoundingAtTheEnd) {
    // 0.1 + 0.1 + 0.1 = 0.30000000000000004: POV-Ray still runs the last step (EPSILON).
    Eval e(
        "#declare N = 0; #for (I, 0, 0.3, 0.1) #declare N = N + 1; #end\n"
        "#debug str(N, 0, 0)\n");
    EXPECT_EQ(e.Debug(), "4");
}

TEST(Directive, ForLeavesTheVariableOneStepPastTheEnd) {
    Eval e("#for (I, 0, 1, 0.3) #end #debug str(I, 0, 1)\n");
    EXPECT_EQ(e.Debug(), "1.2");
}

TEST(Directive, ForThatDoesNotStartRunsNothing) {
    Eval e("#declare N = 0; #for (I, 1, 0) #declare N = N + 1; #end #debug str(N, 0, 0)\n");
    EXPECT_EQ(e.Debug(), "0");
}

TEST(Directive, ForBodyMayChangeTheVariable) {
    // As POV-Ray: the next value is the variable's current value plus the step.
    Eval e(
        "#declare K = 0; #for (I, 0, 5) #declare I = I + 1; #declare K = K + 1; #end\n"
        "#debug concat(str(K, 0, 0), \" \", str(I, 0, 0))\n");
    EXPECT_EQ(e.Debug(), "3 6");
}

TEST(Directive, ForZeroStepIsAnError) {
    Eval e("#for (I, 0, 10, 0)\n#end\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:17: error: the #for step must not be zero\n"
              " #for (I, 0, 10, 0)\n"
              "                 ^\n");
}

TEST(Directive, ForVariableIsLocalToTheMacro) {
    Eval e(
        "#macro F() #for (J, 1, 2) #end #end\nF()\n"
        "#ifdef (J) #debug \"global\" #else #debug \"local\" #end\n");
    EXPECT_EQ(e.Debug(), "local");
}

TEST(Directive, SwitchFallsThroughUntilBreak) {
    // Checked with povray 3.7: case 2 falls into case 3, stops at #break.
    Eval e(
        "#switch (2)\n"
        " #case (1) #debug \"1\"\n"
        " #case (2) #debug \"2\"\n"
        " #case (3) #debug \"3\"\n"
        " #break\n"
        " #case (4) #debug \"4\"\n"
        " #else #debug \"e\"\n"
        "#end\n");
    EXPECT_EQ(e.Debug(), "23");
}

TEST(Directive, SwitchFallsIntoElse) {
    Eval e("#switch (1) #case (1) #debug \"c\" #else #debug \"e\" #end\n");
    EXPECT_EQ(e.Debug(), "ce");
}

TEST(Directive, SwitchRangeAndElse) {
    Eval e(
        "#for (I, 0, 4)\n"
        "  #switch (I)\n"
        "    #case (0) #debug \"a\" #break\n"
        "    #range (2, 3) #debug \"r\" #break\n"
        "    #else #debug \"e\"\n"
        "  #end\n"
        "#end\n");
    EXPECT_EQ(e.Debug(), "aerre");
}

TEST(Directive, BreakLeavesWhileAndFor) {
    Eval e(
        "#declare N = 0;\n"
        "#while (1) #declare N = N + 1; #if (N > 3) #break #end #end\n"
        "#for (J, 1, 10) #if (J = 3) #break #end #end\n"
        "#debug concat(str(N, 0, 0), \" \", str(J, 0, 0))\n");
    EXPECT_EQ(e.Debug(), "4 3");
}

TEST(Directive, BreakOutsideALoopIsAnError) {
    Eval e("#break\n");
    EXPECT_EQ(e.Headlines(), "test.pov:1:1: error: #break outside #switch, #while or #for\n");
}

TEST(Directive, LocalIsLocalToTheMacro) {
    Eval e(
        "#declare A = 1;\n"
        "#macro SetLocal() #local A = 2; #debug str(A, 0, 0) #end\n"
        "SetLocal()\n"
        "#debug str(A, 0, 0)\n"
        "#macro SetGlobal() #declare A = 3; #end\n"
        "SetGlobal()\n"
        "#debug str(A, 0, 0)\n");
    EXPECT_EQ(e.Debug(), "213");
}

TEST(Directive, MacrosSeeTheirCallersLocals) {
    // POV-Ray scopes dynamically: a called macro sees (and #declare changes) the caller's
    // locals; a new name is global. Checked with povray 3.7.
    Eval e(
        "#macro Outer() #local W = 1; Inner() #debug str(W, 0, 0) #end\n"
        "#macro Inner() #declare W = 7; #declare G = 3; #end\n"
        "Outer()\n"
        "#ifdef (W) #debug \" W global\" #end\n"
        "#ifdef (G) #debug \" G global\" #end\n");
    EXPECT_EQ(e.Debug(), "7 G global");
}

TEST(Directive, DeclareChangesAnExistingLocal) {
    Eval e(
        "#macro M() #local Q = 1; #declare Q = 2; #debug str(Q, 0, 0) #end\nM()\n"
        "#ifdef (Q) #debug \" leaked\" #end\n");
    EXPECT_EQ(e.Debug(), "2");
}

TEST(Directive, ParametersPassedAsIdentifiersAreByReference) {
    // POV-Ray passes identifiers by reference: both #declare and #local on the parameter
    // change the caller's variable.
    Eval e(
        "#declare X = 1;\n"
        "#macro Inc(A) #declare A = A + 1; #end\n"
        "Inc(X) Inc(X)\n"
        "#macro SetL(A) #local A = 9; #end\n"
        "#declare Y = 1; SetL(Y)\n"
        "#debug concat(str(X, 0, 0), \" \", str(Y, 0, 0))\n");
    EXPECT_EQ(e.Debug(), "3 9");
}

TEST(Directive, ParametersPassedAsExpressionsAreValues) {
    Eval e(
        "#declare X = 1;\n#macro Set(A) #declare A = 5; #end\nSet(X + 0)\n"
        "#debug str(X, 0, 0)\n");
    EXPECT_EQ(e.Debug(), "1");
}

TEST(Directive, UndefOfAnUndefinedNameWarns) {
    Eval e("#undef Nothing\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Headlines(), "test.pov:1:8: warning: #undef of 'Nothing', which is not defined\n");
}

TEST(Directive, UndefInsideAMacroScope) {
    // #undef of a caller's local inside a nested scope must not disturb the scope marks.
    Eval e(
        "#macro Inner() #local Y = 2; #undef X #end\n"
        "#macro Outer() #local X = 1; Inner() #ifdef (X) #debug \"X\" #end #end\n"
        "Outer()\n"
        "#ifdef (X) #debug \"leak\" #end #ifdef (Y) #debug \"leakY\" #end\n");
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Debug(), "");
}

TEST(Directive, RedefiningABuiltinIsAnError) {
    Eval e("#declare x = 1;\n#declare pi = 3;\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:10: error: cannot redefine the built-in 'x'\n"
              "test.pov:2:10: error: cannot redefine the built-in 'pi'\n");
}

TEST(Directive, VersionAndDebug) {
    Eval e("#version 3.5;\n#debug str(version, 0, 1)\n");
    EXPECT_EQ(e.Debug(), "3.5");
    EXPECT_EQ(e.scene->version, 3.5);
}

TEST(Directive, WarningAndError) {
    Eval w("#warning \"careful\"\nsphere { 0, 1 }\n");
    EXPECT_TRUE(w.Ok());
    EXPECT_EQ(w.Headlines(), "test.pov:1:1: warning: careful\n");
    // #error stops evaluation, as in POV-Ray: the second error never happens.
    Eval e("#error \"stop here\"\n#declare A = 1 / 0;\n");
    EXPECT_FALSE(e.Ok());
    EXPECT_EQ(e.Headlines(), "test.pov:1:1: error: stop here\n");
}

TEST(Directive, DebugNeedsAString) {
    Eval e("#debug 5\n");
    EXPECT_EQ(e.Headlines(), "test.pov:1:8: error: #debug needs a string, not a float\n");
}

TEST(Directive, CommandLineDeclares) {
    Options o;
    o.declares = {{"N", "4"}, {"Name", "2.5 * 2"}};
    Eval e(
        "#ifndef (N) #declare N = 1; #end\n"
        "#debug concat(str(N, 0, 0), \" \", str(Name, 0, 1))\n",
        o);
    EXPECT_EQ(e.Debug(), "4 5.0");
}

TEST(Directive, DefaultTextureAppliesToLaterObjects) {
    Eval e("#default { finish { ambient 0.3 } }\nsphere { 0, 1 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_TRUE(e.Object(0).texture);
    EXPECT_EQ(e.Object(0).texture->finish.ambient.r, 0.3);
}

}  // namespace
}  // namespace snell::interp::testing
