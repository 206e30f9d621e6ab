// Diagnostics behaviour across the stage: recovery, limits, de-duplication, robustness.
#include "interp_test_util.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

TEST(Diagnostic, WarningInALoopIsReportedOnce) {
    Eval e("#for (I, 1, 1000) sphere { 0, 1 scale 1 } #end\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.diags.WarningCount(), 1u);
}

TEST(Diagnostic, AnErrorRepeatedInALoopIsReportedOnceAndStopsIt) {
    Eval e("#for (I, 1, 100000) #declare A = 1 / 0; #end\n#debug \"after\"\n");
    EXPECT_FALSE(e.Ok());
    ASSERT_EQ(e.diags.All().size(), 1u) << e.Messages();
    EXPECT_NE(e.diags.All()[0].message.find("then the loop was stopped"), std::string::npos)
        << e.Messages();
    EXPECT_EQ(e.Debug(), "");  // evaluation stopped there
}

TEST(Diagnostic, DistinctErrorsStillStopAtTheErrorLimit) {
    std::string text;
    for (int i = 0; i < 30; ++i) text += "#declare A" + std::to_string(i) + " = 1 / 0;\n";
    Eval e(text + "#debug \"after\"\n");
    EXPECT_EQ(e.diags.All().size(), 20u);
    EXPECT_EQ(e.Debug(), "");
}

TEST(Diagnostic, RecoveryKeepsTheRestOfTheBlock) {
    // The bad modifier is skipped; the sphere and the next object still get built, and the
    // pigment after the bad keyword is not taken for its argument.
    Eval e("sphere { 0, 1 colr 1 pigment { rgb 1 } translate x }\nbox { 0, 1 }\n");
    EXPECT_EQ(e.diags.ErrorCount(), 1u) << e.Messages();
}

TEST(Diagnostic, EmptyAndCommentOnlyFilesAreFine) {
    Eval a("");
    EXPECT_TRUE(a.Ok());
    EXPECT_TRUE(a.scene->objects.empty());
    Eval b("// nothing\n/* at all */\n");
    EXPECT_TRUE(b.Ok());
}

TEST(Diagnostic, SyntaxErrorsStopBeforeEvaluation) {
    Eval e("sphere { 0, 1 } }\n#debug \"evaluated\"\n");
    EXPECT_FALSE(e.Ok());
    EXPECT_EQ(e.Debug(), "");
    EXPECT_EQ(e.diags.ErrorCount(), 1u);
}

TEST(Diagnostic, HostileInputNeverThrows) {
    const char* inputs[] = {
        "#declare A = array[3] {1, 2, 3};",
        "sphere { <1,2,3,4,5>, 1 }",
        "sphere { 0, 1 matrix <1,2,3> }",
        "#macro M() M() #end M()",
        "#declare S = concat(\"a\", chr(0));",
        "union { object { } }",
        "camera { C }",
        "texture { }",
        "#include \"\"",
        "#for (I, 0, 1e18) #end",
        "#declare V = <1, 2>.q;",
        "sphere { 0, 1 transform x }",
        "light_source { }",
        "#switch (1) #end",
        "#macro A(X) #end A(B)",
        "global_settings { global_settings { } }",
    };
    for (const char* text : inputs) {
        Options o;
        o.budget.steps = 200000;
        Eval e(text, o);
        EXPECT_TRUE(e.Ok() || e.diags.ErrorCount() > 0) << text;
    }
}

}  // namespace
}  // namespace snell::interp::testing

namespace snell::interp::testing {
namespace {

TEST(Deferred, UnsupportedFeaturesInUnusedDeclarationsDoNoHarm) {
    // POV-Ray include files declare textures with patterns snell lacks; unused, they are fine.
    Eval e(
        "#declare Jade = texture { pigment { marble color_map { [0 rgb 0] [1 rgb 1] } } }\n"
        "#declare F = function { x * y }\n"
        "sphere { 0, 1 }\n");
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.diags.ErrorCount(), 0u);
}

TEST(Deferred, TheErrorAppearsWhereTheNameIsUsed) {
    Eval e(
        "#declare Jade = texture { pigment { crackle } }\n"
        "sphere { 0, 1 texture { Jade } }\n"
        "sphere { 0, 1 texture { Jade } }\n");
    EXPECT_FALSE(e.Ok());
    EXPECT_EQ(e.Messages(),
              "test.pov:1:37: error: the 'crackle' pattern is not supported by snell\n"
              " #declare Jade = texture { pigment { crackle } }\n"
              "                                     ^~~~~~~\n"
              "test.pov:2:25: note: reported here, where 'Jade' is used\n"
              " sphere { 0, 1 texture { Jade } }\n"
              "                         ^~~~\n");
}

TEST(Deferred, RealErrorsInADeclarationAreReportedAtOnce) {
    Eval e("#declare T = texture { pigment { crackle } finish { phong 1 / 0 } }\n");
    EXPECT_FALSE(e.Ok());
    EXPECT_EQ(e.diags.ErrorCount(), 2u) << e.Messages();
}

TEST(Deferred, OutsideADeclarationTheErrorIsImmediate) {
    Eval e("sphere { 0, 1 pigment { crackle } }\n");
    EXPECT_EQ(e.diags.ErrorCount(), 1u);
}

TEST(Deferred, LayeredTextureDeclarations) {
    Eval e(
        "#declare PinkAlabaster = texture { pigment { rgb 1 } }\n"
        "texture { pigment { granite color_map { [0 rgb 0] [1 rgbt 1] } } }\n"
        "sphere { 0, 1 texture { PinkAlabaster finish { phong 1 } } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Headlines(), "");
    const scene::Texture& t = *e.Object(0).texture;
    ASSERT_EQ(t.layers.size(), 2u);
    EXPECT_EQ(t.layers[0]->pigment.colour.rgb, glm::dvec3(1));
    // A finish after a layered texture identifier edits the top layer.
    EXPECT_EQ(t.layers[1]->pigment.kind, scene::PigmentKind::Pattern);
    EXPECT_EQ(t.layers[1]->finish.phong, 1.0);
    EXPECT_EQ(t.layers[0]->finish.phong, 0.0);
}

TEST(Deferred, IgnoredBlocksMayBeDeclared) {
    Eval e("#declare M = media { emission 1 }\nsphere { 0, 1 hollow interior { media { M } } }\n");
    EXPECT_TRUE(e.Ok()) << e.Messages();
}

}  // namespace
}  // namespace snell::interp::testing
