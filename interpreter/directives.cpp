// The item stream: frames, directives, macro expansion and #include.
#include "grammar/parser.h"
#include "interpreter/builder.h"
#include "interpreter/builtins.h"
#include "interpreter/evaluator.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <ostream>

namespace snell::interp {

namespace {
constexpr double kEpsilon = 1e-10;  // POV-Ray's parser EPSILON (loop ends, #case matches)
namespace fs = std::filesystem;
}  // namespace

// ------------------------------------------------------------------------------ Stream

namespace {

bool IsTextureBlock(const grammar::Item& item) {
    return item.kind == grammar::Item::Kind::Expr && item.expr &&
           item.expr->kind == grammar::Expr::Kind::Block && item.expr->text == "texture";
}

}  // namespace

/// `#declare T = texture { ... } texture { ... }` is a layered texture in POV-Ray; the
/// grammar ends the declaration after the first block, so the later layers arrive as items of
/// their own. Returns the declaration when items[index] is such a layer.
const grammar::Item* LayerOfDeclaredTexture(const grammar::Body& items, std::size_t index) {
    if (!IsTextureBlock(items[index])) return nullptr;
    for (std::size_t i = index; i-- > 0;) {
        const grammar::Item& prev = items[i];
        if (IsTextureBlock(prev)) continue;
        if (prev.kind == grammar::Item::Kind::Declare && prev.exprs.empty() && prev.expr &&
            prev.expr->kind == grammar::Expr::Kind::Block && prev.expr->text == "texture")
            return &prev;
        return nullptr;
    }
    return nullptr;
}

Stream::Stream(Interp& in) : in(in), base(in.frames.size()) {}

Stream::Stream(Interp& in, const grammar::Body& body) : Stream(in) { in.PushBody(body); }

Stream::~Stream() {
    while (in.frames.size() > base) in.PopFrame();
}

const Token& Stream::Peek() {
    if (!hasPeeked) {
        Advance(peeked);
        hasPeeked = true;
    }
    return peeked;
}

Token Stream::Take() {
    if (hasPeeked) {
        hasPeeked = false;
        return std::move(peeked);
    }
    Token t;
    Advance(t);
    return t;
}

bool Stream::Advance(Token& out) {
    while (in.frames.size() > base) {
        Frame& f = in.frames.back();
        if (f.index >= f.body->size()) {
            in.FinishFrame();
            continue;
        }
        const grammar::Item& item = (*f.body)[f.index++];
        in.currentItem = item.range;
        try {
            in.CountStep();
            if (item.kind == grammar::Item::Kind::Keyword) {
                out.kind = Token::Kind::Keyword;
                out.name = item.name;
                out.range = item.range;
                out.source = nullptr;
                return true;
            }
            if (item.kind == grammar::Item::Kind::Expr) {
                if (const grammar::Item* declared = LayerOfDeclaredTexture(*f.body, f.index - 1)) {
                    in.Warn(item.expr->nameRange.IsValid() ? item.expr->nameRange : item.range,
                            fmt::format("layered textures are not supported: only the first "
                                        "layer of '{}' is used",
                                        declared->name));
                    continue;
                }
                try {
                    if (in.ExpandItem(*item.expr, out, consumer)) return true;
                } catch (const EvalError&) {
                    // Reported already. A placeholder stands in for the value, so the
                    // consumer fails quietly instead of reporting a missing argument.
                    out = Token{};
                    out.kind = Token::Kind::Value;
                    out.value = Value::ErrorValue();
                    out.range = item.range;
                    return true;
                }
                continue;
            }
            in.ExecuteDirective(item, *this);
        } catch (const EvalError&) {
            // Reported already: the directive is skipped and the stream goes on.
        }
    }
    out = Token{};
    out.range = endRange;
    return false;
}

// ------------------------------------------------------------------------------ frames

void Interp::PushBody(const grammar::Body& body) {
    Frame f;
    f.kind = Frame::Kind::Body;
    f.body = &body;
    frames.push_back(f);
}

void Interp::PopFrame() {
    Frame::Kind kind = frames.back().kind;
    frames.pop_back();
    if (kind == Frame::Kind::Macro) {
        symbols.PopScope();
        macroStack.pop_back();
    } else if (kind == Frame::Kind::Include) {
        symbols.PopScope();
        includeStack.pop_back();
    }
}

void Interp::FinishFrame() {
    std::size_t fi = frames.size() - 1;
    // Every loop round costs a step, so even `#for (I, 0, 1e18) #end` meets the budget.
    if (frames[fi].kind == Frame::Kind::For || frames[fi].kind == Frame::Kind::While) CountStep();
    switch (frames[fi].kind) {
        case Frame::Kind::While: {
            bool again = false;
            try {
                again = Truthy(EvalFloat(*frames[fi].item->expr, "the #while condition"));
            } catch (const EvalError&) {
            }
            if (again)
                frames[fi].index = 0;
            else
                PopFrame();
            return;
        }
        case Frame::Kind::For: {
            Frame& f = frames[fi];
            const Value* cur = symbols.Lookup(f.var);
            if (!cur || !cur->Is(ValueKind::Float)) {
                PopFrame();
                return;
            }
            double next = cur->AsFloat() + f.step;
            symbols.Local(f.var, Value::Float(next));
            bool again = f.step > 0 ? next < f.end + kEpsilon : next > f.end - kEpsilon;
            if (again)
                f.index = 0;
            else
                PopFrame();
            return;
        }
        case Frame::Kind::Switch: {
            // Fall through into the next branch and finally the #else, as POV-Ray (and C)
            // do, until #break.
            Frame& f = frames[fi];
            const grammar::Item& sw = *f.item;
            if (++f.branch < sw.branches.size()) {
                f.body = &sw.branches[f.branch].body;
                f.index = 0;
            } else if (f.branch == sw.branches.size() && sw.hasElse) {
                f.body = &sw.elseBody;
                f.index = 0;
            } else {
                PopFrame();
            }
            return;
        }
        default:
            PopFrame();
            return;
    }
}

void Interp::PushMacro(const grammar::Expr& call, const MacroDef& macro) {
    const grammar::Item& m = *macro.item;
    support::SourceRange callAt = call.range;
    if (call.args.size() != m.params.size()) {
        support::Diagnostic d{
            support::Severity::Error,
            callAt,
            fmt::format("macro '{}' takes {} argument{}, not {}", m.name, m.params.size(),
                        m.params.size() == 1 ? "" : "s", call.args.size()),
            {}};
        d.Note(m.nameRange.IsValid() ? m.nameRange : m.range,
               fmt::format("macro '{}' is defined here", m.name));
        Fail(std::move(d));
    }
    if (macroStack.size() >= static_cast<std::size_t>(options.budget.macroDepth)) {
        currentItem = callAt;
        BudgetExceeded(
            fmt::format("macro calls nested more than {} deep (raise with "
                        "--max-depth)",
                        options.budget.macroDepth));
    }
    // Arguments are evaluated once, in the caller's scope, before the macro's scope opens.
    constexpr std::size_t kInline = 8;
    std::array<Value, kInline> inlineArgs;
    std::array<SymbolId, kInline> inlineOrigins{};
    std::array<bool, kInline> inlineHasOrigin{};
    std::vector<Value> moreArgs;
    std::vector<SymbolId> moreOrigins;
    std::vector<char> moreHasOrigin;
    std::size_t n = call.args.size();
    if (n > kInline) {
        moreArgs.resize(n);
        moreOrigins.resize(n);
        moreHasOrigin.resize(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const grammar::Expr& a = *call.args[i];
        Value v = Eval(a);
        if (v.Is(ValueKind::Error)) throw EvalError{};
        bool hasOrigin = false;
        SymbolId origin = 0;
        if (a.kind == grammar::Expr::Kind::Ident) {
            // POV-Ray passes identifiers by reference; remember whose value this is.
            if (std::optional<SymbolId> id = UserSymbol(a)) {
                origin = *id;
                hasOrigin = true;
            }
        }
        if (n > kInline) {
            moreArgs[i] = std::move(v);
            moreOrigins[i] = origin;
            moreHasOrigin[i] = hasOrigin;
        } else {
            inlineArgs[i] = std::move(v);
            inlineOrigins[i] = origin;
            inlineHasOrigin[i] = hasOrigin;
        }
    }
    symbols.PushScope();
    for (std::size_t i = 0; i < n; ++i) {
        const grammar::MacroParam& p = m.params[i];
        SymbolId id = SymbolOf(&p, p.name);
        if (n > kInline)
            symbols.BindParameter(id, std::move(moreArgs[i]),
                                  moreHasOrigin[i] ? &moreOrigins[i] : nullptr);
        else
            symbols.BindParameter(id, std::move(inlineArgs[i]),
                                  inlineHasOrigin[i] ? &inlineOrigins[i] : nullptr);
    }
    macroStack.push_back({&m, callAt});
    Frame f;
    f.kind = Frame::Kind::Macro;
    f.body = &m.body;
    frames.push_back(f);
}

bool Interp::ExpandItem(const grammar::Expr& e, Token& out, const BlockState* consumer) {
    using K = grammar::Expr::Kind;
    if (e.kind == K::Call) {
        if (std::optional<SymbolId> id = UserSymbol(e)) {
            const Value* v = symbols.Lookup(*id);
            if (v && v->Is(ValueKind::Macro)) {
                MacroDef macro = v->Payload<MacroDef>();
                PushMacro(e, macro);
                return false;
            }
        }
    }
    if (e.kind == K::Entry) {
        // `[ ... ]` of a map: the consumer (a map builder) reads the entry's own body.
        out.kind = Token::Kind::Value;
        out.value = Value();
        out.range = e.range;
        out.source = &e;
        return true;
    }
    std::optional<SymbolId> word;
    if (e.kind == K::Ident && (word = UserSymbol(e)) && !symbols.IsDefined(*word)) {
        // A word nobody declared where keywords go: let the consumer decide (a keyword it
        // knows by name, a misspelt keyword, an undeclared identifier).
        out.kind = Token::Kind::Word;
        out.name = e.text;
        out.range = e.range;
        out.source = &e;
        return true;
    }
    Value v = e.kind == K::Block ? BuildBlock(e, consumer) : Eval(e);
    if (v.Is(ValueKind::None)) return false;
    out.kind = Token::Kind::Value;
    out.value = std::move(v);
    out.range = e.range;
    out.source = &e;
    return true;
}

// ------------------------------------------------------------------------------ directives

namespace {

bool IsBuiltinName(std::string_view name) {
    return FindConstant(name) >= 0 || FindFunction(name) >= 0;
}

}  // namespace

void Interp::ExecuteDirective(const grammar::Item& item, Stream& s) {
    using I = grammar::Item::Kind;
    switch (item.kind) {
        case I::Keyword:
        case I::Expr:
            return;  // handled by the stream

        case I::Declare: {
            support::SourceRange nameAt = item.nameRange.IsValid() ? item.nameRange : item.range;
            if (IsBuiltinName(item.name))
                Fail(nameAt, fmt::format("cannot redefine the built-in '{}'", item.name));
            SymbolId id = SymbolOf(&item, item.name);
            if (!item.exprs.empty()) {
                // #declare A[i] = value
                Value element = Eval(*item.expr);
                if (element.Is(ValueKind::Error)) throw EvalError{};
                AssignElement(item, std::move(element));
                return;
            }
            if (!item.expr) Fail(item.range, "#declare needs a value");
            // Unsupported features inside the value are kept for the name's first use.
            Deferral deferred;
            Deferral* outer = deferral;
            deferral = &deferred;
            Value v;
            bool failed = false;
            try {
                v = Eval(*item.expr);
            } catch (const EvalError&) {
                failed = true;
            } catch (...) {
                deferral = outer;
                throw;
            }
            deferral = outer;
            auto bind = [&](Value value) {
                if (item.isLocal)
                    symbols.Local(id, std::move(value));
                else
                    symbols.Declare(id, std::move(value));
            };
            if (!deferred.diagnostics.empty() && !deferred.otherErrors) {
                auto kept = std::make_shared<DeferredValue>();
                kept->diagnostics = std::move(deferred.diagnostics);
                bind(Value::Block(ValueKind::Deferred, std::move(kept)));
                return;
            }
            for (support::Diagnostic& d : deferred.diagnostics) {
                // Real errors came with them: report everything now.
                diags.Report(std::move(d));
                if (diags.ShouldStop()) throw EvalFatal{};
            }
            if (failed || !deferred.diagnostics.empty()) {
                // Later uses of the name fail quietly instead of cascading.
                bind(Value::ErrorValue());
                throw EvalError{};
            }
            // A declared block POV-Ray has and snell ignores (media, fog...) has no value.
            bind(std::move(v));
            return;
        }

        case I::Undef: {
            if (!symbols.Undef(SymbolOf(&item, item.name)))
                Warn(item.nameRange.IsValid() ? item.nameRange : item.range,
                     fmt::format("#undef of '{}', which is not defined", item.name));
            return;
        }

        case I::If: {
            for (const grammar::Branch& b : item.branches) {
                if (b.kind == grammar::Branch::Kind::Else ||
                    Truthy(EvalFloat(*b.exprs.at(0), "the #if condition"))) {
                    PushBody(b.body);
                    return;
                }
            }
            if (item.hasElse) PushBody(item.elseBody);
            return;
        }

        case I::Ifdef:
        case I::Ifndef: {
            bool defined = item.exprs.empty() ? FindConstant(item.name) >= 0 ||
                                                    symbols.IsDefined(SymbolOf(&item, item.name))
                                              : ElementDefined(item);
            bool take = item.kind == I::Ifdef ? defined : !defined;
            if (take)
                PushBody(item.body);
            else if (item.hasElse)
                PushBody(item.elseBody);
            return;
        }

        case I::While: {
            if (Truthy(EvalFloat(*item.expr, "the #while condition"))) {
                Frame f;
                f.kind = Frame::Kind::While;
                f.body = &item.body;
                f.item = &item;
                frames.push_back(f);
            }
            return;
        }

        case I::For: {
            support::SourceRange nameAt = item.nameRange.IsValid() ? item.nameRange : item.range;
            if (IsBuiltinName(item.name))
                Fail(nameAt,
                     fmt::format("cannot use the built-in '{}' as a loop variable", item.name));
            if (item.exprs.size() < 2) Fail(item.range, "#for needs a start and an end");
            double start = EvalFloat(*item.exprs[0], "the #for start");
            double end = EvalFloat(*item.exprs[1], "the #for end");
            double step = item.exprs.size() > 2 ? EvalFloat(*item.exprs[2], "the #for step") : 1.0;
            if (std::fabs(step) < kEpsilon)
                Fail(item.exprs.size() > 2 ? item.exprs[2]->range : item.range,
                     "the #for step must not be zero");
            SymbolId var = SymbolOf(&item, item.name);
            // POV-Ray makes the loop variable local to the running macro or include file.
            symbols.Local(var, Value::Float(start));
            bool run = step > 0 ? start < end + kEpsilon : start > end - kEpsilon;
            if (run) {
                Frame f;
                f.kind = Frame::Kind::For;
                f.body = &item.body;
                f.item = &item;
                f.var = var;
                f.end = end;
                f.step = step;
                frames.push_back(f);
            }
            return;
        }

        case I::Switch: {
            double v = EvalFloat(*item.expr, "the #switch value");
            for (std::size_t i = 0; i < item.branches.size(); ++i) {
                const grammar::Branch& b = item.branches[i];
                bool match = false;
                switch (b.kind) {
                    case grammar::Branch::Kind::Case:
                        match =
                            std::fabs(v - EvalFloat(*b.exprs.at(0), "the #case value")) < kEpsilon;
                        break;
                    case grammar::Branch::Kind::Range:
                        match = v >= EvalFloat(*b.exprs.at(0), "the #range start") &&
                                v <= EvalFloat(*b.exprs.at(1), "the #range end");
                        break;
                    case grammar::Branch::Kind::Else:
                        match = true;
                        break;
                    case grammar::Branch::Kind::If:
                        break;
                }
                if (match) {
                    Frame f;
                    f.kind = Frame::Kind::Switch;
                    f.body = &b.body;
                    f.item = &item;
                    f.branch = static_cast<std::uint32_t>(i);
                    frames.push_back(f);
                    return;
                }
            }
            if (item.hasElse) {
                Frame f;
                f.kind = Frame::Kind::Switch;
                f.body = &item.elseBody;
                f.item = &item;
                f.branch = static_cast<std::uint32_t>(item.branches.size());
                frames.push_back(f);
            }
            return;
        }

        case I::Break: {
            for (std::size_t i = frames.size(); i-- > s.Base();) {
                Frame::Kind k = frames[i].kind;
                if (k == Frame::Kind::Switch || k == Frame::Kind::While || k == Frame::Kind::For) {
                    while (frames.size() > i) PopFrame();
                    return;
                }
                if (k == Frame::Kind::Macro || k == Frame::Kind::Include) break;
            }
            Fail(item.range, "#break outside #switch, #while or #for");
        }

        case I::Macro: {
            support::SourceRange nameAt = item.nameRange.IsValid() ? item.nameRange : item.range;
            if (IsBuiltinName(item.name))
                Fail(nameAt, fmt::format("cannot redefine the built-in '{}'", item.name));
            for (const grammar::MacroParam& p : item.params)
                if (IsBuiltinName(p.name))
                    Fail(p.range,
                         fmt::format("the built-in '{}' cannot be a macro parameter", p.name));
            auto def = std::make_shared<MacroDef>(MacroDef{&item});
            symbols.Declare(SymbolOf(&item, item.name),
                            Value::Block(ValueKind::Macro, std::move(def)));
            return;
        }

        case I::Include:
            Include(item);
            return;

        case I::Default:
            RunDefault(*this, item);
            return;

        case I::Version: {
            double v = EvalFloat(*item.expr, "#version");
            version = v;
            if (includeStack.size() <= 1 && macroStack.empty()) {
                scene.version = v;
                scene.versionSet = true;
            }
            return;
        }

        case I::Debug:
        case I::Warning:
        case I::Error: {
            Value v = Eval(*item.expr);
            if (v.Is(ValueKind::Error)) throw EvalError{};
            if (!v.Is(ValueKind::String))
                Fail(item.expr->range, fmt::format("#{} needs a string, not {}",
                                                   item.kind == I::Debug     ? "debug"
                                                   : item.kind == I::Warning ? "warning"
                                                                             : "error",
                                                   Describe(v)));
            std::string text = v.AsString();
            if (item.kind == I::Debug) {
                if (options.debugOut) *options.debugOut << text;
                return;
            }
            while (!text.empty() && text.back() == '\n') text.pop_back();
            support::Diagnostic d{
                item.kind == I::Warning ? support::Severity::Warning : support::Severity::Error,
                item.range,
                text,
                {}};
            AddMacroNotes(d);
            diags.Report(std::move(d));
            // POV-Ray stops at #error.
            if (item.kind == I::Error) throw EvalFatal{};
            return;
        }
    }
}

// ------------------------------------------------------------------------------ #include

void Interp::Include(const grammar::Item& item) {
    Value v = Eval(*item.expr);
    if (v.Is(ValueKind::Error)) throw EvalError{};
    if (!v.Is(ValueKind::String))
        Fail(item.expr->range,
             fmt::format("#include needs a file name string, not {}", Describe(v)));
    const std::string& name = v.AsString();
    if (includeStack.size() > static_cast<std::size_t>(options.budget.includeDepth))
        Fail(item.range,
             fmt::format("#include nested more than {} files deep", options.budget.includeDepth));

    // Search: the including file's folder, then -L folders, then snell's stdlib.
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
        fs::path dir = fs::path(sources.Path(item.range.file)).parent_path();
        consider(dir / asked);
        for (const std::string& lib : options.libraryPaths) consider(fs::path(lib) / asked);
        if (!options.stdlibPath.empty()) consider(fs::path(options.stdlibPath) / asked);
    }
    if (found.empty()) {
        support::Diagnostic d{support::Severity::Error,
                              item.expr->range,
                              fmt::format("cannot find include file '{}'", name),
                              {}};
        if (!asked.is_absolute()) {
            // Name the places in words: absolute paths would differ from machine to machine.
            std::string where = "the including file's folder";
            if (!options.libraryPaths.empty()) where += ", the -L folders";
            if (!options.stdlibPath.empty()) where += " and snell's stdlib";
            d.Note({}, fmt::format("searched {}", where));
        }
        Fail(std::move(d));
    }
    std::error_code ec;
    std::string canonical = fs::weakly_canonical(found, ec).string();
    if (ec) canonical = found;
    for (const std::string& open : includeStack) {
        if (open == canonical) {
            support::Diagnostic d{
                support::Severity::Error,
                item.expr->range,
                fmt::format("#include cycle: '{}' is already being included", name),
                {}};
            Fail(std::move(d));
        }
    }

    // Parse each file once; a file included again (with an #ifndef guard, typically) reuses
    // the tree. Its diagnostics then show the first inclusion's "included from" chain.
    IncludedFile& entry = includeCache[canonical];
    if (!entry.ast) {
        std::string error;
        entry.id = sources.Load(found, item.range, &error);
        if (!entry.id)
            Fail(item.expr->range, fmt::format("cannot read include file '{}': {}", name, error));
        std::size_t before = diags.ErrorCount();
        entry.ast = grammar::Parse(sources, entry.id, diags);
        entry.ok = diags.ErrorCount() == before;
        if (diags.ShouldStop()) throw EvalFatal{};
    }
    if (!entry.ok) throw EvalError{};  // its syntax errors are reported already

    symbols.PushScope();
    includeStack.push_back(canonical);
    Frame f;
    f.kind = Frame::Kind::Include;
    f.body = &entry.ast->items;
    frames.push_back(f);
}

}  // namespace snell::interp
