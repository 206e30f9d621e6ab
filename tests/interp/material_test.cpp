// Textures, pigments, finishes, interiors: POV-Ray's attachment rules, folding of transforms
// into the texture placement, CSG inheritance, the snell extensions and the gotcha warnings.
#include "interp_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace snell::interp::testing {
namespace {

using scene::Transform;

/// Where the pigment pattern of object `o` sits in the world: pattern -> world.
Transform WorldFromPigment(const scene::Object& o) {
    return o.parentFromObject * o.objectFromTexture * o.texture->objectFromTexture *
           o.texture->pigment.textureFromPigment;
}

void ExpectPoint(const Transform& t, glm::dvec3 p, glm::dvec3 expected) {
    glm::dvec3 q = t.ApplyPoint(p);
    EXPECT_NEAR(q.x, expected.x, 1e-12);
    EXPECT_NEAR(q.y, expected.y, 1e-12);
    EXPECT_NEAR(q.z, expected.z, 1e-12);
}

TEST(Material, TextureBeforeATransformMovesWithTheObject) {
    Eval e(
        "sphere { 0, 1 pigment { checker rgb 0, rgb 1 } translate <2, 0, 0> }\n"
        "sphere { 0, 1 translate <2, 0, 0> pigment { checker rgb 0, rgb 1 } }\n"
        "sphere { 0, 1 texture { pigment { checker rgb 0, rgb 1 scale 0.5 } } scale 2 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ExpectPoint(WorldFromPigment(e.Object(0)), {0, 0, 0}, {2, 0, 0});
    ExpectPoint(WorldFromPigment(e.Object(1)), {0, 0, 0}, {0, 0, 0});
    ExpectPoint(WorldFromPigment(e.Object(1)), {1, 0, 0}, {1, 0, 0});
    ExpectPoint(WorldFromPigment(e.Object(2)), {1, 1, 1}, {1, 1, 1});
}

TEST(Material, PigmentInAnObjectEditsTheCurrentPigment) {
    // POV-Ray edits the existing pigment in place; its transforms apply where the pattern
    // already is. Checked with povray 3.7: the checker edges land at 2k + 1.
    Eval e(
        "plane { y, 0 pigment { checker rgb 0, rgb 1 } translate x * 0.5 pigment { scale 2 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Object& o = e.Object(0);
    EXPECT_EQ(o.texture->pigment.kind, scene::PigmentKind::Checker);
    EXPECT_EQ(o.texture->pigment.checker[1].rgb, glm::dvec3(1));
    ExpectPoint(WorldFromPigment(o), {0, 0, 0}, {1, 0, 0});
    ExpectPoint(WorldFromPigment(o), {1, 0, 0}, {3, 0, 0});
}

TEST(Material, FinishInATextureStartsFromTheDeclaredFinish) {
    Eval e(
        "#declare T = texture { pigment { rgb 1 } finish { phong 1 specular 0.5 } }\n"
        "sphere { 0, 1 texture { T finish { reflection 0.5 } } }\n"
        "sphere { 0, 1 texture { T } finish { diffuse 0.2 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Finish& a = e.Object(0).texture->finish;
    EXPECT_EQ(a.phong, 1.0);
    EXPECT_EQ(a.specular, 0.5);
    EXPECT_EQ(a.reflection.max, glm::dvec3(0.5));
    const scene::Finish& b = e.Object(1).texture->finish;
    EXPECT_EQ(b.phong, 1.0);
    EXPECT_EQ(b.diffuse, 0.2);
}

TEST(Material, DeclaredFinishIsNotChangedByItsUses) {
    Eval e(
        "#declare F = finish { phong 1 }\n"
        "sphere { 0, 1 finish { F ambient 0.5 } }\n"
        "sphere { 0, 1 finish { F } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Object(0).texture->finish.ambient, glm::dvec3(0.5));
    EXPECT_EQ(e.Object(1).texture->finish.ambient, glm::dvec3(0.1));
}

TEST(Material, CsgChildrenWithoutATextureInherit) {
    Eval e(
        "union { sphere { 0, 1 } sphere { x, 1 pigment { rgb <1, 0, 0> } } "
        "pigment { rgb <0, 0, 1> } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Object& u = e.Object(0);
    ASSERT_TRUE(u.texture);
    EXPECT_EQ(u.texture->pigment.colour.rgb, glm::dvec3(0, 0, 1));
    EXPECT_FALSE(u.AsCsg()->children[0].texture);  // null: inherits the union's
    ASSERT_TRUE(u.AsCsg()->children[1].texture);
    EXPECT_EQ(u.AsCsg()->children[1].texture->pigment.colour.rgb, glm::dvec3(1, 0, 0));
}

TEST(Material, ColoursAndChecker) {
    Eval e(
        "sphere { 0, 1 pigment { color rgb <1, 0, 0> } }\n"
        "sphere { 0, 1 pigment { rgbf <1, 1, 1, 0.9> } }\n"
        "sphere { 0, 1 pigment { checker } }\n"
        "sphere { 0, 1 pigment { checker rgb 1 } }\n"
        "sphere { 0, 1 pigment { checker rgb <1, 0, 0>, rgb <0, 0, 1> } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Object(0).texture->pigment.colour.rgb, glm::dvec3(1, 0, 0));
    EXPECT_EQ(e.Object(1).texture->pigment.colour.filter, 0.9);
    // POV-Ray's default checker colours are blue and green (checked with povray 3.7).
    EXPECT_EQ(e.Object(2).texture->pigment.checker[0].rgb, glm::dvec3(0, 0, 1));
    EXPECT_EQ(e.Object(2).texture->pigment.checker[1].rgb, glm::dvec3(0, 1, 0));
    EXPECT_EQ(e.Object(3).texture->pigment.checker[0].rgb, glm::dvec3(1));
    EXPECT_EQ(e.Object(3).texture->pigment.checker[1].rgb, glm::dvec3(0, 1, 0));
    EXPECT_EQ(e.Object(4).texture->pigment.checker[1].rgb, glm::dvec3(0, 0, 1));
}

TEST(Material, FinishValuesAndDefaults) {
    Eval e(
        "sphere { 0, 1 finish { ambient 0.2 diffuse 0.7 brilliance 2 phong 0.5 phong_size 80 "
        "specular 0.3 roughness 0.01 metallic conserve_energy } }\n"
        "sphere { 0, 1 finish { ambient rgb <0.1, 0.2, 0.3> metallic 0.5 emission 1 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Finish& f = e.Object(0).texture->finish;
    EXPECT_EQ(f.ambient, glm::dvec3(0.2));
    EXPECT_EQ(f.diffuse, 0.7);
    EXPECT_EQ(f.brilliance, 2.0);
    EXPECT_EQ(f.phong, 0.5);
    EXPECT_EQ(f.phongSize, 80.0);
    EXPECT_EQ(f.specular, 0.3);
    EXPECT_EQ(f.roughness, 0.01);
    EXPECT_EQ(f.metallic, 1.0);
    EXPECT_TRUE(f.conserveEnergy);
    const scene::Finish& g = e.Object(1).texture->finish;
    EXPECT_EQ(g.ambient, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(g.metallic, 0.5);
    EXPECT_EQ(g.emission, glm::dvec3(1));
    EXPECT_EQ(g.diffuse, 0.6);  // default
}

TEST(Material, ReflectionForms) {
    Eval e(
        "#declare I = interior { ior 1.5 }\n"
        "sphere { 0, 1 finish { reflection 0.3 } }\n"
        "sphere { 0, 1 finish { reflection rgb <0.1, 0.2, 0.3> } }\n"
        "sphere { 0, 1 finish { reflection { 0.1, 0.9 falloff 2 exponent 0.5 } } }\n"
        "sphere { 0, 1 finish { reflection { 0.8 metallic 1 } } }\n"
        "sphere { 0, 1 finish { reflection { 0.2, 1 fresnel on } } interior { I } }\n"
        "sphere { 0, 1 finish { reflection { 1 fresnel } } interior { I } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    auto r = [&](int i) {
        return e.Object(static_cast<std::size_t>(i)).texture->finish.reflection;
    };
    EXPECT_EQ(r(0).min, glm::dvec3(0.3));
    EXPECT_EQ(r(0).max, glm::dvec3(0.3));
    EXPECT_EQ(r(1).max, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_EQ(r(2).min, glm::dvec3(0.1));
    EXPECT_EQ(r(2).max, glm::dvec3(0.9));
    EXPECT_EQ(r(2).falloff, 2.0);
    EXPECT_EQ(r(2).exponent, 0.5);
    EXPECT_EQ(r(3).min, glm::dvec3(0.8));  // one colour: min = max
    EXPECT_EQ(r(3).max, glm::dvec3(0.8));
    EXPECT_EQ(r(3).metallic, 1.0);
    EXPECT_TRUE(r(4).fresnel);
    EXPECT_EQ(r(4).min, glm::dvec3(0.2));
    EXPECT_EQ(r(5).min, glm::dvec3(0.0));  // fresnel with one colour forces min = 0
    EXPECT_EQ(r(5).max, glm::dvec3(1.0));
    EXPECT_EQ(e.diags.WarningCount(), 0u) << e.Messages();
    EXPECT_FALSE(e.scene->features.usesExtensions);
}

TEST(Material, FresnelWithoutIorWarnsAtTheFresnel) {
    Eval e("sphere { 0, 1 finish { reflection { 0, 1 fresnel on } } }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Messages(),
              "test.pov:1:42: warning: 'fresnel' reflection on an object without an interior "
              "ior: with ior 1 the Fresnel term is 0 and only the minimum reflection shows\n"
              " sphere { 0, 1 finish { reflection { 0, 1 fresnel on } } }\n"
              "                                          ^~~~~~~\n"
              "test.pov:1:1: note: on this object; give it 'interior { ior 1.5 }' (or another "
              "ior)\n"
              " sphere { 0, 1 finish { reflection { 0, 1 fresnel on } } }\n"
              " ^~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~~\n");
}

TEST(Material, FresnelUsesTheInteriorInheritedFromCsg) {
    Eval e(
        "union { sphere { 0, 1 finish { reflection { 0, 1 fresnel } } } interior { ior 1.5 } }\n"
        "union { sphere { 0, 1 } finish { reflection { 0, 1 fresnel } } }\n");
    EXPECT_TRUE(e.Ok());
    // Only the second union warns: its sphere inherits no ior.
    EXPECT_EQ(e.diags.WarningCount(), 1u) << e.Messages();
    EXPECT_EQ(e.Headlines().substr(0, 19), "test.pov:2:52: warn");
}

TEST(Material, FinishIorMovesToTheInterior) {
    // POV-Ray accepts ior in a finish (deprecated) and moves it to the interior.
    Eval e("sphere { 0, 1 finish { ior 1.33 } interior { fade_distance 2 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_TRUE(e.Object(0).interior);
    EXPECT_EQ(e.Object(0).interior->ior, 1.33);
    EXPECT_EQ(e.Object(0).interior->fadeDistance, 2.0);
}

TEST(Material, FinishFresnelShorthandIsAnExtension) {
    Eval e(
        "sphere { 0, 1 pigment { rgbf 1 } finish { ior 1.5 fresnel on } }\n"
        "sphere { 0, 1 finish { reflection { 0, 1 fresnel schlick } } interior { ior 1.5 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Finish& f = e.Object(0).texture->finish;
    EXPECT_TRUE(f.reflection.fresnel);
    EXPECT_EQ(f.reflection.min, glm::dvec3(0));
    EXPECT_EQ(f.reflection.max, glm::dvec3(1));
    EXPECT_EQ(e.Object(0).interior->ior, 1.5);
    EXPECT_EQ(e.Object(1).texture->finish.fresnelMode, scene::FresnelMode::Schlick);
    const auto& ext = e.scene->features.extensions;
    EXPECT_TRUE(e.scene->features.usesExtensions);
    EXPECT_NE(std::find(ext.begin(), ext.end(), "finish fresnel"), ext.end());
    EXPECT_NE(std::find(ext.begin(), ext.end(), "fresnel schlick"), ext.end());
    EXPECT_EQ(e.diags.WarningCount(), 0u) << e.Messages();
}

TEST(Material, MaterialBlockAttachesTextureAndInterior) {
    Eval e(
        "#declare M = material { texture { pigment { rgbf 1 } } interior { ior 1.5 } }\n"
        "sphere { 0, 1 material { M } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Object(0).interior->ior, 1.5);
    EXPECT_EQ(e.Object(0).texture->pigment.colour.filter, 1.0);
}

TEST(Material, PhongSizeWithoutPhongWarns) {
    Eval e("sphere { 0, 1 finish { phong_size 10 } }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:24: warning: 'phong_size' has no effect without 'phong'\n");
}

TEST(Material, SecondPigmentThatReplacesTheFirstWarns) {
    Eval e(
        "sphere { 0, 1 pigment { rgb 1 } pigment { rgb 0.5 } }\n"
        "sphere { 0, 1 pigment { rgb 1 } pigment { scale 2 } }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Messages(),
              "test.pov:1:33: warning: this pigment replaces the one given before\n"
              " sphere { 0, 1 pigment { rgb 1 } pigment { rgb 0.5 } }\n"
              "                                 ^~~~~~~~~~~~~~~~~~~\n"
              "test.pov:1:15: note: the earlier pigment\n"
              " sphere { 0, 1 pigment { rgb 1 } pigment { rgb 0.5 } }\n"
              "               ^~~~~~~~~~~~~~~~~\n");
}

TEST(Material, SecondTextureIsLayeredOnTop) {
    Eval e("sphere { 0, 1 texture { pigment { rgb 1 } } translate x\n"
           "  texture { pigment { rgbt <1, 0, 0, 0.5> } } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Headlines(), "");
    const scene::Texture& t = *e.Object(0).texture;
    ASSERT_EQ(t.layers.size(), 2u);
    EXPECT_EQ(t.layers[0]->pigment.colour.rgb, glm::dvec3(1));
    EXPECT_EQ(t.layers[1]->pigment.colour.transmit, 0.5);
    // Each layer stays where the object was when it was attached.
    EXPECT_TRUE(t.layers[0]->objectFromTexture.IsIdentity());
    EXPECT_EQ(t.layers[1]->objectFromTexture.ApplyPoint(glm::dvec3(0)), glm::dvec3(-1, 0, 0));
    EXPECT_TRUE(e.Object(0).objectFromTexture.IsIdentity());
}

TEST(Material, OpaqueTopLayerWarnsThatItHidesTheOneBelow) {
    Eval e("sphere { 0, 1 pigment { rgb 1 } texture { pigment { rgb 0 } } }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:33: warning: this texture is layered over the one before and hides it: "
              "its pigment has no filter or transmit\n");
    EXPECT_EQ(e.Object(0).texture->layers.size(), 2u);
}

TEST(Material, PigmentMapsAndBlockPatternsOfPigments) {
    Eval e("#declare P = pigment { gradient x pigment_map { [0.5 checker rgb 1 rgb 0 scale 2]\n"
           "  [0 rgb <1, 0, 0>] } }\n"
           "sphere { 0, 1 pigment { P } }\n"
           "sphere { 0, 1 pigment { hexagon pigment { P } pigment { rgb 1 } rgb 0.5 } }\n"
           "sphere { 0, 1 pigment { checker rgb 1 rgb 0 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Headlines(), "test.pov:1:35: warning: pigment_map entries are not in increasing "
                             "order; sorted\n");
    const scene::Pigment& p = e.Object(0).texture->pigment;
    ASSERT_TRUE(p.pigmentMap);
    ASSERT_EQ(p.pigmentMap->entries.size(), 2u);
    EXPECT_EQ(p.pigmentMap->entries[0].pigment.colour.rgb, glm::dvec3(1, 0, 0));
    EXPECT_EQ(p.pigmentMap->entries[1].pigment.kind, scene::PigmentKind::Checker);
    EXPECT_DOUBLE_EQ(p.pigmentMap->entries[1].pigment.textureFromPigment.Matrix()[0][0], 2.0);
    const scene::Pigment& h = e.Object(1).texture->pigment;
    ASSERT_TRUE(h.pigmentMap);
    ASSERT_EQ(h.pigmentMap->entries.size(), 3u);
    EXPECT_TRUE(h.pigmentMap->entries[0].pigment.pigmentMap);
    EXPECT_EQ(h.pigmentMap->entries[2].pigment.colour.rgb, glm::dvec3(0.5));
    EXPECT_EQ(h.pigmentMap->entries[2].value, 2.0);
    // Two colours stay the closed-form checker.
    EXPECT_EQ(e.Object(2).texture->pigment.kind, scene::PigmentKind::Checker);
}

TEST(Material, PatternedTextures) {
    Eval e("#declare T = texture { pigment { rgb 1 } finish { phong 1 } }\n"
           "sphere { 0, 1 texture { checker texture { T } texture { pigment { rgb 0 } } scale 2 } }\n"
           "sphere { 0, 1 texture { gradient y texture_map { [0 T] [1 pigment { rgb 0.5 }] } } }\n"
           "sphere { 0, 1 texture { tiles { texture { T } tile2 texture { T } } } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Texture& c = *e.Object(0).texture;
    ASSERT_TRUE(c.pattern);
    EXPECT_EQ(c.pattern->kind, scene::PatternKind::Checker);
    ASSERT_EQ(c.map.size(), 2u);
    EXPECT_EQ(c.map[0].texture->finish.phong, 1.0);
    EXPECT_DOUBLE_EQ(c.objectFromTexture.Matrix()[0][0], 2.0);
    const scene::Texture& g = *e.Object(1).texture;
    ASSERT_TRUE(g.pattern);
    ASSERT_EQ(g.map.size(), 2u);
    EXPECT_EQ(g.map[1].value, 1.0);
    EXPECT_EQ(g.map[1].texture->pigment.colour.rgb, glm::dvec3(0.5));
    EXPECT_EQ(e.Object(2).texture->map.size(), 2u);
}

TEST(Material, NormalMapsAndBlockPatternsOfNormals) {
    Eval e("sphere { 0, 1 normal { gradient y normal_map { [0.3 bumps 0.9 scale 0.5] [0.7 dents] } } }\n"
           "sphere { 0, 1 normal { checker normal { bumps } normal { ripples 0.4 } scale 2 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Headlines(), "");
    const scene::Normal& g = *e.Object(0).texture->normal;
    ASSERT_TRUE(g.normalMap);
    ASSERT_EQ(g.normalMap->entries.size(), 2u);
    EXPECT_EQ(g.normalMap->entries[0].normal.pattern->kind, scene::PatternKind::Bumps);
    EXPECT_DOUBLE_EQ(g.normalMap->entries[0].normal.amount, 0.9);
    EXPECT_DOUBLE_EQ(g.normalMap->entries[0].normal.textureFromNormal.Matrix()[0][0], 0.5);
    const scene::Normal& c = *e.Object(1).texture->normal;
    EXPECT_EQ(c.pattern->kind, scene::PatternKind::Checker);
    ASSERT_TRUE(c.normalMap);
    ASSERT_EQ(c.normalMap->entries.size(), 2u);
    EXPECT_DOUBLE_EQ(c.normalMap->entries[1].normal.amount, 0.4);
    EXPECT_DOUBLE_EQ(c.textureFromNormal.Matrix()[0][0], 2.0);
}

TEST(Material, AverageWeightsDefaultToOne) {
    Eval e("sphere { 0, 1 normal { average normal_map { [bumps] [2 dents] } } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Normal& n = *e.Object(0).texture->normal;
    EXPECT_EQ(n.pattern->kind, scene::PatternKind::Average);
    ASSERT_TRUE(n.normalMap);
    ASSERT_EQ(n.normalMap->entries.size(), 2u);
    EXPECT_EQ(n.normalMap->entries[0].value, 1.0);
    EXPECT_EQ(n.normalMap->entries[1].value, 2.0);
}

TEST(Material, PatternedTextureCannotBeALayer) {
    Eval e("#declare C = texture { checker texture { } texture { } }\n"
           "sphere { 0, 1 texture { C } texture { pigment { rgbt 0.5 } } }\n");
    EXPECT_FALSE(e.Ok());
    EXPECT_NE(e.Messages().find("cannot be a layer of a layered texture"), std::string::npos)
        << e.Messages();
}

TEST(Material, NormalsKeepPatternAmountAndPlacement) {
    Eval e(
        "sphere { 0, 1 normal { bumps 0.3 scale 0.1 } }\n"
        "sphere { 0, 1 texture { normal { ripples bump_size 1 frequency 2 } } }\n"
        "#declare N = normal { gradient x slope_map { [0 <0, 1>] [1, <1, 0>] } accuracy 0.1 }\n"
        "sphere { 0, 1 normal { N } }\n"
        "sphere { 0, 1 normal { wrinkles } normal { crackle } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Normal* n0 = e.Object(0).texture->normal.get();
    ASSERT_NE(n0, nullptr);
    EXPECT_EQ(n0->pattern->kind, scene::PatternKind::Bumps);
    EXPECT_DOUBLE_EQ(n0->amount, 0.3);
    EXPECT_DOUBLE_EQ(n0->textureFromNormal.Matrix()[0][0], 0.1);
    const scene::Normal* n1 = e.Object(1).texture->normal.get();
    ASSERT_NE(n1, nullptr);
    EXPECT_EQ(n1->pattern->kind, scene::PatternKind::Ripples);
    EXPECT_DOUBLE_EQ(n1->amount, 1.0);
    EXPECT_FLOAT_EQ(n1->pattern->frequency, 2.0);
    const scene::Normal* n2 = e.Object(2).texture->normal.get();
    ASSERT_NE(n2, nullptr);
    EXPECT_DOUBLE_EQ(n2->amount, 0.5);
    EXPECT_DOUBLE_EQ(n2->accuracy, 0.1);
    ASSERT_EQ(n2->slopeMap.size(), 2u);
    EXPECT_DOUBLE_EQ(n2->slopeMap[1].height, 1.0);
    EXPECT_DOUBLE_EQ(n2->slopeMap[0].slope, 1.0);
    // A pattern snell does not render leaves the surface smooth, with a warning.
    EXPECT_EQ(e.Object(3).texture->normal, nullptr);
    EXPECT_EQ(e.Headlines(),
              "test.pov:5:44: warning: the 'crackle' normal pattern is not supported by snell; "
              "the surface stays smooth\n");
}

TEST(Material, PatternsWithModifiersAndColourMaps) {
    Eval e(
        "#declare M = color_map { [0 rgb 0] [0.5 0.8 color rgb 1 color rgb <1, 0, 0>] }\n"
        "sphere { 0, 1 pigment { marble turbulence <0.5, 0.2, 0> octaves 3 omega 0.7 "
        "lambda 3 frequency 2 phase 0.1 sine_wave color_map { M } scale 2 } }\n"
        "sphere { 0, 1 pigment { brick rgb 0.2, rgb 0.9 brick_size <2, 1, 1> mortar 0.1 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Pigment& p = e.Object(0).texture->pigment;
    ASSERT_EQ(p.kind, scene::PigmentKind::Pattern);
    ASSERT_TRUE(p.pattern && p.colourMap);
    EXPECT_EQ(p.pattern->kind, scene::PatternKind::Marble);
    ASSERT_EQ(p.pattern->classicTurbulence, 0);
    EXPECT_EQ(p.pattern->warps[0].turbulence, glm::dvec3(0.5, 0.2, 0));
    EXPECT_EQ(p.pattern->warps[0].octaves, 3);
    EXPECT_EQ(p.pattern->warps[0].omega, double(0.7f));  // single precision, as POV-Ray
    EXPECT_EQ(p.pattern->phase, double(0.1f));
    EXPECT_EQ(p.pattern->wave, scene::WaveType::Sine);
    ASSERT_EQ(p.colourMap->entries.size(), 3u);
    EXPECT_EQ(p.colourMap->entries[2].colour.rgb, glm::dvec3(1, 0, 0));
    EXPECT_EQ(p.colourMap->entries[2].value, 0.8);
    const scene::Pigment& b = e.Object(1).texture->pigment;
    ASSERT_TRUE(b.pattern);
    EXPECT_EQ(b.pattern->kind, scene::PatternKind::Brick);
    EXPECT_EQ(b.listColours[1].rgb, glm::dvec3(0.9));
    EXPECT_EQ(b.pattern->vector, glm::dvec3(2, 1, 1));
    EXPECT_EQ(b.pattern->mortar, 0.1);
}

TEST(Material, ColourIdentifierContinuedByComponentWords) {
    // POV-Ray reads `White filter 0.95` as one colour (White's rgb with filter 0.95).
    Eval e(
        "#declare White = rgb 1;\n"
        "sphere { 0, 1 pigment { White filter 0.95 } }\n"
        "sphere { 0, 1 pigment { checker White transmit 0.5, rgb 0.2 } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Colour& c = e.Object(0).texture->pigment.colour;
    EXPECT_EQ(c.rgb, glm::dvec3(1));
    EXPECT_EQ(c.filter, 0.95);
    const scene::Pigment& k = e.Object(1).texture->pigment;
    EXPECT_EQ(k.checker[0].rgb, glm::dvec3(1));
    EXPECT_EQ(k.checker[0].transmit, 0.5);
    EXPECT_EQ(k.checker[1].rgb, glm::dvec3(0.2));
}

TEST(Material, TextureStartsFromTheDefaultTexture) {
    Eval e(
        "#default { finish { ambient 0.7 diffuse 0 } }\n"
        "sphere { 0, 1 texture { pigment { rgb 1 } } }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(e.Object(0).texture->finish.ambient, glm::dvec3(0.7));
    EXPECT_EQ(e.Object(0).texture->finish.diffuse, 0.0);
}

TEST(Material, UnsupportedPatternIsAnError) {
    Eval e("sphere { 0, 1 pigment { crackle } }\n");
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:25: error: the 'crackle' pattern is not supported by snell\n");
}

TEST(Material, ImageMapIsFoundLikeAnInclude) {
    TempDir t;
    t.Write("tex/card.png", "not really a png");
    auto main = t.Write("main.pov",
                        "plane { y, 0 pigment { image_map { png \"tex/card.png\" map_type 1 "
                        "interpolate 2 once } } }\n"
                        "plane { y, 1 pigment { image_map { \"missing.png\" } } }\n");
    Eval e(OnDisk{main}, {});
    ASSERT_EQ(e.diags.ErrorCount(), 1u) << e.Messages();
    EXPECT_NE(e.Headlines().find("error: cannot find image file 'missing.png'"), std::string::npos);
    Eval ok(OnDisk{t.Write("ok.pov",
                           "plane { y, 0 pigment { image_map { png \"tex/card.png\" map_type 1 "
                           "interpolate 2 once } } }\n")},
            {});
    ASSERT_TRUE(ok.Ok()) << ok.Messages();
    const scene::Pigment& p = ok.Object(0).texture->pigment;
    ASSERT_EQ(p.kind, scene::PigmentKind::ImageMap);
    EXPECT_EQ(p.image->format, "png");
    EXPECT_EQ(p.image->mapType, 1);
    EXPECT_EQ(p.image->interpolate, 2);
    EXPECT_TRUE(p.image->once);
    EXPECT_EQ(p.image->resolvedPath, (t.path / "tex/card.png").string());
}

TEST(Material, GlobalSettingsAndExtensions) {
    Eval e(
        "global_settings { max_trace_level 10 adc_bailout 0.01 assumed_gamma 1.0 "
        "ambient_light rgb <0.5, 0.5, 0.5> }\n"
        "background { color rgb <0.1, 0.2, 0.3> }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::GlobalSettings& g = e.scene->globals;
    EXPECT_EQ(g.maxTraceLevel, 10);
    EXPECT_EQ(g.adcBailout, 0.01);
    EXPECT_TRUE(g.assumedGammaSet);
    EXPECT_EQ(g.ambientLight, glm::dvec3(0.5));
    EXPECT_EQ(e.scene->background.rgb, glm::dvec3(0.1, 0.2, 0.3));
    EXPECT_FALSE(e.scene->features.usesExtensions);

    Eval x("global_settings { ray_offset 0.001 texture_filter differentials }\n");
    ASSERT_TRUE(x.Ok()) << x.Messages();
    EXPECT_EQ(x.scene->globals.rayOffset, scene::RayOffsetMode::Fixed);
    EXPECT_EQ(x.scene->globals.rayOffsetEpsilon, 0.001);
    EXPECT_EQ(x.scene->globals.textureFilter, scene::TextureFilter::Differentials);
    EXPECT_EQ(x.scene->features.extensions,
              (std::vector<std::string>{"ray_offset", "texture_filter"}));
}

TEST(Material, TraceLevelIsClampedWithAWarning) {
    Eval e("global_settings { max_trace_level 1000 }\n");
    EXPECT_TRUE(e.Ok());
    EXPECT_EQ(e.scene->globals.maxTraceLevel, 256);
    EXPECT_EQ(e.Headlines(),
              "test.pov:1:35: warning: max_trace_level 1000 is outside 1..256; using 256\n");
}

TEST(Material, Lights) {
    Eval e(
        "light_source { <10, 10, -10>, rgb 1 }\n"
        "light_source { <-5, 5, 0> color rgb <0.5, 0.5, 1> shadowless }\n"
        "light_source { 0, rgb 1 translate <0, 3, 0> }\n"
        "light_source { 0, 1 spotlight point_at <0, 0, 0> radius 10 }\n"
        "light_source { 0, 1 no_shadow }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    ASSERT_EQ(e.scene->lights.size(), 5u);
    EXPECT_EQ(e.scene->lights[0].position, glm::dvec3(10, 10, -10));
    EXPECT_TRUE(e.scene->lights[1].shadowless);
    EXPECT_EQ(e.scene->lights[1].colour, glm::dvec3(0.5, 0.5, 1));
    EXPECT_EQ(e.scene->lights[2].position, glm::dvec3(0, 3, 0));
    EXPECT_TRUE(e.scene->lights[3].spotlight);
    EXPECT_DOUBLE_EQ(e.scene->lights[3].radius, 10.0);
    EXPECT_DOUBLE_EQ(e.scene->lights[3].falloff, 45.0);
    EXPECT_EQ(e.Headlines(),
              "test.pov:5:21: warning: 'no_shadow' has no effect on a light source; 'shadowless' "
              "makes it cast no shadows\n");
}

TEST(Material, SpotParallelAndFadingLights) {
    Eval e(
        "light_source { <0, 5, 0>, 1 spotlight point_at <0, 0, 1> tightness 3 falloff 20 "
        "translate x }\n"
        "light_source { <0, 5, 0>, 1 parallel point_at 0 fade_distance 2 fade_power 1 }\n");
    ASSERT_TRUE(e.Ok()) << e.Messages();
    const scene::Light& spot = e.scene->lights[0];
    EXPECT_EQ(spot.pointAt, glm::dvec3(1, 0, 1));  // moved with the light
    EXPECT_DOUBLE_EQ(spot.tightness, 3.0);
    EXPECT_DOUBLE_EQ(spot.falloff, 20.0);
    const scene::Light& par = e.scene->lights[1];
    EXPECT_TRUE(par.parallel);
    EXPECT_FALSE(par.spotlight);
    EXPECT_DOUBLE_EQ(par.fadeDistance, 2.0);
    EXPECT_DOUBLE_EQ(par.fadePower, 1.0);
    EXPECT_EQ(e.diags.WarningCount(), 0u);
}

}  // namespace
}  // namespace snell::interp::testing
