// Built-in constants and functions: values (checked against POV-Ray 3.7) and argument errors.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Builtin, Constants) {
    EXPECT_EQ(Num("pi"), "3.141593");
    EXPECT_EQ(Print("concat(str(true,0,0), str(false,0,0), str(on,0,0), str(off,0,0), "
                    "str(yes,0,0), str(no,0,0))"),
              "101010");
    EXPECT_EQ(Vec("x"), "1.000, 0.000, 0.000");
    EXPECT_EQ(Vec("y"), "0.000, 1.000, 0.000");
    EXPECT_EQ(Vec("z"), "0.000, 0.000, 1.000");
    EXPECT_EQ(Vec("t", 4), "0.000, 0.000, 0.000, 1.000");
    EXPECT_EQ(Vec("u", 2), "1.000, 0.000");
    EXPECT_EQ(Vec("v", 2), "0.000, 1.000");
    EXPECT_EQ(Num("version"), "3.700000");
    EXPECT_EQ(Num("clock_delta"), "0.000000");
}

TEST(Builtin, ClockAndImageSizeComeFromTheOptions) {
    Options o;
    o.animation.clock = 0.25;
    o.imageWidth = 640;
    o.imageHeight = 480;
    Eval e("#debug concat(str(clock, 0, 2), \" \", str(image_width / image_height, 0, 4))\n", o);
    EXPECT_EQ(e.Debug(), "0.25 1.3333");
    // Defaults: POV-Ray's 160x120, so `right x*image_width/image_height` checks cleanly.
    EXPECT_EQ(Num("image_width / image_height"), "1.333333");
}

TEST(Builtin, AnimationIdentifiersComeFromTheOptions) {
    Options o;
    o.animation = {0.5, 0.25, true, 3, 1, 5, 0.0, 1.0};
    Eval e("#debug concat(str(clock, 0, 2), \" \", str(clock_delta, 0, 2), \" \", "
           "str(clock_on, 0, 0), \" \", str(frame_number, 0, 0), \" \", "
           "str(initial_frame, 0, 0), \" \", str(final_frame, 0, 0), \" \", "
           "str(initial_clock, 0, 1), \" \", str(final_clock, 0, 1))\n",
           o);
    EXPECT_EQ(e.Debug(), "0.50 0.25 1 3 1 5 0.0 1.0");
}

TEST(Builtin, Trigonometry) {
    EXPECT_EQ(Num("sin(pi / 2)"), "1.000000");
    EXPECT_EQ(Num("cos(0)"), "1.000000");
    EXPECT_EQ(Num("tan(pi / 4)"), "1.000000");
    EXPECT_EQ(Num("asin(1)"), "1.570796");
    EXPECT_EQ(Num("acos(1)"), "0.000000");
    EXPECT_EQ(Num("atan(1)"), "0.785398");
    EXPECT_EQ(Num("atan2(1, 1)"), "0.785398");
    EXPECT_EQ(Num("sinh(0) + cosh(0) + tanh(0)"), "1.000000");
    EXPECT_EQ(Num("radians(180)"), "3.141593");
    EXPECT_EQ(Num("degrees(pi)"), "180.000000");
}

TEST(Builtin, Arithmetic) {
    EXPECT_EQ(Num("sqrt(16)"), "4.000000");
    EXPECT_EQ(Num("pow(2, 10)"), "1024.000000");
    EXPECT_EQ(Num("exp(0)"), "1.000000");
    EXPECT_EQ(Num("log(100)"), "2.000000");  // log is base 10 in POV-Ray
    EXPECT_EQ(Num("ln(1)"), "0.000000");
    EXPECT_EQ(Num("abs(-3)"), "3.000000");
    EXPECT_EQ(Num("min(3, 1, 2)"), "1.000000");
    EXPECT_EQ(Num("max(3, 1, 2)"), "3.000000");
    EXPECT_EQ(Num("min(3)"), "3.000000");
    EXPECT_EQ(Num("floor(-1.5)"), "-2.000000");
    EXPECT_EQ(Num("ceil(-1.5)"), "-1.000000");
    // POV-Ray: int truncates, mod is fmod, div truncates.
    EXPECT_EQ(Num("int(-2.5)"), "-2.000000");
    EXPECT_EQ(Num("mod(-7, 3)"), "-1.000000");
    EXPECT_EQ(Num("div(-7, 2)"), "-3.000000");
}

TEST(Builtin, Select) {
    EXPECT_EQ(Num("select(-1, 1, 2)"), "1.000000");
    EXPECT_EQ(Num("select(0, 1, 2)"), "2.000000");
    EXPECT_EQ(Num("select(-1, 1, 2, 3)"), "1.000000");
    EXPECT_EQ(Num("select(0, 1, 2, 3)"), "2.000000");
    EXPECT_EQ(Num("select(5, 1, 2, 3)"), "3.000000");
}

TEST(Builtin, Vectors) {
    EXPECT_EQ(Num("vlength(<3, 4, 0>)"), "5.000000");
    EXPECT_EQ(Vec("vnormalize(<0, 0, 5>)"), "0.000, 0.000, 1.000");
    EXPECT_EQ(Num("vdot(<1, 2, 3>, <4, 5, 6>)"), "32.000000");
    EXPECT_EQ(Vec("vcross(x, y)"), "0.000, 0.000, 1.000");
    // POV-Ray 3.7: vrotate(x, 90*y) and vaxis_rotate(x, y, 90) both give <0, 0, -1>.
    EXPECT_EQ(Vec("vrotate(<1, 0, 0>, <0, 90, 0>)"), "0.000, 0.000, -1.000");
    EXPECT_EQ(Vec("vaxis_rotate(<1, 0, 0>, <0, 1, 0>, 90)"), "0.000, 0.000, -1.000");
    EXPECT_EQ(Vec("vrotate(x, <0, 0, 90>)"), "0.000, 1.000, 0.000");
    // A float argument is a vector with three equal components, as in POV-Ray.
    EXPECT_EQ(Num("vlength(1)"), "1.732051");
}

TEST(Builtin, NormalizingZeroWarnsAndGivesZero) {
    Eval e("#debug vstr(3, vnormalize(<0, 0, 0>), \",\", 0, 1)\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Debug(), "0.0,0.0,0.0");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:27: warning: vnormalize of a zero-length vector gives <0, 0, 0>\n");
}

TEST(Builtin, Strings) {
    EXPECT_EQ(Print("concat(\"snell\", \" \", \"scene\")"), "snell scene");
    EXPECT_EQ(Num("strlen(\"abc\")"), "3.000000");
    EXPECT_EQ(Print("substr(\"hello\", 2, 3)"), "ell");
    EXPECT_EQ(Print("strupr(\"ab\")"), "AB");
    EXPECT_EQ(Print("strlwr(\"AB\")"), "ab");
    EXPECT_EQ(Print("chr(65)"), "A");
    EXPECT_EQ(Num("asc(\"A\")"), "65.000000");
    EXPECT_EQ(Num("val(\"2.5\")"), "2.500000");
    EXPECT_EQ(Num("val(\"abc\")"), "0.000000");
}

TEST(Builtin, StrFormatsLikePovRay) {
    // Outputs checked against povray 3.7.
    EXPECT_EQ(Print("str(1/3, 0, -1)"), "0.333333");
    EXPECT_EQ(Print("str(12.5, 8, 2)"), "   12.50");
    EXPECT_EQ(Print("str(3, -5, 1)"), "003.0");
    EXPECT_EQ(Print("str(2.5, 0, 0)"), "2");
    EXPECT_EQ(Print("vstr(2, <1, 2>, \", \", 0, -1)"), "1.000000, 2.000000");
    EXPECT_EQ(Print("vstr(3, <1, 2>, \",\", 0, 0)"), "1,2,0");
}

TEST(Builtin, DefinedTakesAnIdentifier) {
    Eval e(
        "#declare A = 1;\n"
        "#debug concat(str(defined(A), 0, 0), str(defined(B), 0, 0), str(defined(pi), 0, 0))\n");
    EXPECT_EQ(e.Debug(), "101");
}

TEST(Builtin, WrongArityIsReportedAtTheCall) {
    Eval e("#declare A = sqrt(1, 2);\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:14: error: 'sqrt' takes 1 argument, not 2\n"
              " #declare A = sqrt(1, 2);\n"
              "              ^~~~~~~~~~\n");
    EXPECT_EQ(Num("select(1, 2)"),
              "ERROR: test.pov:1:12: error: 'select' takes 3 or 4 arguments, not 2\n");
    EXPECT_EQ(Print("concat()"),
              "ERROR: test.pov:1:8: error: 'concat' takes at least 1 "
              "argument, not 0\n");
}

TEST(Builtin, WrongTypeIsReportedAtTheArgument) {
    Eval e("#declare A = sin(\"x\");\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:18: error: argument 1 of 'sin' must be a float, not a string\n"
              " #declare A = sin(\"x\");\n"
              "                  ^~~\n");
    EXPECT_EQ(
        Print("concat(\"a\", 1)"),
        "ERROR: test.pov:1:20: error: argument 2 of 'concat' must be a string, not a float\n");
}

TEST(Builtin, DomainErrors) {
    EXPECT_EQ(Num("sqrt(-1)"),
              "ERROR: test.pov:1:17: error: sqrt: the argument must not be negative\n");
    EXPECT_EQ(Num("ln(0)"), "ERROR: test.pov:1:15: error: ln: the argument must be positive\n");
    EXPECT_EQ(Num("asin(2)"),
              "ERROR: test.pov:1:17: error: asin: the argument must lie in [-1, 1]\n");
    EXPECT_EQ(Num("mod(1, 0)"), "ERROR: test.pov:1:19: error: mod: division by zero\n");
    EXPECT_EQ(Num("exp(1000)"),
              "ERROR: test.pov:1:12: error: 'exp' gives a result that is not a finite number\n");
    EXPECT_EQ(Print("substr(\"abc\", 2, 5)"),
              "ERROR: test.pov:1:25: error: substr: length runs past the end of the string\n");
}

TEST(Builtin, UnknownFunctionSuggestsAName) {
    Eval e("#declare A = sqr(4);\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:14: error: unknown function or macro 'sqr'\n"
              " #declare A = sqr(4);\n"
              "              ^~~\n"
              "test.pov:1:14: note: did you mean 'sqrt'?\n");
}

}  // namespace
}  // namespace snell::interp::testing
