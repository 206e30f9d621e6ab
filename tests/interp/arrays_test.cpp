// Arrays and the random streams.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Array, InitialiseIndexAssign) {
    Eval e(
        "#declare A = array[3] {1, 2, 3};\n"
        "#declare B = array[2][3] { {1, 2, 3}, {4, 5, 6} };\n"
        "#declare A[1] = 20;\n"
        "#debug concat(str(A[1], 0, 0), \" \", str(B[1][2], 0, 0), \" \", str(A[2.9], 0, 0), "
        "\" \", str(dimensions(B), 0, 0), \" \", str(dimension_size(B, 2), 0, 0))\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Debug(), "20 6 3 2 3");
}

TEST(Array, CopiesAreIndependent) {
    Eval e(
        "#declare A = array[2] {1, 2};\n#declare C = A;\n#declare C[0] = 9;\n"
        "#debug concat(str(A[0], 0, 0), str(C[0], 0, 0))\n");
    EXPECT_EQ(e.Debug(), "19");
}

TEST(Array, RowsOfMultiDimensionalArrays) {
    Eval e(
        "#declare B = array[2][2] { {1, 2}, {3, 4} };\n#declare R = B[1];\n"
        "#debug str(R[0] + R[1], 0, 0)\n");
    EXPECT_EQ(e.Debug(), "7");
}

TEST(Array, ElementsMayBeObjectsAndIfdefChecksThem) {
    Eval e(
        "#declare O = array[3];\n#declare O[1] = sphere { 0, 1 }\n"
        "#ifdef (O[1]) object { O[1] translate x } #end\n"
        "#ifdef (O[0]) #debug \"wrong\" #end\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.scene->objects.size(), 1u);
    EXPECT_EQ(e.Debug(), "");
}

TEST(Array, ArraysPassToMacros) {
    Eval e(
        "#macro Sum(Arr) #local S = 0; #for (I, 0, dimension_size(Arr, 1) - 1) "
        "#local S = S + Arr[I]; #end S #end\n"
        "#declare A = array[4] {1, 2, 3, 4};\n#debug str(Sum(A), 0, 0)\n");
    EXPECT_EQ(e.Debug(), "10");
}

TEST(Array, Errors) {
    Eval e(
        "#declare A = array[3] {1, 2, 3};\n"
        "#declare X = A[3];\n"
        "#declare F = array[2] {1, 2, 3};\n"
        "#declare G = array[2] {1};\n"
        "#declare H = array[2];\n#declare Y = H[0];\n"
        "#declare Z = 5;\n#declare Z[0] = 1;\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:2:16: error: index 3 is outside the array (dimension 1 has 3 elements: "
              "0 to 2)\n"
              "test.pov:3:30: error: too many initialisers: dimension 1 has 2 elements\n"
              "test.pov:4:14: error: too few initialisers: dimension 1 has 2 elements, 1 given\n"
              "test.pov:6:14: error: this array element has not been given a value\n"
              "test.pov:8:10: error: 'Z' is a float, not an array\n");
}

TEST(Random, MatchesPovRaysStreams) {
    // Values printed by povray 3.7 for the same calls.
    Eval e(
        "#declare S = seed(0);\n"
        "#debug concat(str(rand(S), 0, 10), \" \", str(rand(S), 0, 10), \" \", str(rand(S), 0, "
        "10))\n"
        "#declare T = seed(42);\n#debug concat(\" \", str(rand(T), 0, 10))\n"
        "#declare U = seed(-5.7);\n#debug concat(\" \", str(rand(U), 0, 10))\n");
    EXPECT_EQ(e.Debug(), "0.0000028743 0.4665636845 0.2490702288 0.7235829112 0.8900528701");
}

TEST(Random, RandNeedsAStream) {
    EXPECT_EQ(Num("rand(3)"),
              "ERROR: test.pov:1:17: error: rand: not a random stream made by seed()\n");
}

}  // namespace
}  // namespace snell::interp::testing
