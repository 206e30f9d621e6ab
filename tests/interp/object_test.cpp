// Objects: primitives, transforms, CSG, object copies, modifiers and their diagnostics.
#include "interp_test_util.h"

#include "interpreter/registry.h"

#include <gtest/gtest.h>

namespace snell::interp::testing {
namespace {

template <class Shape>
const Shape& ShapeOf(const scene::Object& o) {
    return std::get<Shape>(o.shape);
}

void ExpectNear(const glm::dvec3& a, const glm::dvec3& b, const char* what = "") {
    EXPECT_NEAR(a.x, b.x, 1e-12) << what;
    EXPECT_NEAR(a.y, b.y, 1e-12) << what;
    EXPECT_NEAR(a.z, b.z, 1e-12) << what;
}

TEST(Object, Primitives) {
    Eval e(
        "sphere { <0, 1, 0>, 0.5 }\n"
        "plane { <0, 2, 0>, -1 }\n"
        "box { <1, -1, 1>, <-1, 1, -1> }\n"
        "cylinder { 0, <0, 2, 0>, 0.5 open }\n"
        "cone { 0, 1, <0, 1, 0>, 0.25 }\n"
        "disc { <0, 0, 0>, <0, 0, 3>, 2, 1 }\n"
        "torus { 1, 0.25 sturm }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.scene->objects.size(), 7u);
    EXPECT_EQ(ShapeOf<scene::Sphere>(e.Object(0)).center, glm::dvec3(0, 1, 0));
    EXPECT_EQ(ShapeOf<scene::Sphere>(e.Object(0)).radius, 0.5);
    // POV-Ray normalises the plane normal and keeps the distance.
    EXPECT_EQ(ShapeOf<scene::Plane>(e.Object(1)).normal, glm::dvec3(0, 1, 0));
    EXPECT_EQ(ShapeOf<scene::Plane>(e.Object(1)).distance, -1.0);
    // Box corners are ordered.
    EXPECT_EQ(ShapeOf<scene::Box>(e.Object(2)).corner1, glm::dvec3(-1, -1, -1));
    EXPECT_EQ(ShapeOf<scene::Box>(e.Object(2)).corner2, glm::dvec3(1, 1, 1));
    EXPECT_TRUE(ShapeOf<scene::Cylinder>(e.Object(3)).open);
    EXPECT_EQ(ShapeOf<scene::Cone>(e.Object(4)).capRadius, 0.25);
    EXPECT_FALSE(ShapeOf<scene::Cone>(e.Object(4)).open);
    EXPECT_EQ(ShapeOf<scene::Disc>(e.Object(5)).normal, glm::dvec3(0, 0, 1));
    EXPECT_EQ(ShapeOf<scene::Disc>(e.Object(5)).holeRadius, 1.0);
    EXPECT_TRUE(ShapeOf<scene::Torus>(e.Object(6)).sturm);
}

TEST(Object, SourceRangesPointAtTheBlocks) {
    Eval e("sphere { 0, 1 }\n  box { 0, 1 }\n");
    ASSERT_TRUE(e.Ok());
    EXPECT_EQ(e.Object(1).range.begin, 18u);
    EXPECT_EQ(e.Object(1).range.end, 30u);
}

TEST(Object, TwoComponentVectorsGetZeroZ) {
    // POV-Ray accepts <1, 2> where a 3-vector is expected.
    Eval e("sphere { <1, 2>, 1 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(ShapeOf<scene::Sphere>(e.Object(0)).center, glm::dvec3(1, 2, 0));
}

TEST(Object, TransformsComposeInOrder) {
    Eval e("sphere { 0, 1 scale <2, 1, 1> rotate z * 90 translate y }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    // x -> scale -> <2,0,0> -> rotate z 90 -> <0,2,0> -> translate -> <0,3,0>
    ExpectNear(e.Object(0).parentFromObject.ApplyPoint({1, 0, 0}), {0, 3, 0});
}

TEST(Object, RotateIsXThenYThenZ) {
    Eval e("sphere { 0, 1 rotate <90, 90, 0> }\n");
    ASSERT_TRUE(e.Ok());
    // y -> rotate x 90 -> z -> rotate y 90 -> x
    ExpectNear(e.Object(0).parentFromObject.ApplyPoint({0, 1, 0}), {1, 0, 0});
}

TEST(Object, MatrixUsesPovRaysRowOrder) {
    Eval e(
        "box { 0, 1 matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 6, 7> }\n"
        "box { 0, 1 matrix <0, 1, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0> }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ExpectNear(e.Object(0).parentFromObject.ApplyPoint({0, 0, 0}), {5, 6, 7});
    // Row vectors: x maps to the first row <0, 1, 0>.
    ExpectNear(e.Object(1).parentFromObject.ApplyPoint({1, 0, 0}), {0, 1, 0});
}

TEST(Object, TransformBlocksAndInverse) {
    Eval e(
        "#declare T = transform { scale 2 translate x }\n"
        "sphere { 0, 1 transform T }\n"
        "sphere { 0, 1 transform { T inverse } }\n"
        "sphere { 0, 1 T }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ExpectNear(e.Object(0).parentFromObject.ApplyPoint({1, 0, 0}), {3, 0, 0});
    ExpectNear(e.Object(1).parentFromObject.ApplyPoint({3, 0, 0}), {1, 0, 0});
    ExpectNear(e.Object(2).parentFromObject.ApplyPoint({1, 0, 0}), {3, 0, 0});
}

TEST(Object, SingularScaleIsAnErrorAtTheArgument) {
    Eval e("sphere { 0, 1 scale <1, 0, 1> }\nbox { 0, 1 scale 0 }\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:21: error: 'scale' by <1, 0, 1> is singular: a zero factor flattens "
              "the object\n"
              " sphere { 0, 1 scale <1, 0, 1> }\n"
              "                     ^~~~~~~~~\n"
              "test.pov:2:18: error: 'scale' by <0, 0, 0> is singular: a zero factor flattens "
              "the object\n"
              " box { 0, 1 scale 0 }\n"
              "                  ^\n");
}

TEST(Object, SingularMatrixIsAnError) {
    Eval e("box { 0, 1 matrix <1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0> }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:19: error: this matrix is singular (it flattens space): it cannot "
              "transform an object\n");
}

TEST(Object, LiteralNoEffectModifiersWarn) {
    Eval e("sphere { 0, 1 scale 1 translate 0 rotate <0, 0, 0> }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Messages(),
              "test.pov:1:15: warning: 'scale 1' has no effect\n"
              " sphere { 0, 1 scale 1 translate 0 rotate <0, 0, 0> }\n"
              "               ^~~~~~~\n"
              "test.pov:1:23: warning: 'translate 0' has no effect\n"
              " sphere { 0, 1 scale 1 translate 0 rotate <0, 0, 0> }\n"
              "                       ^~~~~~~~~~~\n"
              "test.pov:1:35: warning: 'rotate 0' has no effect\n"
              " sphere { 0, 1 scale 1 translate 0 rotate <0, 0, 0> }\n"
              "                                   ^~~~~~~~~~~~~~~~\n");
}

TEST(Object, ComputedIdentityModifiersDoNotWarn) {
    // A loop's first `rotate I*60*y` is rotate 0: intentional, not a mistake.
    Eval e("#for (I, 0, 2) sphere { x, 0.1 rotate y * I * 60 } #end\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.diags.WarningCount(), 0u) << e.Messages();
}

TEST(Object, CsgChildrenAndFlags) {
    Eval e(
        "difference { box { -1, 1 } cylinder { -2 * z, 2 * z, 0.5 } no_shadow }\n"
        "intersection { sphere { 0, 1 } sphere { x, 1 inverse } hollow }\n"
        "merge { sphere { 0, 1 } sphere { x, 1 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.Object(0).AsCsg()->op, scene::CsgOp::Difference);
    EXPECT_EQ(e.Object(0).AsCsg()->children.size(), 2u);
    EXPECT_TRUE(e.Object(0).noShadow);
    EXPECT_TRUE(e.Object(1).AsCsg()->children[1].inverse);
    EXPECT_TRUE(e.Object(1).hollow);
    EXPECT_EQ(e.Object(2).AsCsg()->op, scene::CsgOp::Merge);
    EXPECT_EQ(e.scene->CountObjects(), 9u);
}

TEST(Object, LargeCsgKeepsEveryChildInOrder) {
    Eval e("union { #for (I, 0, 19999) sphere { <I, 0, 0>, 0.5 } #end }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Csg* csg = e.Object(0).AsCsg();
    ASSERT_EQ(csg->children.size(), 20000u);
    for (std::size_t i = 0; i < csg->children.size(); i += 997)
        EXPECT_EQ(ShapeOf<scene::Sphere>(csg->children[i]).center.x, static_cast<double>(i));
    EXPECT_EQ(ShapeOf<scene::Sphere>(csg->children.back()).center.x, 19999.0);
}

TEST(Object, EmptyCsgWarns) {
    Eval e("union { }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Headlines(), "test.pov:1:1: warning: union has no objects\n");
}

TEST(Object, ObjectCopiesKeepTheOriginalAndAddModifiers) {
    Eval e(
        "#declare Thing = union { sphere { 0, 1 } box { -0.5, 0.5 translate y } "
        "pigment { rgb <0, 1, 0> } }\n"
        "object { Thing translate x * 3 }\nobject { Thing scale 0.5 no_shadow }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.scene->objects.size(), 2u);
    ExpectNear(e.Object(0).parentFromObject.ApplyPoint({0, 0, 0}), {3, 0, 0});
    EXPECT_FALSE(e.Object(0).noShadow);
    EXPECT_TRUE(e.Object(1).noShadow);
    EXPECT_EQ(e.Object(1).AsCsg()->children.size(), 2u);
    // Both copies share the declared texture.
    EXPECT_EQ(e.Object(0).texture, e.Object(1).texture);
}

TEST(Object, ObjectNeedsAnObjectFirst) {
    Eval e("object { translate x }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:10: error: object { } needs an object first (a declared one or an "
              "object block), found keyword 'translate'\n");
}

TEST(Object, LightsInsideCsgMoveWithIt) {
    Eval e("union { sphere { 0, 1 } light_source { <0, 2, 0>, rgb 1 } translate x }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.scene->lights.size(), 1u);
    ExpectNear(e.scene->lights[0].position, {1, 2, 0});
}

TEST(Object, OpenAppliesToCylindersConesPrismsAndSors) {
    Eval e("sphere { 0, 1 open }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:15: error: 'open' applies to cylinder, cone, prism, isosurface and sor, "
              "not sphere\n");
}

TEST(Object, ObjectsCannotNestOutsideCsg) {
    Eval e("sphere { 0, 1 sphere { 0, 2 } }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:15: error: sphere cannot contain an object; use union { } to group "
              "objects\n");
}

TEST(Object, DegenerateCylinderIsAnError) {
    Eval e("cylinder { y, y, 1 }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:15: error: the cylinder's base and cap are the same point\n");
}

TEST(Object, UnsupportedObjectsAreErrors) {
    Eval e("julia_fractal { <0, 0, 0, 0> }\n");
    EXPECT_EQ(e.Headlines(), "test.pov:1:1: error: 'julia_fractal' is not supported by snell\n");
}

TEST(Object, IgnoredFeaturesWarn) {
    Eval e("rainbow { angle 42 }\nsphere { 0, 1 no_radiosity }\n");
    EXPECT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:1: warning: 'rainbow' is not supported by snell; ignored\n"
              "test.pov:2:15: warning: 'no_radiosity' is not supported by snell; ignored\n");
}

TEST(Object, TextFontsAreFoundWithoutTheirExtension) {
    // POV-Ray adds ".ttf": `ttf "timrom"` is timrom.ttf from Debian's fonts-povray.
    Eval e("text { ttf \"timrom\" \"A\" 0.1, 0 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const auto& text = std::get<scene::Text>(e.scene->objects[0].shape);
    EXPECT_NE(text.data->resolvedPath.find("timrom.ttf"), std::string::npos);
}

TEST(Object, VisibilityFlagsAreKept) {
    Eval e("sphere { 0, 1 no_image no_reflection double_illuminate }\n"
           "sphere { 0, 1 no_image off }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Object& a = e.scene->objects[0];
    EXPECT_TRUE(a.noImage && a.noReflection && a.doubleIlluminate);
    EXPECT_FALSE(e.scene->objects[1].noImage);
}

TEST(Object, ClippedByObjectsMoveWithTheLaterTransforms) {
    // The clip given after `translate x` is where it is written; the later scale applies to
    // both: in the sphere's own coordinates the box sits at -x/2 .. scaled by 1/2.
    Eval e("sphere { 0, 1 translate x clipped_by { box { -1, 1 } } scale 2 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Object& o = e.scene->objects[0];
    ASSERT_TRUE(o.clipping);
    ASSERT_EQ(o.clipping->clippedBy.size(), 1u);
    glm::dvec3 corner = (o.parentFromObject * o.clipping->clippedBy[0].parentFromObject)
                            .ApplyPoint({1, 1, 1});
    ExpectNear(corner, {2, 2, 2});
}

TEST(Object, ClippedByBoundedByUsesTheBound) {
    Eval e("sphere { 0, 1 bounded_by { box { -1, 1 } } clipped_by { bounded_by } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Object& o = e.scene->objects[0];
    ASSERT_TRUE(o.clipping);
    EXPECT_EQ(o.clipping->clippedBy.size(), 1u);
    EXPECT_EQ(o.clipping->boundedBy.size(), 1u);
}

TEST(Object, ClippedByTakesOnlyObjects) {
    Eval e("sphere { 0, 1 clipped_by { 3 } }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:28: error: clipped_by takes objects or 'bounded_by', not a float\n");
}

TEST(Object, SkySphereAndFogsAreKept) {
    Eval e(
        "sky_sphere { pigment { gradient y } pigment { rgbt 1 } emission 0.5 rotate 10*x }\n"
        "fog { distance 10 rgbf <1, 0.5, 0, 0.2> }\n"
        "fog { fog_type 2 distance 3 rgb 1 fog_offset 0.5 fog_alt 0.4 up z rotate 90*x }\n"
        "fog { distance 0 rgb 1 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_NE(e.scene->skySphere, nullptr);
    EXPECT_EQ(e.scene->skySphere->pigments.size(), 2u);
    EXPECT_DOUBLE_EQ(e.scene->skySphere->emission.y, 0.5);
    ASSERT_EQ(e.scene->fogs.size(), 2u);  // distance 0 is no fog (warned)
    EXPECT_DOUBLE_EQ(e.scene->fogs[0].colour.filter, 0.2);
    EXPECT_EQ(e.scene->fogs[1].type, 2);
    EXPECT_NEAR(e.scene->fogs[1].up.y, -1.0, 1e-12);  // z rotated by 90 about x
    EXPECT_EQ(e.Headlines(),
              "test.pov:4:1: warning: a fog without a positive distance has no effect\n");
}

TEST(Object, DeclaredSkySpheresAreValues) {
    Eval e(
        "#declare S = sky_sphere { pigment { rgb 1 } pigment { rgbt 0.5 } }\n"
        "sphere { 0, 1 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.scene->skySphere, nullptr);  // declaring is not placing
    Eval f(
        "#declare S = sky_sphere { pigment { rgb 1 } pigment { rgbt 0.5 } }\n"
        "sky_sphere { S emission 2 }\n");
    ASSERT_TRUE(f.Ok()) << f.Messages();
    ASSERT_NE(f.scene->skySphere, nullptr);
    EXPECT_EQ(f.scene->skySphere->pigments.size(), 2u);
    EXPECT_DOUBLE_EQ(f.scene->skySphere->emission.x, 2.0);
}

TEST(Object, MisspeltModifierSuggestsTheKeyword) {
    Eval e("sphere { 0, 1 tranlsate x }\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:15: error: unknown keyword 'tranlsate' in sphere\n"
              " sphere { 0, 1 tranlsate x }\n"
              "               ^~~~~~~~~\n"
              "test.pov:1:15: note: did you mean 'translate'?\n");
}

TEST(Object, MisspeltBlockSuggestsTheKeyword) {
    Eval e("sphere {\n  0, 1\n  pigmnet { rgb 1 }\n}\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:3:3: error: unknown keyword 'pigmnet'\n"
              "   pigmnet { rgb 1 }\n"
              "   ^~~~~~~\n"
              "test.pov:3:3: note: did you mean 'pigment'?\n");
}

TEST(Object, KeywordFromAnotherBlockSaysWhereItBelongs) {
    Eval e("camera { location <0, 0, -5> radius 3 }\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:30: error: 'radius' is not allowed in camera\n"
              " camera { location <0, 0, -5> radius 3 }\n"
              "                              ^~~~~~\n"
              "test.pov:1:30: note: 'radius' belongs in light_source\n");
}

TEST(Object, SeveralErrorsInOneRun) {
    Eval e(
        "sphere { 0, Missing1 }\nbox { 0, 1 colr rgb 1 }\ncylinder { 0, y, Missing2 }\n"
        "sphere { 0, 1 }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:13: error: undeclared identifier 'Missing1'\n"
              "test.pov:2:12: error: unknown keyword 'colr' in box\n"
              "test.pov:3:18: error: undeclared identifier 'Missing2'\n");
}

TEST(Object, MissingArgumentPointsAtTheEndOfTheBlock) {
    Eval e("sphere { 0 }\n");
    EXPECT_EQ(e.Messages(),
              "test.pov:1:12: error: expected the radius of the sphere (a float), found the end "
              "of the block\n"
              " sphere { 0 }\n"
              "            ^\n");
}

TEST(Object, ValueAtTopLevelIsAnError) {
    Eval e("pigment { rgb 1 }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:1: error: a pigment cannot stand at the top level of a scene\n");
}

}  // namespace
}  // namespace snell::interp::testing

namespace snell::interp::testing {
namespace {

TEST(Object, DeclaredLightThroughObject) {
    Eval e("#declare L = light_source { <0, 5, 0>, rgb 1 }\nobject { L translate x }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.scene->lights.size(), 1u);
    EXPECT_EQ(e.scene->lights[0].position, glm::dvec3(1, 5, 0));
}

TEST(Object, DefaultStatementSetsTheDefaultTexture) {
    Eval e(
        "default { finish { ambient 0 } pigment { rgb <1, 0, 0> } }\nsphere { 0, 1 }\n"
        "sphere { 0, 1 finish { diffuse 0.9 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Object(0).texture->finish.ambient, glm::dvec3(0));
    EXPECT_EQ(e.Object(0).texture->pigment.colour.rgb, glm::dvec3(1, 0, 0));
    // An object's own finish starts from the default texture too.
    EXPECT_EQ(e.Object(1).texture->finish.ambient, glm::dvec3(0));
    EXPECT_EQ(e.Object(1).texture->finish.diffuse, 0.9);
}

TEST(Object, BlockKeywordWithoutBraces) {
    Eval e("sphere { 0, 1 pigment }\n");
    EXPECT_EQ(e.Headlines(), "test.pov:1:15: error: 'pigment' must be followed by { ... }\n");
}

TEST(Object, KeywordHelpComesFromTheRegistry) {
    std::string help = KeywordHelp("translate");
    EXPECT_NE(help.find("translate <vector>"), std::string::npos) << help;
    EXPECT_NE(help.find("in: object texture pigment camera light_source transform material"),
              std::string::npos)
        << help;
    EXPECT_NE(KeywordHelp("sphere").find("a block"), std::string::npos);
    EXPECT_EQ(KeywordHelp("no_such_keyword"), "");
}

}  // namespace
}  // namespace snell::interp::testing
