#include "interpreter/builder.h"

#include "interpreter/registry.h"
#include "support/spelling.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace snell::interp {

void BlockState::ApplyTransform(Interp& in, const scene::Transform&, support::SourceRange at) {
    in.Fail(at, fmt::format("{} cannot be transformed", Name()));
}

std::string Describe(const Token& t) {
    switch (t.kind) {
        case Token::Kind::End:
            return "the end of the block";
        case Token::Kind::Keyword:
            return fmt::format("keyword '{}'", t.name);
        case Token::Kind::Word:
            return fmt::format("'{}'", t.name);
        case Token::Kind::Value: {
            ValueKind k = t.value.Kind();
            std::string_view n = KindName(k);
            bool vowel =
                !n.empty() && std::string_view("aeiou").find(n[0]) != std::string_view::npos;
            if (k == ValueKind::Vector) return fmt::format("a {}-component vector", t.value.Dims());
            return fmt::format("{} {}", vowel ? "an" : "a", n);
        }
    }
    return "something else";
}

std::string Describe(const Value& v) {
    Token t;
    t.kind = Token::Kind::Value;
    t.value = v;
    return Describe(t);
}

void UnknownKeyword(Interp& in, const Token& t, const BlockState& state) {
    std::vector<const KeywordInfo*> elsewhere = in.registry.Named(t.name);
    support::Diagnostic d{support::Severity::Error, t.range, "", {}};
    bool modifierElsewhere = false;
    for (const KeywordInfo* k : elsewhere) modifierElsewhere |= k->modifier != nullptr;
    if (modifierElsewhere) {
        d.message = fmt::format("'{}' is not allowed in {}", t.name, state.Name());
        std::string places;
        CtxSet seen = 0;
        for (const KeywordInfo* k : elsewhere) {
            for (CtxSet bit = 1; bit && bit <= k->where; bit <<= 1) {
                if (!(k->where & bit) || (seen & bit)) continue;
                seen |= bit;
                if (!places.empty()) places += ", ";
                places += ContextName(bit);
            }
        }
        d.Note({}, fmt::format("'{}' belongs in {}", t.name, places));
    } else if (t.kind == Token::Kind::Word) {
        // An identifier nobody declared, in a place where keywords go: a misspelt keyword or
        // a misspelt identifier. Suggest whichever is closer.
        std::vector<std::string_view> keywords = in.registry.CandidatesIn(state.where);
        std::vector<std::string_view> idents = in.IdentifierCandidates();
        std::vector<std::string_view> all = keywords;
        all.insert(all.end(), idents.begin(), idents.end());
        std::string best = support::ClosestMatch(t.name, all);
        bool isIdent =
            !best.empty() && std::find(keywords.begin(), keywords.end(), best) == keywords.end();
        d.message = isIdent ? fmt::format("undeclared identifier '{}'", t.name)
                            : fmt::format("unknown keyword '{}' in {}", t.name, state.Name());
        if (!best.empty()) d.Note({}, fmt::format("did you mean '{}'?", best));
    } else if (in.registry.FindBlock(t.name)) {
        d.message = fmt::format("'{}' must be followed by {{ ... }}", t.name);
    } else {
        d.message = fmt::format("'{}' is not allowed in {}", t.name, state.Name());
        Interp::AddSuggestion(d, t.name, in.registry.CandidatesIn(state.where));
    }
    in.Fail(std::move(d));
}

namespace {
bool IsBlockValue(const Value& v) {
    switch (v.Kind()) {
        case ValueKind::Float:
        case ValueKind::Vector:
        case ValueKind::Colour:
        case ValueKind::String:
        case ValueKind::Matrix:
            return false;
        default:
            return true;
    }
}
}  // namespace

bool ReadBody(Interp& in, Stream& s, BlockState& state) {
    s.consumer = &state;
    bool skipArguments = false;
    std::size_t errorsBefore = in.diags.ErrorCount();
    for (;;) {
        Token t = s.Take();
        if (t.kind == Token::Kind::End) break;
        try {
            if (t.kind == Token::Kind::Keyword || t.kind == Token::Kind::Word) {
                const KeywordInfo* k = in.registry.FindModifier(t.name, state.where);
                if (!k) UnknownKeyword(in, t, state);
                k->modifier(in, s, state, t);
            } else if (t.value.Is(ValueKind::Error)) {
                // A failed item, reported already.
            } else if (skipArguments && !IsBlockValue(t.value)) {
                // Arguments of the unknown keyword just reported: one error is enough.
                continue;
            } else if (t.value.Is(ValueKind::Transform) && (state.where & ctx::Transformable)) {
                state.ApplyTransform(in, t.value.Payload<scene::Transform>(), t.range);
            } else if (!state.TakeValue(in, s, t)) {
                in.Fail(t.range, fmt::format("{} is not allowed in {}", Describe(t), state.Name()));
            }
            skipArguments = false;
        } catch (const EvalError&) {
            // Reported already; carry on with the next modifier, quietly dropping the
            // arguments of an unknown keyword.
            skipArguments = t.kind == Token::Kind::Keyword || t.kind == Token::Kind::Word;
        }
    }
    s.consumer = nullptr;
    return in.diags.ErrorCount() == errorsBefore;
}

Value Convert(Interp& in, const Value& v, ArgType type, support::SourceRange range,
              std::string_view what) {
    auto wrong = [&]() {
        Token t;
        t.kind = Token::Kind::Value;
        t.value = v;
        in.Fail(range, fmt::format("expected {}, found {}", what, Describe(t)));
    };
    if (v.Is(ValueKind::Error)) throw EvalError{};
    switch (type) {
        case ArgType::Float:
            if (!v.Is(ValueKind::Float)) wrong();
            return v;
        case ArgType::Vector: {
            if (v.Is(ValueKind::Float)) return Value::Vector3(glm::dvec3(v.AsFloat()));
            if (!v.Is(ValueKind::Vector) || v.Dims() > 3) wrong();
            return Value::Vector3(v.AsVec3());  // a 2-vector's z is 0
        }
        case ArgType::Colour: {
            double c[5] = {0, 0, 0, 0, 0};
            if (v.Is(ValueKind::Float)) {
                std::fill(c, c + 5, v.AsFloat());
            } else if (v.Is(ValueKind::Vector) || v.Is(ValueKind::Colour)) {
                for (int i = 0; i < v.Dims() && i < 5; ++i) c[i] = v.Num(i);
            } else {
                wrong();
            }
            return Value::Colour5(c);
        }
    }
    return v;
}

Arg ReadArg(Interp& in, Stream& s, ArgType type, std::string_view what) {
    const Token& next = s.Peek();
    if (next.kind == Token::Kind::Word) {
        // A value was expected: this is an identifier nobody declared, not a keyword.
        Token t = s.Take();
        support::Diagnostic d{support::Severity::Error,
                              t.range,
                              fmt::format("undeclared identifier '{}'", t.name),
                              {}};
        Interp::AddSuggestion(d, t.name, in.IdentifierCandidates());
        in.Fail(std::move(d));
    }
    if (next.kind != Token::Kind::Value) {
        support::SourceRange at = next.kind == Token::Kind::End ? s.EndRange() : next.range;
        // Leave the token for the body loop: a missing argument should not also swallow
        // the next modifier.
        in.Fail(at, fmt::format("expected {}, found {}", what, Describe(next)));
    }
    Token t = s.Take();
    Arg a;
    a.range = t.range;
    a.source = t.source;
    a.owner = t.owner;
    a.value = Convert(in, t.value, type, t.range, what);
    return a;
}

std::string FindDataFile(Interp& in, const std::string& name, support::SourceRange at,
                         const char* extraDir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path asked(name);
    if (asked.is_absolute()) return fs::is_regular_file(asked, ec) ? asked.string() : "";
    std::vector<fs::path> dirs{fs::path(in.sources.Path(at.file)).parent_path()};
    for (const std::string& lib : in.options.libraryPaths) dirs.emplace_back(lib);
    if (!in.options.stdlibPath.empty()) dirs.emplace_back(in.options.stdlibPath);
    if (extraDir) dirs.emplace_back(extraDir);
    for (const fs::path& d : dirs)
        if (fs::is_regular_file(d / asked, ec)) return (d / asked).string();
    return "";
}

double ReadFloat(Interp& in, Stream& s, std::string_view what, support::SourceRange* at) {
    Arg a = ReadArg(in, s, ArgType::Float, what);
    if (at) *at = a.range;
    return a.value.AsFloat();
}

glm::dvec3 ReadVector(Interp& in, Stream& s, std::string_view what, support::SourceRange* at) {
    Arg a = ReadArg(in, s, ArgType::Vector, what);
    if (at) *at = a.range;
    return a.value.AsVec3();
}

scene::Colour ReadColour(Interp& in, Stream& s, std::string_view what, support::SourceRange* at) {
    Arg a = ReadArg(in, s, ArgType::Colour, what);
    if (at) *at = a.range;
    return a.value.AsColour();
}

std::optional<double> OptionalFloat(Interp& in, Stream& s) {
    const Token& next = s.Peek();
    if (!next.IsValue(ValueKind::Float)) return std::nullopt;
    return s.Take().value.AsFloat();
}

bool OptionalBool(Interp& in, Stream& s) {
    std::optional<double> v = OptionalFloat(in, s);
    return v ? Interp::Truthy(*v) : true;
}

bool IsLiteral(const grammar::Expr* e, double value) {
    using K = grammar::Expr::Kind;
    if (!e) return false;
    switch (e->kind) {
        case K::Number:
            return e->number == value;
        case K::Unary:
            return e->unaryOp == grammar::UnaryOp::Negate && !e->args.empty() &&
                   IsLiteral(e->args[0].get(), -value);
        case K::Vector:
            return std::all_of(e->args.begin(), e->args.end(), [&](const grammar::ExprPtr& a) {
                return IsLiteral(a.get(), value);
            });
        default:
            return false;
    }
}

void SkipArguments(Stream& s) {
    while (s.Peek().kind == Token::Kind::Value) s.Take();
}

void WarnUnsupported(Interp& in, const Token& keyword, std::string_view effect) {
    in.Warn(keyword.range, fmt::format("'{}' is not supported by snell; {}", keyword.name, effect));
}

}  // namespace snell::interp
