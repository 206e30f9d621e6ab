// The directives, run by the engine as the token stream reaches them.
#include "interpreter/builder.h"
#include "interpreter/builtins.h"
#include "interpreter/engine.h"
#include "interpreter/evaluator.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <ostream>

namespace snell::interp {

using grammar::Dir;
using grammar::Tok;

namespace {
constexpr double kEpsilon = 1e-10;  // POV-Ray's parser EPSILON (loop ends, #case matches)
namespace fs = std::filesystem;

bool IsBuiltinName(std::string_view name) {
    return FindConstant(name) >= 0 || FindFunction(name) >= 0;
}

}  // namespace

/// Marks a directive's value parse, so the engine ends the value where a directive or the end
/// of the frame the directive stands in follows (macros called inside the value run on).
struct Engine::ArgScope {
    Engine& e;
    std::size_t savedDepth;
    explicit ArgScope(Engine& e) : e(e), savedDepth(e.argFrameDepth) {
        ++e.directiveArgs;
        e.argFrameDepth = e.frames.size();
    }
    ~ArgScope() {
        --e.directiveArgs;
        e.argFrameDepth = savedDepth;
    }
};

void Engine::RunDirective(const grammar::Token& d) {
    switch (d.dir) {
        case Dir::Declare:
        case Dir::Local: return Declare(d);
        case Dir::Undef: return Undef(d);
        case Dir::If: return If(d);
        case Dir::Ifdef:
        case Dir::Ifndef: return Ifdef(d);
        case Dir::While: return While(d);
        case Dir::For: return For(d);
        case Dir::Switch: return Switch(d);
        case Dir::Else:
        case Dir::Elseif:
        case Dir::Case:
        case Dir::Range:
        case Dir::End: return End(d);
        case Dir::Break: return Break(d);
        case Dir::Macro: return DefineMacro(d);
        case Dir::Include: return Include(d);
        case Dir::Debug:
        case Dir::Warning:
        case Dir::Error: return Message(d);
        case Dir::Version: return Version(d);
        case Dir::Default: return Default(d);
        case Dir::Fopen:
        case Dir::Fclose:
        case Dir::Read:
        case Dir::Write: return FileIo(d);
        case Dir::None: return;
    }
}

Value Engine::ReadValue() {
    ArgScope args(*this);
    grammar::ExprPtr live;
    Value v = in.Eval(ParseValueCached(false, {}, live));
    if (v.Is(ValueKind::Error)) throw EvalError{};
    return v;
}

// ------------------------------------------------------------------------------ #declare

void Engine::Declare(const grammar::Token& d) {
    bool local = d.dir == Dir::Local;
    const std::size_t framesAtStart = frames.size();
    grammar::Token name = Take();
    std::optional<Deprecation> deprecation;
    if (name.kind == Tok::Ident && name.text == "deprecated") {
        // #declare deprecated [once] "message" Name = ...
        Deprecation dep;
        if (Peek().kind == Tok::Keyword && Peek().text == "once") {
            Take();
            dep.once = true;
        }
        if (Peek().kind == Tok::String) dep.message = std::string(Take().text);
        deprecation = std::move(dep);
        name = Take();
    }
    if (name.kind != Tok::Ident)
        parser.Unexpected(name, fmt::format("a name after {}", grammar::DirectiveName(d.dir)));
    SymbolId id = in.symbols.Intern(name.text);
    const int scopeDepth = in.symbols.Depth();
    std::vector<grammar::ExprPtr> indices;
    while (Peek().kind == Tok::LBracket) {
        Take();
        indices.push_back(parser.ParseValue());
        parser.Expect(Tok::RBracket, "to close the index");
    }
    parser.Expect(Tok::Eq, "after the name");
    // The value ends where a directive follows (even without ';'): it must not run first.
    ArgScope whole(*this);
    if (IsBuiltinName(name.text)) {
        parser.ParseValue();
        TakeSemicolon();
        Rewind();
        in.Fail(name.range, fmt::format("cannot redefine the built-in '{}'", name.text));
    }
    if (!indices.empty()) {
        Value element = ReadValue();
        StrictSemicolon(TakeSemicolon(), element, name);
        Rewind();
        in.AssignElement(name.text, name.range, indices, std::move(element));
        return;
    }
    // Unsupported features inside the value are kept for the name's first use.
    Interp::Deferral deferred;
    Interp::Deferral* outer = in.deferral;
    in.deferral = &deferred;
    Value v;
    bool failed = false;
    try {
        v = ReadValue();
        ArgScope args(*this);
        // `#declare T = texture {...} texture {...}`: POV-Ray's layered texture.
        while (v.Is(ValueKind::Texture) && PeekOperator().kind == Tok::Keyword &&
               PeekOperator().text == "texture") {
            grammar::Token kw = Take();
            if (Peek().kind != Tok::LBrace) {
                Unget(std::move(kw));
                break;
            }
            Value layer = in.BuildBlockLive(kw, nullptr);
            if (!layer.Is(ValueKind::Texture)) break;
            TextureValue layered =
                LayerTextures(in, v.Payload<TextureValue>(), {}, layer.Payload<TextureValue>(), {},
                              kw.range);
            v = Value::Block(ValueKind::Texture,
                             std::make_shared<TextureValue>(std::move(layered)));
        }
        StrictSemicolon(TakeSemicolon(), v, name);
    } catch (const EvalError&) {
        failed = true;
        SkipRestOfDirective();
    } catch (...) {
        in.deferral = outer;
        throw;
    }
    in.deferral = outer;
    Rewind();
    // A macro whose expansion the value ended with is finished first (POV-Ray reads its #end
    // before assigning), so `#declare B = Round_Box(A, B, ...)` does not bind the macro's
    // parameter B.
    while (frames.size() > framesAtStart && pushed.empty() && !hasCurrent &&
           frames.back().index >= frames.back().end)
        LeaveFrame();
    auto bind = [&](Value value) {
        if (local)
            in.symbols.LocalAt(id, std::move(value), scopeDepth);
        else
            in.symbols.Declare(id, std::move(value));
        if (deprecation) in.deprecated[id] = *deprecation;
    };
    if (!deferred.diagnostics.empty() && !deferred.otherErrors) {
        auto kept = std::make_shared<DeferredValue>();
        kept->diagnostics = std::move(deferred.diagnostics);
        bind(Value::Block(ValueKind::Deferred, std::move(kept)));
        return;
    }
    for (support::Diagnostic& diag : deferred.diagnostics) {
        // Real errors came with them: report everything now.
        in.diags.Report(std::move(diag));
        if (in.diags.ShouldStop()) throw EvalFatal{};
    }
    if (failed || !deferred.diagnostics.empty()) {
        // Later uses of the name fail quietly instead of cascading.
        bind(Value::ErrorValue());
        throw EvalError{};
    }
    bind(std::move(v));
}

void Engine::Undef(const grammar::Token& d) {
    grammar::Token name = Take();
    if (name.kind != Tok::Ident) parser.Unexpected(name, "a name after '#undef'");
    if (!in.symbols.Undef(in.symbols.Intern(name.text)))
        in.Warn(name.range, fmt::format("#undef of '{}', which is not defined", name.text));
}

// ------------------------------------------------------------------------------ conditionals

void Engine::If(const grammar::Token& d) {
    bool take = false;
    try {
        take = Interp::Truthy(ParseFloatInParens("#if"));
    } catch (const EvalError&) {
        SkipToEnd(d, 1);
        throw;
    }
    if (take) {
        frames.back().conds.push_back({Cond::Kind::If, 0, 0, 0, 0, d.range});
    } else if (SkipBranch(d, true)) {
        frames.back().conds.push_back({Cond::Kind::If, 0, 0, 0, 0, d.range, skippedToElse});
    }
}

void Engine::Ifdef(const grammar::Token& d) {
    parser.Expect(Tok::LParen, fmt::format("after {}", grammar::DirectiveName(d.dir)));
    grammar::Token name = Take();
    if (name.kind != Tok::Ident)
        parser.Unexpected(name, fmt::format("a name in {}", grammar::DirectiveName(d.dir)));
    bool defined = BoundValue(name) != nullptr || FindConstant(name.text) >= 0;
    std::vector<grammar::ExprPtr> indices;
    while (Peek().kind == Tok::LBracket) {
        Take();
        indices.push_back(parser.ParseValue());
        parser.Expect(Tok::RBracket, "to close the index");
    }
    parser.Expect(Tok::RParen, fmt::format("to close the {} condition", grammar::DirectiveName(d.dir)));
    if (!indices.empty()) defined = in.ElementDefined(name.text, name.range, indices);
    bool take = d.dir == Dir::Ifdef ? defined : !defined;
    if (take) {
        frames.back().conds.push_back({Cond::Kind::If, 0, 0, 0, 0, d.range});
    } else if (SkipBranch(d, true)) {
        frames.back().conds.push_back({Cond::Kind::If, 0, 0, 0, 0, d.range, skippedToElse});
    }
}

void Engine::While(const grammar::Token& d) {
    std::uint32_t start = frames.back().index;
    bool run = false;
    try {
        run = Interp::Truthy(ParseFloatInParens("#while"));
    } catch (const EvalError&) {
        SkipToEnd(d, 1);
        throw;
    }
    if (run)
        PushLoop({Cond::Kind::While, start, 0, 0, 0, d.range});
    else
        SkipToEnd(d, 1);
}

void Engine::For(const grammar::Token& d) {
    parser.Expect(Tok::LParen, "after '#for'");
    grammar::Token name = Take();
    if (name.kind != Tok::Ident) parser.Unexpected(name, "the #for variable");
    if (IsBuiltinName(name.text))
        in.Fail(name.range, fmt::format("cannot use the built-in '{}' as a loop variable", name.text));
    parser.Expect(Tok::Comma, "after the #for variable");
    double start = in.EvalFloat(*parser.ParseValue(), "the #for start");
    parser.Expect(Tok::Comma, "after the #for start");
    double end = in.EvalFloat(*parser.ParseValue(), "the #for end");
    double step = 1.0;
    support::SourceRange stepAt = d.range;
    if (Peek().kind == Tok::Comma) {
        Take();
        grammar::ExprPtr s = parser.ParseValue();
        stepAt = s->range;
        step = in.EvalFloat(*s, "the #for step");
    }
    parser.Expect(Tok::RParen, "to close the #for header");
    if (std::fabs(step) < kEpsilon) {
        SkipToEnd(d, 1);
        in.Fail(stepAt, "the #for step must not be zero");
    }
    SymbolId var = in.symbols.Intern(name.text);
    // POV-Ray makes the loop variable local to the running macro or include file.
    in.symbols.Local(var, Value::Float(start));
    bool run = step > 0 ? start < end + kEpsilon : start > end - kEpsilon;
    if (run)
        PushLoop({Cond::Kind::For, frames.back().index, var, end, step, d.range});
    else
        SkipToEnd(d, 1);
}

void Engine::Switch(const grammar::Token& d) {
    double v = 0;
    try {
        v = ParseFloatInParens("#switch");
    } catch (const EvalError&) {
        SkipToEnd(d, 1);
        throw;
    }
    if (SkipToCase(d, v)) frames.back().conds.push_back({Cond::Kind::Switch, 0, 0, 0, 0, d.range});
}

void Engine::End(const grammar::Token& d) {
    Frame& f = frames.back();
    if (f.conds.empty()) {
        std::string what = d.dir == Dir::End ? "unexpected '#end' without an open #if, #while, #for, #switch or #macro"
                                             : fmt::format("unexpected {} without an open #if or #switch",
                                                           grammar::DirectiveName(d.dir));
        in.Fail(d.range, what);
    }
    Cond& c = f.conds.back();
    switch (d.dir) {
        case Dir::Else:
        case Dir::Elseif:
            if (c.kind == Cond::Kind::If) {
                // The branch that ran ends here.
                bool twice = c.inElse;
                f.conds.pop_back();
                if (twice) {
                    SkipToEnd(d, 1);
                    in.Fail(d.range, fmt::format("{} after the #else of this #if",
                                                 grammar::DirectiveName(d.dir)));
                }
                SkipToEnd(d, 1, d.dir == Dir::Else);
                return;
            }
            if (c.kind == Cond::Kind::Switch && d.dir == Dir::Else) return;  // falls through
            in.Fail(d.range, fmt::format("{} inside a #while or #for", grammar::DirectiveName(d.dir)));
        case Dir::Case:
        case Dir::Range:
            if (c.kind != Cond::Kind::Switch)
                in.Fail(d.range, fmt::format("{} outside #switch", grammar::DirectiveName(d.dir)));
            // A case that runs falls through into the next one until #break, as in POV-Ray.
            if (d.dir == Dir::Case) {
                parser.ParseParenthesised("#case");
            } else {
                parser.Expect(Tok::LParen, "after '#range'");
                parser.ParseValue();
                parser.Expect(Tok::Comma, "between the #range bounds");
                parser.ParseValue();
                parser.Expect(Tok::RParen, "to close the #range bounds");
            }
            return;
        default:
            break;
    }
    switch (c.kind) {
        case Cond::Kind::If:
        case Cond::Kind::Switch:
            f.conds.pop_back();
            return;
        case Cond::Kind::While: {
            in.currentItem = c.at;
            in.CountStep();
            std::uint32_t after = f.index;
            f.index = c.start;
            bool outermost = c.outermost;  // the condition may run macros (frames grow)
            bool again = false;
            try {
                again = Interp::Truthy(ParseFloatInParens("#while"));
            } catch (const EvalError&) {
            }
            if (!again) {
                frames.back().index = after;
                DropConds(frames.back(), frames.back().conds.size() - 1);
            } else if (outermost) {
                in.diags.NextIteration();
            }
            return;
        }
        case Cond::Kind::For: {
            in.currentItem = c.at;
            in.CountStep();
            const Value* cur = in.symbols.Lookup(c.var);
            if (!cur || !cur->Is(ValueKind::Float)) {
                DropConds(f, f.conds.size() - 1);
                return;
            }
            double next = cur->AsFloat() + c.step;
            in.symbols.Local(c.var, Value::Float(next));
            bool again = c.step > 0 ? next < c.end + kEpsilon : next > c.end - kEpsilon;
            if (!again) {
                DropConds(f, f.conds.size() - 1);
                return;
            }
            f.index = c.start;
            if (c.outermost) in.diags.NextIteration();
            return;
        }
    }
}

void Engine::Break(const grammar::Token& d) {
    Frame& f = frames.back();
    for (std::size_t i = f.conds.size(); i-- > 0;) {
        Cond::Kind k = f.conds[i].kind;
        if (k == Cond::Kind::Switch || k == Cond::Kind::While || k == Cond::Kind::For) {
            int levels = static_cast<int>(f.conds.size() - i);
            DropConds(f, i);
            SkipToEnd(d, levels);
            return;
        }
    }
    if (f.kind == FrameKind::Macro) {
        // POV-Ray: #break in a macro outside any loop leaves the macro.
        DropConds(f, 0);
        f.index = f.end;
        return;
    }
    in.Fail(d.range, "#break outside #switch, #while or #for");
}

// ------------------------------------------------------------------------------ #macro

void Engine::DefineMacro(const grammar::Token& d) {
    grammar::Token name = Take();
    if (name.kind != Tok::Ident) parser.Unexpected(name, "a name after '#macro'");
    std::optional<support::Diagnostic> misuse;  // reported once the body has been skipped
    if (IsBuiltinName(name.text))
        misuse = support::Diagnostic{support::Severity::Error, name.range,
                                     fmt::format("cannot redefine the built-in '{}'", name.text), {}};
    auto def = std::make_shared<MacroDef>();
    def->name = std::string(name.text);
    def->nameRange = name.range;
    parser.Expect(Tok::LParen, "after the macro name");
    while (Peek().kind != Tok::RParen) {
        grammar::Token p = Take();
        grammar::MacroParam param;
        if (p.kind == Tok::Ident && p.text == "optional" && Peek().kind == Tok::Ident) {
            param.optional = true;
            p = Take();
        }
        if (p.kind != Tok::Ident) parser.Unexpected(p, "a macro parameter");
        if (IsBuiltinName(p.text) && !misuse)
            misuse = support::Diagnostic{
                support::Severity::Error, p.range,
                fmt::format("the built-in '{}' cannot be a macro parameter", p.text), {}};
        param.name = std::string(p.text);
        param.range = p.range;
        def->params.push_back(std::move(param));
        // POV-Ray accepts a missing comma between parameters and a trailing one (shapes3.inc).
        if (Peek().kind == Tok::Comma) Take();
    }
    parser.Expect(Tok::RParen, "to close the parameter list");
    Frame& f = frames.back();
    def->file = f.file;
    def->begin = f.index;
    SkipToEnd(d, 1);
    def->end = frames.back().index - 1;  // the #end
    if (misuse) in.Fail(std::move(*misuse));
    SymbolId id = in.symbols.Intern(def->name);
    in.symbols.Declare(id, Value::Block(ValueKind::Macro, std::move(def)));
}

// ------------------------------------------------------------------------------ others

void Engine::Message(const grammar::Token& d) {
    Value v;
    {
        ArgScope args(*this);
        grammar::ExprPtr e = parser.ParseValue();
        v = in.Eval(*e);
        if (v.Is(ValueKind::Error)) throw EvalError{};
        if (!v.Is(ValueKind::String))
            in.Fail(e->range, fmt::format("#{} needs a string, not {}", d.text, Describe(v)));
    }
    Rewind();
    std::string text = v.AsString();
    if (d.dir == Dir::Debug) {
        // POV-Ray stops at the first error, so nothing it would print comes after one.
        if (in.options.debugOut && in.diags.ErrorCount() == 0) *in.options.debugOut << text;
        return;
    }
    while (!text.empty() && text.back() == '\n') text.pop_back();
    support::Diagnostic diag{
        d.dir == Dir::Warning ? support::Severity::Warning : support::Severity::Error, d.range,
        text, {}};
    in.AddMacroNotes(diag);
    in.diags.Report(std::move(diag));
    // POV-Ray stops at #error.
    if (d.dir == Dir::Error) throw EvalFatal{};
}

void Engine::Version(const grammar::Token& d) {
    double v;
    {
        ArgScope args(*this);
        v = in.EvalFloat(*parser.ParseValue(), "#version");
        TakeSemicolon();
    }
    Rewind();
    in.version = v;
    if (in.includeStack.size() <= 1 && in.macroStack.empty()) {
        in.scene.version = v;
        in.scene.versionSet = true;
    }
}

void Engine::Default(const grammar::Token& d) {
    parser.Expect(Tok::LBrace, "after '#default'");
    Stream s(in, Tok::RBrace, d.range);
    RunDefault(in, s);
}

void Engine::Include(const grammar::Token& d) {
    Value v;
    support::SourceRange at;
    {
        ArgScope args(*this);
        grammar::ExprPtr e = parser.ParseValue();
        at = e->range;
        v = in.Eval(*e);
    }
    Rewind();
    if (v.Is(ValueKind::Error)) throw EvalError{};
    if (!v.Is(ValueKind::String))
        in.Fail(at, fmt::format("#include needs a file name string, not {}", Describe(v)));
    const std::string& name = v.AsString();
    if (in.includeStack.size() > static_cast<std::size_t>(in.options.budget.includeDepth))
        in.Fail(d.range,
                fmt::format("#include nested more than {} files deep", in.options.budget.includeDepth));

    // Search: the including file's folder, the current folder, the -L folders, snell's stdlib.
    std::string found;
    auto consider = [&](const fs::path& candidate) {
        if (!found.empty()) return;
        std::error_code ec;
        if (fs::is_regular_file(candidate, ec)) found = candidate.string();
    };
    fs::path asked(name);
    if (asked.is_absolute()) {
        consider(asked);
    } else {
        fs::path dir = fs::path(in.sources.Path(d.range.file)).parent_path();
        consider(dir / asked);
        // POV-Ray searches the current folder first: strings.inc's Parse_String writes a file
        // there and includes it.
        consider(asked);
        for (const std::string& lib : in.options.libraryPaths) consider(fs::path(lib) / asked);
        if (!in.options.stdlibPath.empty()) consider(fs::path(in.options.stdlibPath) / asked);
    }
    if (found.empty()) {
        support::Diagnostic diag{support::Severity::Error, at,
                                 fmt::format("cannot find include file '{}'", name), {}};
        if (!asked.is_absolute()) {
            // Name the places in words: absolute paths would differ from machine to machine.
            std::string where = "the including file's folder, the current folder";
            if (!in.options.libraryPaths.empty()) where += ", the -L folders";
            if (!in.options.stdlibPath.empty()) where += " and snell's stdlib";
            diag.Note({}, fmt::format("searched {}", where));
        }
        in.Fail(std::move(diag));
    }
    std::error_code ec;
    std::string canonical = fs::weakly_canonical(found, ec).string();
    if (ec) canonical = found;
    for (const std::string& open : in.includeStack) {
        if (open == canonical)
            in.Fail(at, fmt::format("#include cycle: '{}' is already being included", name));
    }
    // Lex each file once; a file included again (with an #ifndef guard, typically) replays its
    // tokens. Its diagnostics then show the first inclusion's "included from" chain.
    Interp::IncludedFile& entry = in.includeCache[canonical];
    if (!entry.tokens) {
        std::string error;
        entry.id = in.sources.Load(found, d.range, &error);
        if (!entry.id) in.Fail(at, fmt::format("cannot read include file '{}': {}", name, error));
        entry.tokens = grammar::LexFile(in.sources, entry.id, in.diags);
        if (in.diags.ShouldStop()) throw EvalFatal{};
    }
    if (!entry.tokens->ok) throw EvalError{};  // its lexical errors are reported already
    in.symbols.PushScope();
    in.includeStack.push_back(canonical);
    PushFile(entry.tokens, FrameKind::Include);
}

}  // namespace snell::interp
