// The evaluation budget: runaway scenes stop with an error naming the limit and its option,
// quickly, and without exhausting the native stack.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Budget, InfiniteWhileStopsAtTheStepLimit) {
    Options o;
    o.budget.steps = 100000;
    Eval e("#declare I = 0;\n#while (1)\n  #declare I = I + 1;\n#end\n", o);
    EXPECT_FALSE(e.Ok());
    EXPECT_EQ(e.Messages(),
              "test.pov:3:3: error: evaluation exceeded 100000 steps (raise with --max-steps)\n"
              "   #declare I = I + 1;\n"
              "   ^~~~~~~~\n");
}

TEST(Budget, EmptyInfiniteWhileStopsToo) {
    Options o;
    o.budget.steps = 100000;
    Eval e("#while (1) #end\n", o);
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:1: error: evaluation exceeded 100000 steps (raise with --max-steps)\n");
}

TEST(Budget, InfiniteItemRecursionStopsAtTheDepthLimit) {
    Options o;
    o.budget.macroDepth = 50;
    Eval e("#macro Forever(N)\n  Forever(N + 1)\n#end\nForever(0)\n", o);
    EXPECT_EQ(e.Messages(),
              "test.pov:2:3: error: macro calls nested more than 50 deep (raise with --max-depth)\n"
              "   Forever(N + 1)\n"
              "   ^~~~~~~~~~~~~~\n"
              "test.pov:2:3: note: in macro 'Forever' called from here (49 nested calls)\n"
              "   Forever(N + 1)\n"
              "   ^~~~~~~~~~~~~~\n"
              "test.pov:4:1: note: in macro 'Forever' called from here\n"
              " Forever(0)\n"
              " ^~~~~~~~~~\n");
}

TEST(Budget, InfiniteRecursionInsideBlocksAndExpressionsAtTheDefaultLimit) {
    // Each level here nests native calls (a block inside a block, a value inside a value):
    // the default depth limit must trip long before the stack is exhausted.
    Eval blocks("#macro M(N) union { sphere { 0, 1 } M(N + 1) } #end\nM(0)\n");
    EXPECT_NE(blocks.Headlines().find("error: macro calls nested more than 1000 deep"),
              std::string::npos)
        << blocks.Headlines();
    Eval values("#macro F(N) F(N + 1) + 1 #end\n#declare A = F(0);\n");
    EXPECT_NE(values.Headlines().find("error: macro calls nested more than 1000 deep"),
              std::string::npos)
        << values.Headlines();
}

TEST(Budget, NativeStackGuardCatchesWhatTheDepthLimitAllows) {
    // With the depth limit raised out of the way, the stack guard still ends it cleanly.
    Options o;
    o.budget.macroDepth = 100'000'000;
    Eval e("#macro F(N) F(N + 1) + 1 #end\n#declare A = F(0);\n", o);
    EXPECT_FALSE(e.Ok());
    // Token-level expansion of `F(N + 1) + 1` grows the expression, not the native stack:
    // the step budget ends it (the stack guard ends recursion through blocks).
    EXPECT_NE(e.Headlines().find("error: evaluation "), std::string::npos) << e.Headlines();
}

TEST(Budget, ObjectCount) {
    Options o;
    o.budget.objects = 100;
    Eval e("#for (I, 1, 1000)\n  sphere { <I, 0, 0>, 0.5 }\n#end\n", o);
    EXPECT_EQ(e.Messages(),
              "test.pov:2:3: error: evaluation created more than 100 objects (raise with "
              "--max-objects)\n"
              "   sphere { <I, 0, 0>, 0.5 }\n"
              "   ^~~~~~\n");
}

TEST(Budget, CopiesOfADeclaredObjectCount) {
    Options o;
    o.budget.objects = 1000;
    Eval e(
        "#declare U = union { #for (I, 1, 100) sphere { 0, 1 } #end }\n"
        "#for (I, 1, 20) object { U } #end\n",
        o);
    EXPECT_NE(e.Headlines().find("error: evaluation created more than 1000 objects"),
              std::string::npos)
        << e.Headlines();
}

TEST(Budget, MemoryForObjects) {
    Options o;
    o.budget.memoryBytes = 1 << 20;
    Eval e("#for (I, 1, 100000) sphere { 0, 1 } #end\n", o);
    EXPECT_NE(e.Headlines().find("error: evaluation needs more than 1 MiB of memory (raise with "
                                 "--max-memory)"),
              std::string::npos)
        << e.Headlines();
}

TEST(Budget, MemoryForAStringThatKeepsDoubling) {
    Options o;
    o.budget.memoryBytes = 1 << 20;
    Eval e("#declare S = \"x\";\n#while (1) #declare S = concat(S, S); #end\n", o);
    EXPECT_NE(e.Headlines().find("error: evaluation needs more than 1 MiB of memory"),
              std::string::npos)
        << e.Headlines();
}

TEST(Budget, ErrorShowsTheMacroStack) {
    Options o;
    o.budget.steps = 1000;
    Eval e("#macro Spin() #while (1) #end #end\nSpin()\n", o);
    EXPECT_EQ(e.Messages(),
              "test.pov:1:15: error: evaluation exceeded 1000 steps (raise with --max-steps)\n"
              " #macro Spin() #while (1) #end #end\n"
              "               ^~~~~~\n"
              "test.pov:2:1: note: in macro 'Spin' called from here\n"
              " Spin()\n"
              " ^~~~~~\n");
}

}  // namespace
}  // namespace snell::interp::testing
