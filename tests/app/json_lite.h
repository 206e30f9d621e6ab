#pragma once

#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

/// A strict little JSON reader for the tests (RFC 8259 grammar; numbers as double): enough to
/// prove `--stats=json` output is valid and to read its values. Debian has no JSON library the
/// project depends on, and the tests must not trust the writer they check.
namespace snell::testing {

struct Json {
    enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
    bool boolean = false;
    double number = 0.0;
    std::string string;
    std::vector<Json> array;
    std::map<std::string, Json> object;

    bool Has(const std::string& key) const { return object.count(key) > 0; }
    const Json& operator[](const std::string& key) const { return object.at(key); }
};

class JsonReader {
  public:
    /// Parses the whole text; false (with `error`) on any syntax error or trailing garbage.
    static bool Parse(const std::string& text, Json& out, std::string& error) {
        JsonReader r(text);
        if (!r.Value(out, 0)) {
            error = r.error + " at offset " + std::to_string(r.pos);
            return false;
        }
        r.Space();
        if (r.pos != text.size()) {
            error = "trailing characters at offset " + std::to_string(r.pos);
            return false;
        }
        return true;
    }

  private:
    explicit JsonReader(const std::string& t) : text(t) {}

    void Space() {
        while (pos < text.size() &&
               (text[pos] == ' ' || text[pos] == '\n' || text[pos] == '\t' || text[pos] == '\r'))
            ++pos;
    }
    bool Fail(const char* why) {
        error = why;
        return false;
    }
    bool Literal(const char* word) {
        std::string w(word);
        if (text.compare(pos, w.size(), w) != 0) return Fail("bad literal");
        pos += w.size();
        return true;
    }
    bool String(std::string& out) {
        if (text[pos] != '"') return Fail("expected a string");
        ++pos;
        while (pos < text.size() && text[pos] != '"') {
            unsigned char c = static_cast<unsigned char>(text[pos]);
            if (c < 0x20) return Fail("control character in string");
            if (c == '\\') {
                if (++pos >= text.size()) return Fail("unterminated escape");
                char e = text[pos];
                if (e == 'u') {
                    if (pos + 4 >= text.size()) return Fail("short \\u escape");
                    for (int i = 1; i <= 4; ++i)
                        if (!std::isxdigit(static_cast<unsigned char>(text[pos + i])))
                            return Fail("bad \\u escape");
                    out += '?';
                    pos += 4;
                } else if (std::string("\"\\/bfnrt").find(e) != std::string::npos) {
                    out += e;
                } else {
                    return Fail("bad escape");
                }
            } else {
                out += static_cast<char>(c);
            }
            ++pos;
        }
        if (pos >= text.size()) return Fail("unterminated string");
        ++pos;
        return true;
    }
    bool Number(double& out) {
        std::size_t start = pos;
        if (text[pos] == '-') ++pos;
        auto digits = [&] {
            std::size_t s = pos;
            while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) ++pos;
            return pos > s;
        };
        if (pos < text.size() && text[pos] == '0')
            ++pos;
        else if (!digits())
            return Fail("bad number");
        if (pos < text.size() && text[pos] == '.') {
            ++pos;
            if (!digits()) return Fail("bad fraction");
        }
        if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
            ++pos;
            if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) ++pos;
            if (!digits()) return Fail("bad exponent");
        }
        out = std::strtod(text.substr(start, pos - start).c_str(), nullptr);
        return true;
    }
    bool Value(Json& out, int depth) {
        if (depth > 64) return Fail("too deep");
        Space();
        if (pos >= text.size()) return Fail("unexpected end");
        char c = text[pos];
        if (c == '{') {
            out.type = Json::Type::Object;
            ++pos;
            Space();
            if (pos < text.size() && text[pos] == '}') return ++pos, true;
            for (;;) {
                Space();
                std::string key;
                if (pos >= text.size() || !String(key)) return Fail("expected a key");
                if (out.object.count(key)) return Fail("duplicate key");
                Space();
                if (pos >= text.size() || text[pos] != ':') return Fail("expected ':'");
                ++pos;
                if (!Value(out.object[key], depth + 1)) return false;
                Space();
                if (pos < text.size() && text[pos] == ',') {
                    ++pos;
                    continue;
                }
                if (pos < text.size() && text[pos] == '}') return ++pos, true;
                return Fail("expected ',' or '}'");
            }
        }
        if (c == '[') {
            out.type = Json::Type::Array;
            ++pos;
            Space();
            if (pos < text.size() && text[pos] == ']') return ++pos, true;
            for (;;) {
                out.array.emplace_back();
                if (!Value(out.array.back(), depth + 1)) return false;
                Space();
                if (pos < text.size() && text[pos] == ',') {
                    ++pos;
                    continue;
                }
                if (pos < text.size() && text[pos] == ']') return ++pos, true;
                return Fail("expected ',' or ']'");
            }
        }
        if (c == '"') return out.type = Json::Type::String, String(out.string);
        if (c == 't') return out.type = Json::Type::Bool, out.boolean = true, Literal("true");
        if (c == 'f') return out.type = Json::Type::Bool, out.boolean = false, Literal("false");
        if (c == 'n') return out.type = Json::Type::Null, Literal("null");
        out.type = Json::Type::Number;
        return Number(out.number);
    }

    const std::string& text;
    std::size_t pos = 0;
    std::string error;
};

}  // namespace snell::testing
