// The scanner (re2c 3.0; the build turns this into generated/pov_lexer.cpp).
//
// Bounds: re2c runs in sentinel mode on the NUL that ends every std::string. No rule matches
// a NUL except the single-byte one, so the generated automaton stops at the first NUL it sees,
// and that rule compares the position with the real end: a NUL inside the text is a stray
// byte, the final one is the end of file. Comments and strings are scanned by hand with
// explicit `cursor < limit` checks, because they may legitimately contain anything.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

#include "grammar/keywords.h"
#include "grammar/lexer.h"
#include "grammar/parser.h"
#include "support/spelling.h"

namespace snell::grammar {

namespace {


bool IsSpace(unsigned char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Bytes that can begin a token or separate tokens. Everything else (control characters,
// '@', '$', '%', '^', '~', '`', '\'', '\\', non-ASCII bytes) is stray outside strings and
// comments.
bool IsSourceByte(unsigned char c) {
    if (IsSpace(c)) return true;
    if (c >= 'a' && c <= 'z') return true;
    if (c >= 'A' && c <= 'Z') return true;
    if (c >= '0' && c <= '9') return true;
    static constexpr std::string_view kPunctuation = "_\"#{}()[]<>,;.?:+-*/=!&|";
    return c != 0 && kPunctuation.find(static_cast<char>(c)) != std::string_view::npos;
}

// Length of the valid UTF-8 sequence at p (at most `available` bytes), 0 if invalid.
std::size_t Utf8Length(const unsigned char* p, std::size_t available) {
    unsigned char c = p[0];
    std::size_t length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3
                                      : (c >> 3) == 0x1E ? 4 : 0;
    if (length == 0 || length > available) return 0;
    for (std::size_t i = 1; i < length; ++i)
        if ((p[i] & 0xC0) != 0x80) return 0;
    // Reject overlong forms, surrogates and code points past U+10FFFF.
    if (length == 2 && c < 0xC2) return 0;
    if (length == 3 && c == 0xE0 && p[1] < 0xA0) return 0;
    if (length == 3 && c == 0xED && p[1] >= 0xA0) return 0;
    if (length == 4 && c == 0xF0 && p[1] < 0x90) return 0;
    if (length == 4 && (c > 0xF4 || (c == 0xF4 && p[1] >= 0x90))) return 0;
    return length;
}

struct WordToken {
    std::string_view word;
    Tok kind;
};

struct DirectiveWord {
    std::string_view word;
    Dir dir;
};

constexpr WordToken kColourWords[] = {
    {"blue", Tok::Blue},     {"color", Tok::Color}, {"colour", Tok::Color},
    {"filter", Tok::Filter}, {"green", Tok::Green}, {"red", Tok::Red},
    {"rgb", Tok::Rgb},       {"rgbf", Tok::Rgbf},   {"rgbft", Tok::Rgbft},
    {"rgbt", Tok::Rgbt},     {"transmit", Tok::Transmit},
};

constexpr DirectiveWord kDirectiveTokens[] = {
    {"break", Dir::Break},     {"case", Dir::Case},       {"debug", Dir::Debug},
    {"declare", Dir::Declare}, {"default", Dir::Default}, {"else", Dir::Else},
    {"elseif", Dir::Elseif},   {"end", Dir::End},         {"error", Dir::Error},
    {"fclose", Dir::Fclose},   {"fopen", Dir::Fopen},     {"for", Dir::For},
    {"if", Dir::If},           {"ifdef", Dir::Ifdef},     {"ifndef", Dir::Ifndef},
    {"include", Dir::Include}, {"local", Dir::Local},     {"macro", Dir::Macro},
    {"range", Dir::Range},     {"read", Dir::Read},       {"switch", Dir::Switch},
    {"undef", Dir::Undef},     {"version", Dir::Version}, {"warning", Dir::Warning},
    {"while", Dir::While},     {"write", Dir::Write},
};

constexpr std::string_view kUnsupportedDirectives[] = {"render", "statistics"};

template <typename T, std::size_t N>
const T* Find(const T (&table)[N], std::string_view word) {
    for (const T& entry : table)
        if (entry.word == word) return &entry;
    return nullptr;
}


}  // namespace

Lexer::Lexer(const support::SourceManager& sources, support::FileId file,
             support::Diagnostics& diags, const ParseLimits& limits,
             std::deque<std::string>& strings)
    : file(file), diags(diags), limits(limits), strings(strings) {
    std::string_view text = sources.Text(file);
    // The sentinel contract: the view comes from a std::string, so text.data()[size] == '\0'.
    // An unknown file id gives an empty view with no data; lex a literal "" instead.
    if (text.data() == nullptr) text = "";
    base = reinterpret_cast<Cursor>(text.data());
    cursor = base;
    limit = base + text.size();
    if (text.size() >= std::numeric_limits<std::uint32_t>::max()) {
        diags.Error({file, 0, 0}, "file too large (4 GiB or more)");
        done = endedByError = true;
    } else if (LooksBinary()) {
        diags.Error({file, 0, 1}, "this does not look like a scene file (binary data)");
        done = endedByError = true;
    } else if (text.substr(0, 3) == "\xEF\xBB\xBF") {
        cursor += 3;  // a UTF-8 byte order mark, as Windows editors write
    }
}

// A file whose first kilobytes are mostly bytes no scene contains would produce one stray-byte
// error after another; one error saying what it is serves better.
bool Lexer::LooksBinary() const {
    std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(limit - base), 4096);
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n;) {
        unsigned char c = base[i];
        if (c == 0 || (c < 0x20 && !IsSpace(c)) || c == 0x7F) {
            ++bad;
            ++i;
        } else if (c >= 0x80) {
            std::size_t length = Utf8Length(base + i, n - i);
            if (length == 0) ++bad;
            i += std::max<std::size_t>(length, 1);
        } else {
            ++i;
        }
    }
    return bad >= 8 && bad * 10 > n;
}

Token Lexer::EndOfFile() {
    done = true;
    return Token{Tok::End, Dir::None, {file, Offset(limit), Offset(limit)}};
}

bool Lexer::Push(char kind, Cursor start, std::string name) {
    if (open.size() >= static_cast<std::size_t>(std::max(limits.maxNesting, 1))) {
        diags.Error(Range(start, cursor),
                    "nesting too deep: more than " + std::to_string(limits.maxNesting) +
                        " blocks, parentheses, brackets and directives are open here");
        endedByError = true;
        return false;
    }
    open.push_back({kind, Range(start, cursor), std::move(name)});
    return true;
}

// Closes the innermost bracket of this kind. Unclosed parentheses and brackets opened inside it
// are forgotten (`sphere { foo( }`), but an unclosed block or directive is kept: in
// `union { #if (1) }` the '}' closes the union and the #if is what end of file reports.
void Lexer::Pop(char kind) {
    for (std::size_t i = open.size(); i-- > 0;) {
        if (open[i].kind != kind) continue;
        std::size_t kept = i;
        for (std::size_t j = i + 1; j < open.size(); ++j)
            if (open[j].kind == '{' || open[j].kind == '#') open[kept++] = std::move(open[j]);
        open.resize(kept);
        return;
    }
}

// Skips `( ... )` with nested parentheses and strings if it comes next, else the rest of the
// line.
void Lexer::SkipDirectiveArguments() {
    Cursor p = cursor;
    while (p < limit && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
    if (p == limit || *p != '(') {
        SkipLineComment();
        return;
    }
    int depth = 0;
    bool inString = false;
    for (; p < limit; ++p) {
        if (inString) {
            if (*p == '\\' && p + 1 < limit) ++p;
            else if (*p == '"' || *p == '\n') inString = false;
        } else if (*p == '"') {
            inString = true;
        } else if (*p == '(') {
            ++depth;
        } else if (*p == ')' && --depth == 0) {
            ++p;
            break;
        }
    }
    cursor = p;
}

void Lexer::SkipLineComment() {
    while (cursor < limit && *cursor != '\n') ++cursor;
}

// POV-Ray nests block comments: each "/*" needs its own "*/".
bool Lexer::SkipBlockComment(Cursor start) {
    int depth = 1;
    while (cursor < limit) {
        if (cursor + 1 < limit && cursor[0] == '/' && cursor[1] == '*') {
            ++depth;
            cursor += 2;
        } else if (cursor + 1 < limit && cursor[0] == '*' && cursor[1] == '/') {
            cursor += 2;
            if (--depth == 0) return true;
        } else {
            ++cursor;
        }
    }
    diags.Error(Range(start, start + 2), "unterminated comment");
    endedByError = true;
    return false;
}

// One error for a whole run of bytes that cannot start a token.
void Lexer::StrayRun(Cursor start) {
    while (cursor < limit && !IsSourceByte(*cursor)) ++cursor;
    bool utf8 = true;
    bool control = false;
    bool hasNul = false;
    std::size_t characters = 0;
    for (Cursor p = start; p < cursor;) {
        std::size_t length = Utf8Length(p, static_cast<std::size_t>(cursor - p));
        if (*p == 0) hasNul = true;
        if (length == 0) utf8 = false;
        if (*p < 0x20 || *p == 0x7F) control = true;
        p += std::max<std::size_t>(length, 1);
        ++characters;
    }
    std::string message;
    if (hasNul) {
        message = "unexpected NUL byte in the source";
    } else if (!utf8) {
        message = "invalid UTF-8 in the source (stray bytes)";
    } else if (control) {
        message = "unexpected control character in the source";
    } else if (characters == 1) {
        message = "unexpected character '" + std::string(start, cursor) + "'";
    } else {
        std::size_t shown = std::min<std::size_t>(static_cast<std::size_t>(cursor - start), 40);
        message = "unexpected characters '" + std::string(start, start + shown) + "'";
    }
    diags.Error(Range(start, cursor), message);
}

Token Lexer::LexNumber(Cursor start) {
    const char* first = reinterpret_cast<const char*>(start);
    const char* last = reinterpret_cast<const char*>(cursor);
    double value = 0.0;
    auto [end, error] = std::from_chars(first, last, value);
    if (error == std::errc::result_out_of_range) {
        // from_chars reports underflow and overflow alike; only overflow loses the value
        // (a tiny number is as good as 0). Decide by the decimal exponent.
        std::string_view text(first, static_cast<std::size_t>(last - first));
        std::size_t e = text.find_first_of("eE");
        long exponent = 0;
        if (e != std::string_view::npos) {
            std::string_view digits = text.substr(e + 1);
            bool negative = !digits.empty() && digits[0] == '-';
            if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) digits.remove_prefix(1);
            for (char c : digits) exponent = std::min(exponent * 10 + (c - '0'), 100000L);
            if (negative) exponent = -exponent;
        }
        std::string_view mantissa = text.substr(0, e);
        std::size_t point = mantissa.find('.');
        std::string_view integer = mantissa.substr(0, point);
        std::size_t leading = integer.find_first_not_of('0');
        long integerDigits =
            leading == std::string_view::npos ? 0 : static_cast<long>(integer.size() - leading);
        value = 0.0;
        if (integerDigits + exponent > 0) {
            diags.Error(Range(start, cursor),
                        "number '" + std::string(text) + "' is too large for a double");
        }
    } else if (error != std::errc() || end != last) {
        diags.Error(Range(start, cursor), "malformed number");
        value = 0.0;
    }
    Token t = Make(Tok::Number, start);
    t.number = value;
    t.text = std::string_view(first, static_cast<std::size_t>(last - first));
    return t;
}

Token Lexer::LexString(Cursor start) {
    std::string value;
    Cursor badRun = nullptr;  // start of a run of invalid bytes being skipped
    auto flushBad = [&](Cursor at) {
        if (!badRun) return;
        diags.Error(Range(badRun, at), "invalid bytes in string (control characters or invalid UTF-8)");
        badRun = nullptr;
    };
    // POV-Ray lets a string run over several lines (shapes3.inc has one). One that never
    // closes is reported on its first line, and lexing goes on from the next.
    Cursor firstNewline = nullptr;
    std::size_t valueAtNewline = 0;
    while (true) {
        if (cursor >= limit) {
            if (firstNewline) {
                badRun = nullptr;
                cursor = firstNewline;
                value.resize(valueAtNewline);
            }
            flushBad(cursor);
            diags.Error(Range(start, cursor), "unterminated string");
            return MakeText(Tok::String, start, std::move(value));
        }
        if (*cursor == '\n') {
            if (!firstNewline) {
                firstNewline = cursor;
                valueAtNewline = value.size();
            }
            flushBad(cursor);
            value += '\n';
            ++cursor;
            continue;
        }
        unsigned char c = *cursor;
        if (c == '"') {
            flushBad(cursor);
            ++cursor;
            return MakeText(Tok::String, start, std::move(value));
        }
        if (c == '\\') {
            flushBad(cursor);
            if (cursor + 1 >= limit || cursor[1] == '\n') {
                ++cursor;
                continue;  // reported as unterminated on the next round
            }
            unsigned char e = cursor[1];
            char resolved = 0;
            switch (e) {
                case 'n': resolved = '\n'; break;
                case 't': resolved = '\t'; break;
                case 'r': resolved = '\r'; break;
                case 'a': resolved = '\a'; break;
                case 'b': resolved = '\b'; break;
                case 'f': resolved = '\f'; break;
                case 'v': resolved = '\v'; break;
                case '\\': resolved = '\\'; break;
                case '"': resolved = '"'; break;
                case '\'': resolved = '\''; break;
                default: break;
            }
            if (resolved) {
                value += resolved;
                cursor += 2;
                continue;
            }
            std::size_t length = Utf8Length(cursor + 1, static_cast<std::size_t>(limit - cursor - 1));
            if (length == 0 || cursor[1] < 0x20) {
                // Not text: leave the byte to the invalid-run check below.
                value += '\\';
                ++cursor;
                continue;
            }
            // A file of Windows paths could otherwise bury everything else in warnings.
            if (++escapeWarnings <= kMaxEscapeWarnings) {
                diags.Warning(Range(cursor, cursor + 1 + length),
                              "unknown escape sequence '\\" +
                                  std::string(cursor + 1, cursor + 1 + length) +
                                  "' (kept as written)" +
                                  (escapeWarnings == kMaxEscapeWarnings
                                       ? "; further ones in this file are not reported"
                                       : ""));
            }
            // Kept as written so that Windows paths such as "C:\scenes" survive.
            value.append(cursor, cursor + 1 + length);
            cursor += 1 + length;
            continue;
        }
        std::size_t length = Utf8Length(cursor, static_cast<std::size_t>(limit - cursor));
        if (length == 0 || (c < 0x20 && c != '\t' && c != '\r') || c == 0x7F) {
            if (!badRun) badRun = cursor;
            ++cursor;
            continue;
        }
        flushBad(cursor);
        value.append(cursor, cursor + length);
        cursor += length;
    }
}

Token Lexer::LexWord(Cursor start) {
    std::string_view word(reinterpret_cast<const char*>(start),
                          static_cast<std::size_t>(cursor - start));
    lastWord = word;
    Token t = Make(Tok::Ident, start);
    t.text = word;
    if (word == "declare" || word == "include") {
        // POV-Ray's old directives without '#': read as the directive, with its warning.
        diags.Warning(t.range, "'" + std::string(word) + "' without '#' is an old form; write '#" +
                                   std::string(word) + "'");
        lastWord = {};
        t.kind = Tok::Directive;
        t.dir = word == "declare" ? Dir::Declare : Dir::Include;
        return t;
    }
    if (const WordToken* colour = Find(kColourWords, word)) {
        t.kind = colour->kind;
    } else if (word == "array") {
        t.kind = Tok::Array;
    } else if (IsReservedKeyword(word)) {
        t.kind = Tok::Keyword;
    }
    return t;
}

// `#word` or `# word`. An unknown directive is reported; if it is close to a real one it is
// read as that one, so that `#delcare X = 1;` does not cascade into errors about `X = 1`.
std::optional<Token> Lexer::LexDirective(Cursor start) {
    Cursor wordStart = start + 1;
    while (*wordStart == ' ' || *wordStart == '\t') ++wordStart;
    std::string word(wordStart, cursor);
    const DirectiveWord* entry = Find(kDirectiveTokens, word);
    if (!entry && std::find(std::begin(kUnsupportedDirectives), std::end(kUnsupportedDirectives),
                            word) != std::end(kUnsupportedDirectives)) {
        diags.Error(Range(start, cursor), "'#" + word + "' is not supported by snell");
        SkipDirectiveArguments();
        return std::nullopt;
    }
    if (!entry) {
        std::vector<std::string_view> candidates(DirectiveWords().begin(), DirectiveWords().end());
        std::string suggestion = support::ClosestMatch(word, candidates);
        std::string message = "unknown directive '#" + word + "'";
        if (!suggestion.empty()) message += "; did you mean '#" + suggestion + "'?";
        diags.Error(Range(start, cursor), message);
        if (suggestion.empty()) return std::nullopt;
        entry = Find(kDirectiveTokens, suggestion);
    }
    if (OpensDirectiveBlock(entry->dir)) {
        if (!Push('#', start, std::string(entry->word))) return EndOfFile();
    } else if (entry->dir == Dir::End) {
        Pop('#');
    }
    lastWord = {};
    Token t = Make(Tok::Directive, start);
    t.dir = entry->dir;
    t.text = entry->word;
    return t;
}

Token Lexer::Next() {
    if (done) return Token{Tok::End, Dir::None, {file, Offset(limit), Offset(limit)}};
    // Words are remembered for one token only, to name the block a '{' opens.
    std::string previousWord(lastWord);
    lastWord = {};
    for (;;) {
        if (diags.ShouldStop()) {
            endedByError = true;
            return EndOfFile();
        }
        Cursor start = cursor;
        /*!re2c
            re2c:define:YYCTYPE = "unsigned char";
            re2c:define:YYCURSOR = "cursor";
            re2c:define:YYMARKER = "marker";
            re2c:yyfill:enable = 0;
            re2c:indent:top = 2;

            digits = [0-9]+;
            exponent = [eE] [+-]? digits;
            number = digits ("." [0-9]*)? exponent? | "." digits exponent?;
            word = [A-Za-z_][A-Za-z0-9_]*;

            "\x00" {
                if (start == limit) return EndOfFile();
                StrayRun(start);
                continue;
            }
            [ \t\n\r\v\f]+ { continue; }
            "//" { SkipLineComment(); continue; }
            "/*" {
                if (!SkipBlockComment(start)) return EndOfFile();
                continue;
            }
            number { return LexNumber(start); }
            "\"" { return LexString(start); }
            "#" [ \t]* word {
                std::optional<Token> directive = LexDirective(start);
                if (directive) return std::move(*directive);
                continue;
            }
            "#" {
                diags.Error(Range(start, cursor), "expected a directive name after '#'");
                continue;
            }
            word { return LexWord(start); }

            "{" {
                if (!Push('{', start, previousWord)) return EndOfFile();
                return Make(Tok::LBrace, start);
            }
            "}" { Pop('{'); return Make(Tok::RBrace, start); }
            "(" {
                if (!Push('(', start, previousWord)) return EndOfFile();
                return Make(Tok::LParen, start);
            }
            ")" { Pop('('); return Make(Tok::RParen, start); }
            "[" {
                if (!Push('[', start, previousWord)) return EndOfFile();
                return Make(Tok::LBracket, start);
            }
            "]" { Pop('['); return Make(Tok::RBracket, start); }
            "<=" { return Make(Tok::Le, start); }
            ">=" { return Make(Tok::Ge, start); }
            "!=" { return Make(Tok::Ne, start); }
            "<" { return Make(Tok::Lt, start); }
            ">" { return Make(Tok::Gt, start); }
            "," { return Make(Tok::Comma, start); }
            ";" { return Make(Tok::Semi, start); }
            "." { return Make(Tok::Dot, start); }
            "?" { return Make(Tok::Question, start); }
            ":" { return Make(Tok::Colon, start); }
            "+" { return Make(Tok::Plus, start); }
            "-" { return Make(Tok::Minus, start); }
            "*" { return Make(Tok::Star, start); }
            "/" { return Make(Tok::Slash, start); }
            "=" { return Make(Tok::Eq, start); }
            "!" { return Make(Tok::Not, start); }
            "&" { return Make(Tok::And, start); }
            "|" { return Make(Tok::Or, start); }

            * { StrayRun(start); continue; }
        */
    }
}

}  // namespace snell::grammar
