// The directive engine's token stream: frames, look-ahead, identifier binding, skipping and
// macro calls. The directives themselves are in directives.cpp.
#include "interpreter/engine.h"

#include "interpreter/builder.h"
#include "interpreter/builtins.h"
#include "interpreter/evaluator.h"

#include <fmt/format.h>

#include <array>

namespace snell::interp {

using grammar::Dir;
using grammar::Tok;

Engine::Engine(Interp& in) : parser(*this, in.diags), in(in) {
    parser.SetPovStrict(in.options.povStrict);
    synthetic.kind = Tok::Semi;
    frames.reserve(64);
}

Engine::~Engine() = default;

grammar::ExprPtr Engine::ValueExpr(Value v, std::string name, support::SourceRange range) {
    auto e = std::make_unique<grammar::Expr>();
    e->kind = grammar::Expr::Kind::Ident;
    e->text = std::move(name);
    e->range = range;
    e->bound = std::make_shared<const Value>(std::move(v));
    return e;
}

void Engine::PushFile(std::shared_ptr<const grammar::TokenFile> file, FrameKind kind) {
    Frame f;
    f.kind = kind;
    f.end = static_cast<std::uint32_t>(file->tokens.size() - 1);  // the End token
    f.ids = IdsOf(*file);
    f.file = std::move(file);
    frames.push_back(std::move(f));
}

SymbolId* Engine::IdsOf(const grammar::TokenFile& file) {
    std::vector<SymbolId>& ids = idCaches[file.file];
    if (ids.size() != file.tokens.size()) ids.assign(file.tokens.size(), kNoId);
    return ids.data();
}

void Engine::Bind(grammar::Token& t, SymbolId& slot) {
    if (t.kind != Tok::Ident) return;
    if (slot == kNoId) slot = in.symbols.Intern(t.text);
    SymbolId id = slot;
    const Value* v = in.symbols.Lookup(id);
    if (!v) return;
    in.CheckDeprecated(id, t.range);
    t.bound = std::make_shared<const Value>(*v);
}

const grammar::Token& Engine::Peek() {
    if (!pushed.empty()) return pushed.back();
    if (!hasCurrent) Fill(false);
    return current;
}

const grammar::Token& Engine::PeekOperator() {
    if (!pushed.empty()) return pushed.back();
    if (hasCurrent) return current;
    if (directiveArgs > 0 && parser.Nesting() == 0 && frames.size() <= argFrameDepth) {
        if (!Fill(true)) {
            synthetic.range = frames.back().file->tokens[frames.back().index].range;
            synthetic.range.end = synthetic.range.begin;
            return synthetic;
        }
        return current;
    }
    Fill(false);
    return current;
}

grammar::Token Engine::Take() {
    if (!pushed.empty()) {
        grammar::Token t = std::move(pushed.back());
        pushed.pop_back();
        return t;
    }
    if (!hasCurrent) Fill(false);
    hasCurrent = false;
    return std::move(current);
}

void Engine::Unget(grammar::Token t) { pushed.push_back(std::move(t)); }

void Engine::Rewind() {
    if (!hasCurrent || !pushed.empty()) return;
    if (currentFrame + 1 != frames.size()) return;
    if (frames.back().index != currentIndex + 1) return;
    frames.back().index = currentIndex;
    hasCurrent = false;
    current = grammar::Token{};
}

void Engine::LeaveFrame() {
    Frame& f = frames.back();
    if (!f.conds.empty()) {
        const Cond& c = f.conds.back();
        std::string where = f.kind == FrameKind::Macro ? "the body of macro '" + f.macro->name + "'"
                                                       : "the file";
        in.Error(c.at, fmt::format("this directive is not closed by an #end in {}", where));
    }
    FrameKind kind = f.kind;
    DropConds(f, 0);
    frames.pop_back();
    if (kind == FrameKind::Macro) {
        in.symbols.PopScope();
        in.macroStack.pop_back();
    } else if (kind == FrameKind::Include) {
        in.symbols.PopScope();
        in.includeStack.pop_back();
    }
}

void Engine::PushLoop(Cond c) {
    c.outermost = loopsOpen++ == 0;
    in.diags.BeginFold();
    frames.back().conds.push_back(c);
}

void Engine::DropConds(Frame& f, std::size_t keep) {
    while (f.conds.size() > keep) {
        Cond::Kind k = f.conds.back().kind;
        f.conds.pop_back();
        if (k == Cond::Kind::While || k == Cond::Kind::For) {
            --loopsOpen;
            in.diags.EndFold();
        }
    }
}

bool Engine::Fill(bool stopAtDirective) {
    while (!hasCurrent) {
        if (frames.empty()) {
            current = endToken;
            hasCurrent = true;
            return true;
        }
        Frame& f = frames.back();
        if (f.index >= f.end) {
            if (stopAtDirective) return false;
            if (f.kind == FrameKind::Main && frames.size() == 1) {
                if (!f.conds.empty()) {
                    Cond c = f.conds.back();
                    DropConds(f, 0);
                    in.Error(c.at, "this directive is not closed by an #end in the file");
                }
                current = f.file->tokens[f.end];
                endToken = current;
                hasCurrent = true;
                currentFrame = static_cast<std::size_t>(-1);  // nothing to rewind
                return true;
            }
            LeaveFrame();
            continue;
        }
        const grammar::Token& raw = f.file->tokens[f.index];
        if (raw.kind == Tok::Directive) {
            if (stopAtDirective) return false;
            ++f.index;
            grammar::Token d = raw;
            in.currentItem = d.range;
            try {
                if (d.dir != Dir::End) in.CountStep();  // #end counts its loop rounds itself
                RunDirective(d);
            } catch (const EvalError&) {
                // Reported already: the directive is skipped and the stream goes on.
            } catch (const grammar::ParseError&) {
                // Reported already: skip the rest of the broken directive, to its ';' or the
                // next directive, so its pieces do not come out as items.
                if (in.diags.ShouldStop()) throw EvalFatal{};
                SkipRestOfDirective();
            }
            continue;
        }
        currentFrame = frames.size() - 1;
        currentIndex = f.index;
        ++f.index;
        current = raw;
        Bind(current, f.ids[currentIndex]);
        hasCurrent = true;
    }
    return true;
}

// ------------------------------------------------------------------------------ skipping

bool Engine::TakeSemicolon() {
    const grammar::Token& t = PeekOperator();
    if (t.kind != Tok::Semi || &t == &synthetic) return false;
    Take();
    return true;
}

void Engine::StrictSemicolon(bool took, const Value& v, const grammar::Token& name) {
    if (took || !in.options.povStrict) return;
    if (!v.Is(ValueKind::Float) && !v.Is(ValueKind::Vector) && !v.Is(ValueKind::Colour)) return;
    in.Warn(name.range, fmt::format("no ';' after the value of '{}': POV-Ray 3.7 requires it "
                                    "after a float, vector or colour (--pov-strict)",
                                    name.text));
}

void Engine::SkipRestOfDirective() {
    hasCurrent = false;
    pushed.clear();
    Frame& top = frames.back();
    while (top.index < top.end) {
        const grammar::Token& t = top.file->tokens[top.index];
        if (t.kind == Tok::Directive) break;
        ++top.index;
        if (t.kind == Tok::Semi) break;
    }
}

namespace {
bool Opens(const grammar::Token& t) { return t.kind == Tok::Directive && grammar::OpensDirectiveBlock(t.dir); }
}  // namespace

const grammar::Token* Engine::NextDirectiveAtLevel(int& depth) {
    for (;;) {
        Frame& f = frames.back();
        if (f.index >= f.end) return nullptr;
        const grammar::Token& t = f.file->tokens[f.index++];
        if (t.kind != Tok::Directive) continue;
        if (Opens(t)) {
            ++depth;
        } else if (t.dir == Dir::End && depth > 0) {
            --depth;
        } else if (depth == 0) {
            return &t;
        }
    }
}

bool Engine::SkipBranch(const grammar::Token& opener, bool toElse) {
    skippedToElse = false;
    int depth = 0;
    while (const grammar::Token* t = NextDirectiveAtLevel(depth)) {
        if (t->dir == Dir::End) return false;
        if (!toElse) continue;
        if (t->dir == Dir::Else) {
            skippedToElse = true;
            return true;
        }
        if (t->dir == Dir::Elseif) {
            bool take = false;
            try {
                take = Interp::Truthy(ParseFloatInParens("#elseif"));
            } catch (const EvalError&) {
            }
            if (take) return true;
        }
    }
    in.Fail(opener.range, fmt::format("{} is not closed by an #end", grammar::DirectiveName(opener.dir)));
}

void Engine::SkipToEnd(const grammar::Token& opener, int levels, bool afterElse) {
    // The innermost of the `levels` open directives is the first to close.
    int depth = levels - 1;
    while (const grammar::Token* t = NextDirectiveAtLevel(depth)) {
        if (t->dir == Dir::End) return;
        if (afterElse && levels == 1 && (t->dir == Dir::Else || t->dir == Dir::Elseif))
            in.Error(t->range,
                     fmt::format("{} after the #else of this #if", grammar::DirectiveName(t->dir)));
    }
    in.Fail(opener.range, fmt::format("{} is not closed by an #end", grammar::DirectiveName(opener.dir)));
}

bool Engine::SkipToCase(const grammar::Token& opener, double value) {
    int depth = 0;
    while (const grammar::Token* t = NextDirectiveAtLevel(depth)) {
        if (t->dir == Dir::End) return false;
        if (t->dir == Dir::Else) return true;
        if (t->dir == Dir::Case) {
            if (std::fabs(value - ParseFloatInParens("#case")) < 1e-10) return true;
        } else if (t->dir == Dir::Range) {
            parser.Expect(Tok::LParen, "after '#range'");
            double lo = in.EvalFloat(*parser.ParseValue(), "the #range start");
            parser.Expect(Tok::Comma, "between the #range bounds");
            double hi = in.EvalFloat(*parser.ParseValue(), "the #range end");
            parser.Expect(Tok::RParen, "to close the #range bounds");
            if (value >= lo && value <= hi) return true;
        }
    }
    in.Fail(opener.range, "'#switch' is not closed by an #end");
}

double Engine::ParseFloatInParens(std::string_view what) {
    grammar::ExprPtr live;
    const grammar::Expr& e = ParseValueCached(true, what, live);
    return in.EvalFloat(e, fmt::format("the {} condition", what));
}

namespace {

bool PlainKind(ValueKind k) {
    return k == ValueKind::None || k == ValueKind::Float || k == ValueKind::Vector ||
           k == ValueKind::Colour || k == ValueKind::String || k == ValueKind::Array;
}

// Collects the nodes that carry a bound value; false for trees that are not plain
// expressions (blocks, array literals, entries).
bool CollectIdents(grammar::Expr& e, Interp& in, std::vector<std::pair<grammar::Expr*, SymbolId>>& out) {
    using K = grammar::Expr::Kind;
    if (e.kind == K::Block || e.kind == K::Entry || e.kind == K::Array || e.kind == K::List ||
        !e.body.empty())
        return false;
    if (e.bound) {
        if (e.kind != K::Ident) return false;
        out.emplace_back(&e, in.symbols.Intern(e.text));
    }
    for (grammar::ExprPtr& a : e.args)
        if (a && !CollectIdents(*a, in, out)) return false;
    for (grammar::ColourItem& c : e.colour)
        if (c.value && !CollectIdents(*c.value, in, out)) return false;
    return true;
}

}  // namespace

bool Engine::CacheParse(CachedParse& entry, std::uint32_t start, std::uint32_t end) {
    const grammar::TokenFile& file = *frames.back().file;
    for (std::uint32_t i = start; i < end; ++i) {
        const grammar::Token& t = file.tokens[i];
        if (t.kind == Tok::Directive || t.kind == Tok::LBrace || t.kind == Tok::RBrace) return false;
        if (t.kind != Tok::Ident) continue;
        SymbolId id = in.symbols.Intern(t.text);
        const Value* v = in.symbols.Lookup(id);
        ValueKind kind = v ? v->Kind() : ValueKind::None;
        if (!PlainKind(kind)) return false;
        entry.names.emplace_back(id, kind);
    }
    if (!CollectIdents(*entry.expr, in, entry.idents)) return false;
    entry.end = end;
    return true;
}

const grammar::Expr& Engine::ParseValueCached(bool parenthesised, std::string_view what,
                                              grammar::ExprPtr& live) {
    auto parse = [&] {
        return parenthesised ? parser.ParseParenthesised(what) : parser.ParseValue();
    };
    // Only from a clean position: no look-ahead (a token just peeked from the top frame is put
    // back: reading it again has no effect), no deprecation warnings to give per use.
    if (hasCurrent && pushed.empty() && in.deprecated.empty()) Rewind();
    if (frames.empty() || hasCurrent || !pushed.empty() || !in.deprecated.empty()) {
        live = parse();
        return *live;
    }
    Frame& f = frames.back();
    const std::uint32_t start = f.index;
    const std::uint64_t key = (std::uint64_t{f.file->file} << 32) | start;
    if (auto it = parseCache.find(key); it != parseCache.end()) {
        CachedParse& entry = it->second;
        bool same = true;
        for (const auto& [id, kind] : entry.names) {
            const Value* v = in.symbols.Lookup(id);
            if ((v ? v->Kind() : ValueKind::None) != kind) {
                same = false;
                break;
            }
        }
        if (same) {
            for (const auto& [node, id] : entry.idents) {
                const Value* v = in.symbols.Lookup(id);
                node->bound = v ? std::make_shared<const Value>(*v) : nullptr;
            }
            f.index = entry.end;
            return *entry.expr;
        }
        parseCache.erase(it);
    }
    const std::size_t depth = frames.size();
    const grammar::TokenFile* file = f.file.get();
    live = parse();
    // The value's tokens: all in this frame, up to the look-ahead (if it came from here).
    if (frames.size() != depth || frames.back().file.get() != file || !pushed.empty()) return *live;
    std::uint32_t end = frames.back().index;
    if (hasCurrent) {
        if (currentFrame != depth - 1) return *live;
        end = currentIndex;
    }
    CachedParse entry;
    entry.expr = std::move(live);
    if (!CacheParse(entry, start, end)) {
        live = std::move(entry.expr);
        return *live;
    }
    return *parseCache.emplace(key, std::move(entry)).first->second.expr;
}

// ------------------------------------------------------------------------------ macros

bool Engine::IsCallable(const grammar::Token& ident) {
    const Value* v = BoundValue(ident);
    // A built-in constant is not called: `plane { y (-1) }` is a normal and a distance.
    if (v) return true;
    return FindConstant(ident.text) < 0;
}

bool Engine::ExpandMacro(grammar::Parser& p) {
    const grammar::Token& head = Peek();
    if (head.kind != Tok::Ident) return false;
    const Value* bound = BoundValue(head);
    if (!bound || !bound->Is(ValueKind::Macro)) return false;
    grammar::Token name = Take();
    auto def = std::static_pointer_cast<const MacroDef>(bound->PayloadPtr());
    if (Peek().kind != Tok::LParen)
        in.Fail(name.range, fmt::format("macro '{}' is called with parentheses: {}(...)", name.text,
                                        name.text));
    Take();
    // Arguments are evaluated once, in the caller's scope, before the macro's scope opens.
    std::vector<Value> args;
    std::vector<std::optional<SymbolId>> origins;
    support::SourceRange callAt = name.range;
    ++directiveArgs;
    struct Restore {
        int& n;
        ~Restore() { --n; }
    } restore{directiveArgs};
    while (Peek().kind != Tok::RParen) {
        if (Peek().kind == Tok::Comma) {  // an optional argument left out
            Take();
            args.emplace_back();
            origins.emplace_back();
            continue;
        }
        grammar::ExprPtr live;
        const grammar::Expr& a = &p == &parser ? ParseValueCached(false, {}, live)
                                               : *(live = p.ParseValue());
        Value v = in.Eval(a);
        if (v.Is(ValueKind::Error)) throw EvalError{};
        std::optional<SymbolId> origin;
        // POV-Ray passes identifiers by reference; remember whose value this is.
        if (a.kind == grammar::Expr::Kind::Ident && a.bound) origin = in.symbols.Intern(a.text);
        args.push_back(std::move(v));
        origins.push_back(origin);
        if (Peek().kind != Tok::Comma) break;
        Take();
    }
    grammar::Token close = p.Expect(Tok::RParen, "to close the macro arguments");
    callAt = callAt.Merge(close.range);
    std::size_t required = 0;
    for (const grammar::MacroParam& param : def->params)
        if (!param.optional) ++required;
    if (args.size() > def->params.size() || args.size() < required) {
        support::Diagnostic d{support::Severity::Error, callAt,
                              fmt::format("macro '{}' takes {} argument{}, not {}", def->name,
                                          def->params.size(), def->params.size() == 1 ? "" : "s",
                                          args.size()),
                              {}};
        d.Note(def->nameRange, fmt::format("macro '{}' is defined here", def->name));
        in.Fail(std::move(d));
    }
    if (in.macroStack.size() >= static_cast<std::size_t>(in.options.budget.macroDepth)) {
        in.currentItem = callAt;
        in.BudgetExceeded(fmt::format(
            "macro calls nested more than {} deep (raise with --max-depth)", in.options.budget.macroDepth));
    }
    in.symbols.PushScope();
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i].Is(ValueKind::None)) continue;
        SymbolId id = in.symbols.Intern(def->params[i].name);
        in.symbols.BindParameter(id, std::move(args[i]), origins[i] ? &*origins[i] : nullptr);
    }
    in.macroStack.push_back({def.get(), callAt});
    Frame f;
    f.kind = FrameKind::Macro;
    f.file = def->file;
    f.ids = IdsOf(*def->file);
    f.index = def->begin;
    f.end = def->end;
    f.macro = std::move(def);
    frames.push_back(std::move(f));
    return true;
}

support::SourceRange Engine::BlockExtent(support::SourceRange name) {
    if (frames.empty() || !pushed.empty() || hasCurrent) return name;
    const Frame& f = frames.back();
    int depth = 1;
    for (std::uint32_t i = f.index; i < f.end; ++i) {
        Tok k = f.file->tokens[i].kind;
        if (k == Tok::LBrace) ++depth;
        if (k == Tok::RBrace && --depth == 0) {
            const support::SourceRange& r = f.file->tokens[i].range;
            if (r.file != name.file || r.end < name.begin) return name;
            return {name.file, name.begin, r.end};
        }
    }
    return name;
}

grammar::ExprPtr Engine::BlockValue(grammar::Parser&, grammar::Token name) {
    support::SourceRange at = name.range;
    std::string text(name.text);
    Value v = in.BuildBlockLive(name, nullptr);
    return ValueExpr(std::move(v), std::move(text), at);
}

}  // namespace snell::interp
