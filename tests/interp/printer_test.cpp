// The scene printers: stable readable text, and JSON that parses.
#include "interp_test_util.h"

#include "scene/scene_printer.h"

#include <gtest/gtest.h>

#include <cctype>
#include <string>

namespace snell::interp::testing {
namespace {

/// A minimal JSON validator (RFC 8259 grammar, no semantics): true if `s` is one value.
class JsonCheck {
  public:
    explicit JsonCheck(const std::string& s) : s(s) {}
    bool Valid() {
        Ws();
        if (!ValueOk()) return false;
        Ws();
        return i == s.size();
    }

  private:
    void Ws() {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    }
    bool Lit(const char* w) {
        std::string t(w);
        if (s.compare(i, t.size(), t) != 0) return false;
        i += t.size();
        return true;
    }
    bool String() {
        if (s[i] != '"') return false;
        for (++i; i < s.size(); ++i) {
            if (s[i] == '\\') {
                ++i;
                continue;
            }
            if (static_cast<unsigned char>(s[i]) < 0x20) return false;
            if (s[i] == '"') {
                ++i;
                return true;
            }
        }
        return false;
    }
    bool Number() {
        std::size_t start = i;
        if (s[i] == '-') ++i;
        while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.' ||
                                s[i] == 'e' || s[i] == 'E' || s[i] == '+' || s[i] == '-'))
            ++i;
        return i > start;
    }
    bool ValueOk() {
        if (i >= s.size()) return false;
        char c = s[i];
        if (c == '{' || c == '[') {
            char close = c == '{' ? '}' : ']';
            ++i;
            Ws();
            if (s[i] == close) {
                ++i;
                return true;
            }
            for (;;) {
                Ws();
                if (c == '{') {
                    if (!String()) return false;
                    Ws();
                    if (s[i++] != ':') return false;
                    Ws();
                }
                if (!ValueOk()) return false;
                Ws();
                if (s[i] == ',') {
                    ++i;
                    continue;
                }
                if (s[i] == close) {
                    ++i;
                    return true;
                }
                return false;
            }
        }
        if (c == '"') return String();
        if (c == 't') return Lit("true");
        if (c == 'f') return Lit("false");
        if (c == 'n') return Lit("null");
        return Number();
    }
    const std::string& s;
    std::size_t i = 0;
};

const char* kScene =
    "camera { location <0, 1, -4> look_at 0 }\n"
    "light_source { <1, 4, -3>, rgb 1 }\n"
    "sphere { 0, 1 pigment { rgb <1, 0.5, 0> } finish { phong 1 } translate y }\n"
    "union { box { -1, 1 } sphere { x, 0.5 interior { ior 1.5 } } }\n";

TEST(Printer, TextDump) {
    Eval e(kScene);
    ASSERT_TRUE(e.Ok()) << e.Messages();
    EXPECT_EQ(scene::DumpScene(*e.scene, e.sources),
              "camera @1:1\n"
              "  location <0, 1, -4>\n"
              "  direction <0, -0.242536, 0.970143>\n"
              "  right <1.33, 0, 0>\n"
              "  up <0, 0.970143, 0.242536>\n"
              "light @2:1 position <1, 4, -3> colour <1, 1, 1>\n"
              "global_settings\n"
              "  max_trace_level 5\n"
              "  adc_bailout 0.00392157\n"
              "  assumed_gamma 1 (default)\n"
              "  ambient_light <1, 1, 1>\n"
              "background rgbft <0, 0, 0, 0, 0>\n"
              "objects 2 (4 nodes)\n"
              "  sphere center <0, 0, 0> radius 1 @3:1\n"
              "    parentFromObject matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0>\n"
              "    texture @3:15\n"
              "      pigment solid rgbft <1, 0.5, 0, 0, 0>\n"
              "      finish phong 1\n"
              "  union (2 children) @4:1\n"
              "    box <-1, -1, -1> <1, 1, 1> @4:9\n"
              "    sphere center <1, 0, 0> radius 0.5 @4:23\n"
              "      interior @4:39 ior 1.5\n");
}

TEST(Printer, JsonIsValidAndComplete) {
    Eval e(kScene);
    ASSERT_TRUE(e.Ok());
    std::string json = scene::DumpSceneJson(*e.scene, e.sources);
    EXPECT_TRUE(JsonCheck(json).Valid()) << json;
    EXPECT_NE(json.find("\"kind\":\"union\""), std::string::npos);
    EXPECT_NE(json.find("\"ior\":1.5"), std::string::npos);
    EXPECT_NE(json.find("\"phong\":1"), std::string::npos);
}

TEST(Printer, JsonEscapesStrings) {
    TempDir t;
    t.Write("a \"quoted\" dir/img.png", "x");
    auto main = t.Write("a \"quoted\" dir/s.pov",
                        "plane { y, 0 pigment { image_map { png \"img.png\" } } }\n");
    Eval e(OnDisk{main}, {});
    ASSERT_TRUE(e.Ok()) << e.Messages();
    std::string json = scene::DumpSceneJson(*e.scene, e.sources);
    EXPECT_TRUE(JsonCheck(json).Valid()) << json;
    EXPECT_NE(json.find("a \\\"quoted\\\" dir"), std::string::npos);
}

}  // namespace
}  // namespace snell::interp::testing
