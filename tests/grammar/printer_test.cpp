// DumpAst and DumpAstJson: exact output for small trees (goldens and tools depend on both).

#include "grammar_test_util.h"

#include <gtest/gtest.h>

namespace snell::grammar::testing {
namespace {

TEST(Printer, TextDumpOfEveryNodeKind) {
    EXPECT_EQ(DumpClean("#declare A = array[1] { 2 }\n"
                        "#declare S = \"q\\\"\";\n"
                        "object { O translate -x rotate <1, 2> scale a ? b : c }\n"
                        "pigment { color_map { [0 rgb 1] } }\n"
                        "#declare M = A[0].y + f(1) * (2 - 3);"),
              "1:1 Declare A\n"
              "  1:14 Array\n"
              "    1:20 Number 1\n"
              "    init:\n"
              "      1:25 Number 2\n"
              "2:1 Declare S\n"
              "  2:14 String \"q\\\"\"\n"
              "3:1 Block object\n"
              "  3:10 Ident O\n"
              "  3:12 Keyword translate\n"
              "  3:22 Unary -\n"
              "    3:23 Ident x\n"
              "  3:25 Keyword rotate\n"
              "  3:32 Vector\n"
              "    3:33 Number 1\n"
              "    3:36 Number 2\n"
              "  3:39 Keyword scale\n"
              "  3:45 Ternary\n"
              "    3:45 Ident a\n"
              "    3:49 Ident b\n"
              "    3:53 Ident c\n"
              "4:1 Block pigment\n"
              "  4:11 Block color_map\n"
              "    4:23 Entry\n"
              "      4:24 Number 0\n"
              "      4:26 Colour\n"
              "        4:26 Rgb\n"
              "          4:30 Number 1\n"
              "5:1 Declare M\n"
              "  5:14 Binary +\n"
              "    5:14 Member .y\n"
              "      5:14 Index\n"
              "        5:14 Ident A\n"
              "        5:16 Number 0\n"
              "    5:23 Binary *\n"
              "      5:23 Call f\n"
              "        5:25 Number 1\n"
              "      5:30 Binary -\n"
              "        5:31 Number 2\n"
              "        5:35 Number 3\n");
}

TEST(Printer, ColumnsCountCodePoints) {
    EXPECT_EQ(DumpClean("#debug \"\xC3\xA9\xC3\xA9\" x"),
              "1:1 Debug\n"
              "  1:8 String \"\xC3\xA9\xC3\xA9\"\n"
              "1:13 Ident x\n");
}

TEST(Printer, Json) {
    Parsed p("#macro M(A) sphere { A, 1 translate x } #end\n#if (1) #else #end");
    ASSERT_EQ(p.diags.All().size(), 0u);
    EXPECT_EQ(
        DumpAstJson(*p.file, p.sources),
        "{\"items\":[{\"node\":\"Macro\",\"line\":1,\"col\":1,\"begin\":0,\"end\":6,\"name\":\"M\","
        "\"name_line\":1,\"name_col\":8,\"name_begin\":7,\"name_end\":8,\"params\":[\"A\"],"
        "\"body\":[{\"node\":\"Block\",\"line\":1,\"col\":13,\"begin\":12,\"end\":39,"
        "\"name\":\"sphere\",\"name_line\":1,\"name_col\":13,\"name_begin\":12,\"name_end\":18,"
        "\"body\":[{\"node\":\"Ident\",\"line\":1,\"col\":22,\"begin\":21,\"end\":22,"
        "\"text\":\"A\"},{\"node\":\"Number\",\"line\":1,\"col\":25,\"begin\":24,\"end\":25,"
        "\"value\":1},{\"node\":\"Keyword\",\"line\":1,\"col\":27,\"begin\":26,\"end\":35,"
        "\"name\":\"translate\",\"name_line\":1,\"name_col\":27,\"name_begin\":26,"
        "\"name_end\":35},{\"node\":\"Ident\",\"line\":1,\"col\":37,\"begin\":36,\"end\":37,"
        "\"text\":\"x\"}]}]},{\"node\":\"If\",\"line\":2,\"col\":1,\"begin\":45,\"end\":48,"
        "\"branches\":[{\"node\":\"Branch\",\"line\":2,\"col\":1,\"begin\":45,\"end\":48,"
        "\"kind\":\"If\",\"exprs\":[{\"node\":\"Number\",\"line\":2,\"col\":6,\"begin\":50,"
        "\"end\":51,\"value\":1}],\"body\":[]}],\"else\":[]}]}\n");
}

TEST(Printer, JsonEscapesStrings) {
    Parsed p("#debug \"q\\\" b\\\\ t\\t n\\n a\\a\"");
    std::string json = DumpAstJson(*p.file, p.sources);
    EXPECT_NE(json.find("\"text\":\"q\\\" b\\\\ t\\t n\\n a\\u0007\""), std::string::npos) << json;
}

TEST(Printer, NumbersRoundTrip) {
    EXPECT_EQ(DumpClean("0.1 1e300 123456789 2.5e-7"),
              "1:1 Number 0.1\n"
              "1:5 Number 1e+300\n"
              "1:11 Number 123456789\n"
              "1:21 Number 2.5e-07\n");
}

}  // namespace
}  // namespace snell::grammar::testing
