// libFuzzer harness over the scene language: lexer + parser (+ printers) + interpreter, with
// invariant checks that abort on violation so the fuzzer reports them like crashes. The
// interpreter runs under a small budget so that runaway loops end fast instead of timing out.

#include "grammar/parser.h"
#include "interpreter/interpreter.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <unistd.h>

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

namespace {

using snell::grammar::Body;
using snell::grammar::Expr;
using snell::grammar::Item;
using snell::support::SourceRange;

[[noreturn]] void Fail(const char* what) {
    std::fprintf(stderr, "fuzz_lang invariant violated: %s\n", what);
    std::abort();
}

struct Checker {
    snell::support::FileId file;
    std::size_t size;
    int maxDepth;

    void Range(const SourceRange& r) const {
        if (r.file != file) Fail("range in another file");
        if (r.begin > r.end || r.end > size) Fail("range outside the text");
    }
    void Check(const Expr& e, int depth) const {
        if (depth > maxDepth) Fail("tree deeper than ParseLimits::maxDepth");
        Range(e.range);
        for (const auto& a : e.args) {
            if (!a) Fail("null argument");
            Check(*a, depth + 1);
        }
        for (const auto& c : e.colour) {
            if (!c.value) Fail("colour part without a value");
            Check(*c.value, depth + 1);
        }
        Check(e.body, depth + 1);
    }
    void Check(const Body& body, int depth) const {
        for (const Item& item : body) Check(item, depth);
    }
    void Check(const Item& item, int depth) const {
        if (depth > maxDepth) Fail("tree deeper than ParseLimits::maxDepth");
        Range(item.range);
        if (item.kind == Item::Kind::Expr && !item.expr) Fail("expression item without expr");
        if (item.expr) Check(*item.expr, depth + 1);
        for (const auto& e : item.exprs) Check(*e, depth + 1);
        for (const auto& b : item.branches) {
            for (const auto& e : b.exprs) Check(*e, depth + 1);
            Check(b.body, depth + 1);
        }
        Check(item.body, depth + 1);
        Check(item.elseBody, depth + 1);
    }
};

// A strict JSON syntax check of DumpAstJson's output (objects, arrays, strings, numbers).
class JsonValidator {
  public:
    explicit JsonValidator(std::string_view text) : s(text) {}
    bool Valid() {
        Space();
        if (!Value(0)) return false;
        Space();
        return i == s.size();
    }

  private:
    void Space() {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\t' || s[i] == '\r')) ++i;
    }
    bool Literal(std::string_view word) {
        if (s.substr(i, word.size()) != word) return false;
        i += word.size();
        return true;
    }
    bool String() {
        if (i >= s.size() || s[i] != '"') return false;
        for (++i; i < s.size(); ++i) {
            unsigned char c = static_cast<unsigned char>(s[i]);
            if (c == '"') {
                ++i;
                return true;
            }
            if (c < 0x20) return false;
            if (c == '\\') {
                if (++i >= s.size()) return false;
                if (s[i] == 'u') {
                    for (int k = 0; k < 4; ++k)
                        if (++i >= s.size() || !std::isxdigit(static_cast<unsigned char>(s[i])))
                            return false;
                } else if (std::string_view("\"\\/bfnrt").find(s[i]) == std::string_view::npos) {
                    return false;
                }
            }
        }
        return false;
    }
    bool Number() {
        std::size_t start = i;
        if (i < s.size() && s[i] == '-') ++i;
        while (i < s.size() &&
               std::string_view("0123456789.eE+-").find(s[i]) != std::string_view::npos)
            ++i;
        return i > start;
    }
    bool Value(int depth) {
        if (depth > 100000) return false;
        Space();
        if (i >= s.size()) return false;
        char c = s[i];
        if (c == '{' || c == '[') {
            char close = c == '{' ? '}' : ']';
            ++i;
            Space();
            if (i < s.size() && s[i] == close) {
                ++i;
                return true;
            }
            while (true) {
                if (c == '{') {
                    Space();
                    if (!String()) return false;
                    Space();
                    if (i >= s.size() || s[i++] != ':') return false;
                }
                if (!Value(depth + 1)) return false;
                Space();
                if (i < s.size() && s[i] == ',') {
                    ++i;
                    continue;
                }
                if (i < s.size() && s[i] == close) {
                    ++i;
                    return true;
                }
                return false;
            }
        }
        if (c == '"') return String();
        if (c == 't') return Literal("true");
        if (c == 'f') return Literal("false");
        if (c == 'n') return Literal("null");
        return Number();
    }

    std::string_view s;
    std::size_t i = 0;
};

// Every input runs in a fresh, empty scratch folder that is also the current folder, so
// `#fopen ... write|append` (allowed in the current folder and the scene's folder, as POV-Ray)
// only ever writes there, and no input sees the files of an earlier one.
std::filesystem::path g_scratch;

void ResetScratch() {
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(g_scratch, error))
        std::filesystem::remove_all(entry.path(), error);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    char pattern[] = "/tmp/snell-fuzz-XXXXXX";
    if (!mkdtemp(pattern)) Fail("cannot make the scratch folder");
    g_scratch = pattern;
    if (chdir(pattern) != 0) Fail("cannot enter the scratch folder");
    std::atexit([] {
        std::error_code error;
        std::filesystem::remove_all(g_scratch, error);
    });
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (g_scratch.empty()) Fail("LLVMFuzzerInitialize was not called");
    ResetScratch();
    snell::support::SourceManager sources;
    snell::support::Diagnostics diags(sources);  // collect only
    std::string text(reinterpret_cast<const char*>(data), size);
    snell::support::FileId id = sources.AddBuffer("fuzz.pov", std::move(text));
    snell::grammar::ParseLimits limits;
    auto file = snell::grammar::Parse(sources, id, diags, limits);
    if (!file) Fail("Parse returned null");
    Checker{id, size, limits.maxDepth + 2}.Check(file->items, 0);
    for (const auto& d : diags.All()) {
        if (d.range.IsValid() && (d.range.begin > d.range.end || d.range.end > size))
            Fail("diagnostic range outside the text");
        std::string formatted = diags.Format(d);
        if (formatted.empty() || formatted.back() != '\n') Fail("diagnostic text malformed");
    }
    std::string dump = snell::grammar::DumpAst(*file, sources);
    if (!file->items.empty() && dump.empty()) Fail("empty dump of a non-empty tree");
    std::string json = snell::grammar::DumpAstJson(*file, sources);
    if (!JsonValidator(json).Valid()) Fail("DumpAstJson produced invalid JSON");

    // The interpreter on the same text: it must end (budget), report or succeed, never crash.
    snell::interp::Options options;
    options.budget.steps = 200'000;
    options.budget.macroDepth = 64;
    options.budget.objects = 20'000;
    options.budget.memoryBytes = 64ull << 20;
#ifdef SNELL_FUZZ_STDLIB_DIR
    options.stdlibPath = SNELL_FUZZ_STDLIB_DIR;
#endif
    snell::support::Diagnostics evalDiags(sources);
    auto scene = snell::interp::Evaluate(sources, id, evalDiags, options);
    if (scene && evalDiags.ErrorCount() != 0) Fail("Evaluate returned a scene despite errors");
    if (!scene && evalDiags.ErrorCount() == 0) Fail("Evaluate failed without an error");
    for (const auto& d : evalDiags.All()) {
        if (d.range.IsValid() && d.range.file == id && d.range.end > size)
            Fail("interpreter diagnostic range outside the text");
        evalDiags.Format(d);
    }
    return 0;
}
