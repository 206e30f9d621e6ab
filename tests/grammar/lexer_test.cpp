// Lexer behaviour, observed through Parse(): token values, comments, directives, bad bytes.

#include "grammar_test_util.h"

#include "grammar/keywords.h"

#include <gtest/gtest.h>

#include <string>

namespace snell::grammar::testing {
namespace {

using Strings = std::vector<std::string>;

// The value of `#declare X = <text>;`.
const Expr& DeclaredValue(const Parsed& p) {
    EXPECT_EQ(p.file->items.size(), 1u);
    const Item& item = p.file->items.at(0);
    EXPECT_EQ(item.kind, Item::Kind::Declare);
    return *item.expr;
}

TEST(Lexer, NumberForms) {
    Parsed p("#declare N = <1, 1.5, .5, 1., 1e-3, 2E+5, 7e2, 0012>;");
    ASSERT_EQ(p.diags.ErrorCount(), 0u) << p.FullText();
    const Expr& v = DeclaredValue(p);
    ASSERT_EQ(v.kind, Expr::Kind::Vector);
    std::vector<double> expected = {1, 1.5, 0.5, 1, 0.001, 200000, 700, 12};
    ASSERT_EQ(v.args.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(v.args[i]->kind, Expr::Kind::Number);
        EXPECT_DOUBLE_EQ(v.args[i]->number, expected[i]) << "component " << i;
    }
}

TEST(Lexer, NumberRangesCoverTheDigits) {
    Parsed p("#declare N = 2E+5;");
    EXPECT_EQ(DeclaredValue(p).range, (support::SourceRange{p.id, 13, 17}));
}

TEST(Lexer, HugeNumberIsAnErrorAtTheNumberAndReadsAsZero) {
    Parsed p("#declare B = 1e999;");
    EXPECT_EQ(p.Messages(), Strings{"1:14: error: number '1e999' is too large for a double"});
    EXPECT_EQ(p.diags.All()[0].range, (support::SourceRange{p.id, 13, 18}));
    EXPECT_EQ(DeclaredValue(p).number, 0.0);
}

TEST(Lexer, TinyNumberUnderflowsToZeroSilently) {
    Parsed p("#declare T = 1e-999;");
    EXPECT_EQ(p.diags.ErrorCount(), 0u);
    EXPECT_EQ(DeclaredValue(p).number, 0.0);
}

TEST(Lexer, StringEscapesAreResolved) {
    Parsed p(R"(#declare S = "n\n t\t b\\ q\" r\r a\a b\b f\f v\v s\'";)");
    ASSERT_EQ(p.diags.All().size(), 0u) << p.FullText();
    EXPECT_EQ(DeclaredValue(p).text, "n\n t\t b\\ q\" r\r a\a b\b f\f v\v s'");
}

TEST(Lexer, StringsKeepUtf8) {
    Parsed p("#declare S = \"h\xC3\xA9llo \xE2\x86\x92\";");
    ASSERT_EQ(p.diags.All().size(), 0u) << p.FullText();
    EXPECT_EQ(DeclaredValue(p).text, "h\xC3\xA9llo \xE2\x86\x92");
}

TEST(Lexer, UnknownEscapeWarnsAndIsKeptAsWritten) {
    Parsed p(R"(#declare S = "C:\scenes\x";)");
    EXPECT_EQ(p.Messages(),
              (Strings{"1:17: warning: unknown escape sequence '\\s' (kept as written)",
                       "1:24: warning: unknown escape sequence '\\x' (kept as written)"}));
    EXPECT_EQ(p.diags.ErrorCount(), 0u);
    EXPECT_EQ(DeclaredValue(p).text, "C:\\scenes\\x");
}

TEST(Lexer, UnknownEscapeWarningsAreCapped) {
    std::string text;
    for (int i = 0; i < 50; ++i) text += "#debug \"\\q\"\n";
    Parsed p(text);
    ASSERT_EQ(p.diags.WarningCount(), 10u);
    EXPECT_EQ(p.Messages().back(),
              "10:9: warning: unknown escape sequence '\\q' (kept as written); further ones in "
              "this file are not reported");
    EXPECT_EQ(p.file->items.size(), 50u);
}

TEST(Lexer, ByteOrderMarkAndCrLfAreFine) {
    EXPECT_EQ(DumpClean("\xEF\xBB\xBFsphere {\r\n  0, 1\r\n}\r\n"),
              "1:2 Block sphere\n"  // columns count the mark as a code point
              "  2:3 Number 0\n"
              "  2:6 Number 1\n");
}

TEST(Lexer, UnknownFileIdIsAnEmptyFile) {
    support::SourceManager sources;
    support::Diagnostics diags(sources);
    auto file = Parse(sources, 42, diags);
    EXPECT_TRUE(file->items.empty());
}

TEST(Lexer, UnterminatedStringEndsAtTheNewlineAndLexingGoesOn) {
    Parsed p("#declare S = \"never closed\nsphere { 0, 1 }\n");
    EXPECT_EQ(p.Messages(), Strings{"1:14: error: unterminated string"});
    EXPECT_EQ(p.diags.All()[0].range, (support::SourceRange{p.id, 13, 26}));
    ASSERT_EQ(p.file->items.size(), 2u);
    EXPECT_EQ(p.file->items[0].expr->text, "never closed");
    EXPECT_EQ(p.file->items[1].expr->text, "sphere");
}

TEST(Lexer, UnterminatedStringAtEndOfFile) {
    Parsed p("#debug \"abc");
    EXPECT_EQ(p.Messages(), Strings{"1:8: error: unterminated string"});
    ASSERT_EQ(p.file->items.size(), 1u);
    EXPECT_EQ(p.file->items[0].expr->text, "abc");
}

TEST(Lexer, InvalidUtf8InsideAStringIsOneErrorPerRun) {
    Parsed p(
        "#debug \"a\xFF\xFE"
        "b\xC0\"");
    EXPECT_EQ(
        p.Messages(),
        (Strings{"1:10: error: invalid bytes in string (control characters or invalid UTF-8)",
                 "1:13: error: invalid bytes in string (control characters or invalid UTF-8)"}));
    EXPECT_EQ(p.file->items.at(0).expr->text, "ab");
}

TEST(Lexer, BlockCommentsNest) {
    EXPECT_EQ(DumpClean("/* outer /* inner */ still comment */ x\n/**/ y /* /* */ */ z"),
              "1:39 Ident x\n"
              "2:6 Ident y\n"
              "2:20 Ident z\n");
}

TEST(Lexer, LineCommentRunsToTheEndOfTheLineOrFile) {
    EXPECT_EQ(DumpClean("x // y /* not a block\nz // last line without newline"),
              "1:1 Ident x\n"
              "2:1 Ident z\n");
}

TEST(Lexer, UnterminatedBlockCommentIsReportedAtItsOpener) {
    Parsed p("sphere { 0, 1 }\nx /* a /* b */ c\n\n");
    EXPECT_EQ(p.Messages(), Strings{"2:3: error: unterminated comment"});
    EXPECT_EQ(p.diags.All()[0].range, (support::SourceRange{p.id, 18, 20}));
    // What came before the comment is kept; the missing end of file is not reported again.
    EXPECT_EQ(p.file->items.size(), 2u);
}

TEST(Lexer, UnterminatedCommentInsideABlockIsOneError) {
    Parsed p("sphere { 0, 1 /* never closed");
    EXPECT_EQ(p.Messages(), Strings{"1:15: error: unterminated comment"});
}

TEST(Lexer, DirectiveMayHaveSpacesAfterTheHash) {
    EXPECT_EQ(DumpClean("#  declare X = 1;\n#\tlocal Y = 2;"),
              "1:1 Declare X\n"
              "  1:16 Number 1\n"
              "2:1 Local Y\n"
              "  2:13 Number 2\n");
}

TEST(Lexer, UnknownDirectiveSuggestsTheClosestAndIsReadAsIt) {
    Parsed p("#delcare X = 1;\nsphere { 0, 1 }");
    EXPECT_EQ(p.Messages(),
              Strings{"1:1: error: unknown directive '#delcare'; did you mean '#declare'?"});
    EXPECT_EQ(p.diags.All()[0].range, (support::SourceRange{p.id, 0, 8}));
    ASSERT_EQ(p.file->items.size(), 2u);
    EXPECT_EQ(p.file->items[0].kind, Item::Kind::Declare);
}

TEST(Lexer, UnknownDirectiveWithoutSuggestionIsSkipped) {
    Parsed p("#frobnicate\nx");
    EXPECT_EQ(p.Messages(), Strings{"1:1: error: unknown directive '#frobnicate'"});
    EXPECT_EQ(p.Dump(), "2:1 Ident x\n");
}

TEST(Lexer, FileDirectivesAreDirectiveTokens) {
    support::SourceManager sources;
    support::Diagnostics diags(sources);
    support::FileId id = sources.AddBuffer("t.pov", "#fopen F #write #read #fclose #render");
    auto tokens = LexFile(sources, id, diags);
    ASSERT_EQ(tokens->tokens.size(), 6u);  // #render is reported and dropped; End
    EXPECT_EQ(tokens->tokens[0].dir, Dir::Fopen);
    EXPECT_EQ(tokens->tokens[1].kind, Tok::Ident);
    EXPECT_EQ(tokens->tokens[2].dir, Dir::Write);
    EXPECT_EQ(tokens->tokens[3].dir, Dir::Read);
    EXPECT_EQ(tokens->tokens[4].dir, Dir::Fclose);
    ASSERT_EQ(diags.All().size(), 1u);
    EXPECT_NE(diags.Format(diags.All()[0]).find("'#render' is not supported by snell"),
              std::string::npos);
}

TEST(Lexer, HashWithoutDirective) {
    Parsed p("# 1");
    EXPECT_EQ(p.Messages(), Strings{"1:1: error: expected a directive name after '#'"});
    EXPECT_EQ(p.Dump(), "1:3 Number 1\n");
}

TEST(Lexer, WordsBecomeKeywordsIdentifiersOrColourWords) {
    EXPECT_EQ(DumpClean("sphere pi sin(1) pigmnet rgb 1"),
              "1:1 Keyword sphere\n"
              "1:8 Ident pi\n"
              "1:11 Call sin\n"
              "  1:15 Number 1\n"
              "1:18 Ident pigmnet\n"
              "1:26 Colour\n"
              "  1:26 Rgb\n"
              "    1:30 Number 1\n");
}

TEST(Lexer, ReservedKeywordTable) {
    for (const char* word : {"camera",
                             "light_source",
                             "background",
                             "global_settings",
                             "sphere",
                             "plane",
                             "box",
                             "cylinder",
                             "cone",
                             "torus",
                             "disc",
                             "union",
                             "merge",
                             "intersection",
                             "difference",
                             "object",
                             "texture",
                             "pigment",
                             "finish",
                             "interior",
                             "normal",
                             "material",
                             "translate",
                             "rotate",
                             "scale",
                             "matrix",
                             "transform",
                             "inverse",
                             "no_shadow",
                             "hollow",
                             "open",
                             "sturm",
                             "location",
                             "look_at",
                             "angle",
                             "up",
                             "right",
                             "sky",
                             "direction",
                             "perspective",
                             "orthographic",
                             "shadowless",
                             "spotlight",
                             "area_light",
                             "parallel",
                             "fade_distance",
                             "fade_power",
                             "point_at",
                             "radius",
                             "falloff",
                             "tightness",
                             "ambient",
                             "diffuse",
                             "brilliance",
                             "phong",
                             "phong_size",
                             "specular",
                             "roughness",
                             "metallic",
                             "reflection",
                             "conserve_energy",
                             "fresnel",
                             "exponent",
                             "emission",
                             "crand",
                             "irid",
                             "ior",
                             "dispersion",
                             "caustics",
                             "checker",
                             "image_map",
                             "map_type",
                             "interpolate",
                             "once",
                             "png",
                             "exr",
                             "jpeg",
                             "tiff",
                             "ppm",
                             "tga",
                             "gif",
                             "sys",
                             "all",
                             "max_trace_level",
                             "adc_bailout",
                             "assumed_gamma",
                             "ambient_light",
                             "charset",
                             "bumps",
                             "dents",
                             "wrinkles",
                             "ripples",
                             "waves",
                             "agate",
                             "bozo",
                             "granite",
                             "marble",
                             "wood",
                             "gradient",
                             "color_map",
                             "pigment_map",
                             "schlick",
                             "polarized",
                             "ray_offset",
                             "texture_filter",
                             "none",
                             "distance",
                             "differentials",
                             "array"}) {
        EXPECT_TRUE(IsReservedKeyword(word)) << word;
    }
    for (const char* word :
         {"pi",     "true", "false", "on",    "off",    "yes",    "no",      "x",
          "y",      "z",    "t",     "u",     "v",      "clock",  "sin",     "vlength",
          "concat", "rgb",  "red",   "color", "filter", "Sphere", "spheres", ""}) {
        EXPECT_FALSE(IsReservedKeyword(word)) << word;
    }
    auto table = ReservedKeywords();
    EXPECT_TRUE(std::is_sorted(table.begin(), table.end()));
}

TEST(Lexer, EveryPunctuatorIsAToken) {
    EXPECT_EQ(DumpClean("#declare X = !(a & b | c) ? f(1)[0].x : -(+1) / 2 * 3 != 4 <= 5 >= 6;"),
              "1:1 Declare X\n"
              "  1:14 Ternary\n"
              "    1:14 Unary !\n"
              "      1:15 Binary |\n"
              "        1:16 Binary &\n"
              "          1:16 Ident a\n"
              "          1:20 Ident b\n"
              "        1:24 Ident c\n"
              "    1:29 Member .x\n"
              "      1:29 Index\n"
              "        1:29 Call f\n"
              "          1:31 Number 1\n"
              "        1:34 Number 0\n"
              "    1:41 Binary >=\n"
              "      1:41 Binary <=\n"
              "        1:41 Binary !=\n"
              "          1:41 Binary *\n"
              "            1:41 Binary /\n"
              "              1:41 Unary -\n"
              "                1:42 Unary +\n"
              "                  1:44 Number 1\n"
              "              1:49 Number 2\n"
              "            1:53 Number 3\n"
              "          1:58 Number 4\n"
              "        1:63 Number 5\n"
              "      1:68 Number 6\n");
}

TEST(Lexer, StrayCharactersAreOneErrorPerRun) {
    Parsed p("a @@ b $ c");
    EXPECT_EQ(p.Messages(), (Strings{"1:3: error: unexpected characters '@@'",
                                     "1:8: error: unexpected character '$'"}));
    EXPECT_EQ(p.diags.All()[0].range, (support::SourceRange{p.id, 2, 4}));
    EXPECT_EQ(p.Dump(), "1:1 Ident a\n1:6 Ident b\n1:10 Ident c\n");
}

TEST(Lexer, NonAsciiTextOutsideStringsIsStray) {
    Parsed p("x \xC3\xA9\xE2\x86\x92 y");
    EXPECT_EQ(p.Messages(), Strings{"1:3: error: unexpected characters '\xC3\xA9\xE2\x86\x92'"});
    EXPECT_EQ(p.Dump(), "1:1 Ident x\n1:6 Ident y\n");
}

TEST(Lexer, InvalidUtf8AndControlBytes) {
    Parsed p("x \xFF\xFE y \x01\x02 z");
    EXPECT_EQ(p.Messages(), (Strings{"1:3: error: invalid UTF-8 in the source (stray bytes)",
                                     "1:8: error: unexpected control character in the source"}));
}

TEST(Lexer, NulBytesInsideTheTextAreStrayNotTheEnd) {
    Parsed p(std::string("x \0\0 y\0", 7));
    EXPECT_EQ(p.Messages(), (Strings{"1:3: error: unexpected NUL byte in the source",
                                     "1:7: error: unexpected NUL byte in the source"}));
    EXPECT_EQ(p.Dump(), "1:1 Ident x\n1:6 Ident y\n");
}

TEST(Lexer, BinaryFileIsOneError) {
    std::string binary;
    for (int i = 0; i < 2000; ++i) binary += static_cast<char>((i * 7919) % 256);
    Parsed p(binary);
    EXPECT_EQ(p.Messages(),
              Strings{"1:1: error: this does not look like a scene file (binary data)"});
    EXPECT_TRUE(p.file->items.empty());
}

}  // namespace
}  // namespace snell::grammar::testing
