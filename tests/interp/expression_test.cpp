// Expressions: arithmetic, promotion between floats, vectors and colours, members, errors.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Expression, FloatArithmeticAndPrecedence) {
    EXPECT_EQ(Num("1 + 2 * 3"), "7.000000");
    EXPECT_EQ(Num("(1 + 2) * 3"), "9.000000");
    EXPECT_EQ(Num("10 - 4 - 3"), "3.000000");
    EXPECT_EQ(Num("12 / 3 / 2"), "2.000000");
    EXPECT_EQ(Num("-2 * 3"), "-6.000000");
    EXPECT_EQ(Num("+4"), "4.000000");
}

TEST(Expression, LogicAndComparisons) {
    EXPECT_EQ(Num("(1 < 2) & (3 > 2)"), "1.000000");
    EXPECT_EQ(Num("(1 = 2) | 0"), "0.000000");
    EXPECT_EQ(Num("!0"), "1.000000");
    EXPECT_EQ(Num("!3"), "0.000000");
    EXPECT_EQ(Num("2 > 1 ? 10 : 20"), "10.000000");
    EXPECT_EQ(Num("0 ? 10 : 1 ? 30 : 40"), "30.000000");
    EXPECT_EQ(Num("(1 != 2) + (2 <= 2) + (3 >= 4)"), "2.000000");
    // POV-Ray compares for equality within 1e-10.
    EXPECT_EQ(Num("(0.1 + 0.2 = 0.3)"), "1.000000");
}

TEST(Expression, FloatsPromoteToVectors) {
    EXPECT_EQ(Vec("<1, 2, 3> + 1"), "2.000, 3.000, 4.000");
    EXPECT_EQ(Vec("2 * <1, 2, 3>"), "2.000, 4.000, 6.000");
    EXPECT_EQ(Vec("<1, 2, 3> * <2, 0.5, 1>"), "2.000, 1.000, 3.000");
    EXPECT_EQ(Vec("-<1, 2, 3>"), "-1.000, -2.000, -3.000");
    EXPECT_EQ(Vec("x + 2 * y - z"), "1.000, 2.000, -1.000");
}

TEST(Expression, ShorterVectorsArePaddedWithZeros) {
    // As POV-Ray 3.7: <1,2> + <1,2,3> = <2,4,3>.
    EXPECT_EQ(Vec("<1, 2> + <1, 2, 3>"), "2.000, 4.000, 3.000");
}

TEST(Expression, ColoursHaveFiveComponents) {
    EXPECT_EQ(Vec("rgb <1, 0.5, 0.25> * 2", 5), "2.000, 1.000, 0.500, 0.000, 0.000");
    EXPECT_EQ(Vec("rgbf <1, 2, 3, 4>", 5), "1.000, 2.000, 3.000, 4.000, 0.000");
    // rgbt's fourth value is transmit.
    EXPECT_EQ(Vec("rgbt <1, 2, 3, 4>", 5), "1.000, 2.000, 3.000, 0.000, 4.000");
    EXPECT_EQ(Vec("rgbft <1, 2, 3, 4, 5>", 5), "1.000, 2.000, 3.000, 4.000, 5.000");
    EXPECT_EQ(Vec("rgb 0.5", 5), "0.500, 0.500, 0.500, 0.000, 0.000");
    EXPECT_EQ(Vec("color red 1 green 0.5", 5), "1.000, 0.500, 0.000, 0.000, 0.000");
    EXPECT_EQ(Vec("color rgb <1, 0, 0> filter 0.5 transmit 0.2", 5),
              "1.000, 0.000, 0.000, 0.500, 0.200");
    // A float colour fills all five components (POV-Ray: `color 0.5` is half transparent).
    EXPECT_EQ(Vec("color 0.5", 5), "0.500, 0.500, 0.500, 0.500, 0.500");
    // Anything combined with a colour is a colour.
    EXPECT_EQ(Vec("(rgb 1) + <0, 0, 0, 0.5>", 5), "1.000, 1.000, 1.000, 0.500, 0.000");
    // `rgb` takes the whole expression after it, as in POV-Ray: rgb (1 + <...>).
    EXPECT_EQ(Vec("rgb 1 + <0, 0, 0, 0.5>", 5), "1.000, 1.000, 1.000, 0.000, 0.000");
}

TEST(Expression, DeclaredColourWithModifiers) {
    Eval e(
        "#declare C = rgb <1, 0, 0> filter 0.5 transmit 0.2;\n"
        "#declare D = color C red 0.3;\n"
        "#debug vstr(5, D, \",\", 0, 2)\n");
    EXPECT_EQ(e.Debug(), "0.30,0.00,0.00,0.50,0.20");
}

TEST(Expression, Members) {
    EXPECT_EQ(Num("<1, 2, 3>.y"), "2.000000");
    EXPECT_EQ(Num("<1, 2, 3, 4, 5>.t"), "4.000000");
    EXPECT_EQ(Num("<1, 2, 3, 4, 5>.transmit"), "5.000000");
    EXPECT_EQ(Num("(rgbft <0.1, 0.2, 0.3, 0.4, 0.5>).filter"), "0.400000");
    EXPECT_EQ(Num("<4, 5>.v"), "5.000000");
    EXPECT_EQ(Num("(rgb <1, 1, 1>).gray"), "1.000000");
}

TEST(Expression, MemberBeyondTheVectorIsAnError) {
    EXPECT_EQ(Num("<1, 2>.z"),
              "ERROR: test.pov:1:12: error: '.z' needs 3 components, a 2-component vector has 2\n");
}

TEST(Expression, DivisionByZeroPointsAtTheDivisor) {
    Eval e("#declare Zero = 0;\n#declare A = 1 / Zero;\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:2:18: error: division by zero\n"
              " #declare A = 1 / Zero;\n"
              "                  ^~~~\n");
}

TEST(Expression, VectorComponentDivisionByZero) {
    EXPECT_EQ(Vec("<1, 2, 3> / <1, 0, 1>"),
              "ERROR: test.pov:1:28: error: division by zero (component 2)\n");
}

TEST(Expression, OverflowIsAnErrorNotInfinity) {
    EXPECT_EQ(Num("1e300 * 1e300"),
              "ERROR: test.pov:1:12: error: the result is too large to represent\n");
}

TEST(Expression, ComparisonsNeedFloats) {
    EXPECT_EQ(Num("<1, 2, 3> < 2"),
              "ERROR: test.pov:1:12: error: '<' compares floats, not a 3-component vector\n");
}

TEST(Expression, ArithmeticOnStringsIsAnError) {
    EXPECT_EQ(Print("\"a\" + \"b\""),
              "ERROR: test.pov:1:8: error: '+' needs numbers, not a string\n");
}

TEST(Expression, VectorComponentsMustBeFloats) {
    EXPECT_EQ(Vec("<1, <2, 3>, 4>"),
              "ERROR: test.pov:1:20: error: a vector component must be a float, not a "
              "2-component vector\n");
}

TEST(Expression, UndeclaredIdentifierSuggestsTheClosestName) {
    Eval e("#declare Radius = 1;\n#declare B = Radus * 2;\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:2:14: error: undeclared identifier 'Radus'\n"
              " #declare B = Radus * 2;\n"
              "              ^~~~~\n"
              "test.pov:2:14: note: did you mean 'Radius'?\n");
}

TEST(Expression, AFailedDeclarationDoesNotCascade) {
    // B fails; the uses of B later fail quietly: one error, not three.
    Eval e("#declare B = 1 / 0;\n#declare C = B + 1;\nsphere { 0, B }\n");
    EXPECT_FALSE(e.Ok());
    EXPECT_EQ(e.diags.ErrorCount(), 1u);
}

}  // namespace
}  // namespace snell::interp::testing
