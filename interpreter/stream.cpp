// The item stream of a block body, read live from the engine, and block construction.
#include "interpreter/builder.h"
#include "interpreter/builtins.h"
#include "interpreter/engine.h"
#include "interpreter/evaluator.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

namespace snell::interp {

using grammar::Tok;

Stream::Stream(Interp& in, Tok closer, support::SourceRange opener)
    : in(in), closer(closer), opener(opener) {
    // A map entry's stream reads the entry its parent handed out.
    if (closer == Tok::RBracket) in.entriesRead = in.entriesMade;
}

Stream::Stream(Interp& in, const grammar::Body& body) : in(in), body(&body) {}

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

void Stream::SkipRest() {
    hasPeeked = false;
    if (body || ended) return;
    Engine& e = *in.engine;
    int depth = 0;
    for (;;) {
        const grammar::Token& t = e.Peek();
        if (t.kind == Tok::End) {
            ended = true;
            if (closer != Tok::End) {
                endRange = t.range;
                in.Error(opener, fmt::format("expected '{}' to close {} opened here",
                                             closer == Tok::RBrace ? "}" : "]",
                                             openerName.empty() ? "this block"
                                                                : "'" + openerName + "'"));
            }
            return;
        }
        if (depth == 0 && t.kind == closer) {
            endRange = t.range;
            e.Take();
            ended = true;
            return;
        }
        if (t.kind == Tok::LBrace || t.kind == Tok::LBracket || t.kind == Tok::LParen) ++depth;
        if ((t.kind == Tok::RBrace || t.kind == Tok::RBracket || t.kind == Tok::RParen) && depth > 0)
            --depth;
        e.Take();
    }
}

bool Stream::Advance(Token& out) {
    if (!body) return AdvanceLive(out);
    while (index < body->size()) {
        const grammar::Item& item = (*body)[index++];
        in.currentItem = item.range;
        in.CountStep();
        out = Token{};
        out.range = item.range;
        if (item.kind == grammar::Item::Kind::Keyword) {
            out.kind = Token::Kind::Keyword;
            out.name = item.name;
            return true;
        }
        if (item.kind != grammar::Item::Kind::Expr) continue;
        out.kind = Token::Kind::Value;
        out.source = item.expr.get();
        try {
            out.value = in.Eval(*item.expr);
        } catch (const EvalError&) {
            out.value = Value::ErrorValue();
        }
        return true;
    }
    out = Token{};
    out.range = endRange;
    return false;
}

bool Stream::AdvanceLive(Token& out) {
    Engine& e = *in.engine;
    for (;;) {
        if (ended) {
            out = Token{};
            out.range = endRange;
            return false;
        }
        if (entry && in.entriesRead < entry) {
            // The consumer did not read the map entry it was handed: skip it.
            entry = 0;
            Stream skipped(in, Tok::RBracket, opener);
            skipped.SkipRest();
        }
        entry = 0;
        const grammar::Token& t = e.Peek();
        if (t.kind == closer || t.kind == Tok::End) {
            endRange = t.range;
            ended = true;
            if (t.kind == Tok::End && closer != Tok::End) {
                in.Error(opener, fmt::format("expected '{}' to close {} opened here",
                                             closer == Tok::RBrace ? "}" : "]",
                                             openerName.empty() ? "this block"
                                                                : "'" + openerName + "'"));
            } else if (t.kind != Tok::End) {
                e.Take();
            }
            continue;
        }
        if (t.kind == Tok::Comma || t.kind == Tok::Semi) {
            e.Take();
            continue;
        }
        if (t.kind == Tok::RBrace || t.kind == Tok::RBracket || t.kind == Tok::RParen) {
            grammar::Token bad = e.Take();
            try {
                in.Fail(bad.range, fmt::format("unexpected {} without a matching '{}'",
                                               e.parser.Spell(bad),
                                               bad.kind == Tok::RBrace     ? "{"
                                               : bad.kind == Tok::RBracket ? "["
                                                                           : "("));
            } catch (const EvalError&) {
            }
            continue;
        }
        in.currentItem = t.range;
        try {
            in.CountStep();
            if (ReadLiveItem(out)) return true;
        } catch (const EvalError&) {
            // Reported already. A placeholder stands in for the value, so the consumer fails
            // quietly instead of reporting a missing argument.
            out = Token{};
            out.kind = Token::Kind::Value;
            out.value = Value::ErrorValue();
            out.range = in.currentItem;
            return true;
        } catch (const grammar::ParseError&) {
            if (in.diags.ShouldStop()) throw EvalFatal{};
            // Recover at the next item: skip what is left of the broken one at this level.
            const grammar::Token& next = e.Peek();
            if (next.kind != closer && next.kind != Tok::End) e.Take();
        }
    }
}

bool Stream::ReadLiveItem(Token& out) {
    Engine& e = *in.engine;
    grammar::Parser& p = e.parser;
    if (e.ExpandMacro(p)) return false;
    const grammar::Token& t = e.Peek();
    out = Token{};
    out.range = t.range;
    auto valueOf = [&](grammar::ExprPtr expr) {
        out.kind = Token::Kind::Value;
        out.range = expr->range;
        std::shared_ptr<const grammar::Expr> owned(std::move(expr));
        out.owner = owned;
        out.source = owned.get();
        out.value = in.Eval(*owned);
        return true;
    };
    switch (t.kind) {
        case Tok::Keyword:
        case Tok::Ident: {
            grammar::Token name = e.Take();
            Tok next = e.Peek().kind;
            if (next == Tok::LBrace && !(name.kind == Tok::Ident && name.text == "function")) {
                // The token's source is the block's head (kind Block, its keyword), so
                // consumers can tell which block a value came from (`contained_by { box }`).
                std::shared_ptr<const grammar::Expr> head;
                out.kind = Token::Kind::Value;
                out.value = in.BuildBlockLive(name, consumer, &head);
                out.range = head->range;
                out.owner = head;
                out.source = head.get();
                if (out.value.Is(ValueKind::None)) return false;  // an ignored block
                return true;
            }
            if (name.kind == Tok::Ident && name.text == "function" &&
                (next == Tok::LBrace || next == Tok::LParen))
                return valueOf(p.ParseFunction(std::move(name)));
            if (name.kind == Tok::Keyword) {
                out.kind = Token::Kind::Keyword;
                out.name = name.text;
                out.range = name.range;
                return true;
            }
            if (!name.bound && FindConstant(name.text) < 0 && FindFunction(name.text) < 0) {
                // A word nobody declared where keywords go: let the consumer decide (a keyword
                // it knows by name, a misspelt keyword, an undeclared identifier).
                out.kind = Token::Kind::Word;
                out.name = name.text;
                out.range = name.range;
                return true;
            }
            e.Unget(std::move(name));
            return valueOf(p.ParseItemExpr());
        }
        case Tok::Color:
            return valueOf(p.ParseColour());
        case Tok::Array:
            return valueOf(p.ParseArray());
        case Tok::LBracket: {
            grammar::Token open = e.Take();
            auto marker = std::make_shared<grammar::Expr>();
            marker->kind = grammar::Expr::Kind::Entry;
            marker->range = open.range;
            out.kind = Token::Kind::Value;
            out.owner = marker;
            out.source = marker.get();
            out.range = open.range;
            entry = ++in.entriesMade;
            return true;
        }
        default:
            break;
    }
    if (p.IsColourWord(t.kind)) {
        // `image_map { ... filter all 0.5 }`: a colour word followed by a keyword is two words.
        grammar::Token word = e.Take();
        if (e.Peek().kind == Tok::Keyword) {
            out.kind = Token::Kind::Keyword;
            out.name = word.text;
            out.range = word.range;
            return true;
        }
        e.Unget(std::move(word));
        return valueOf(p.ParseColour());
    }
    return valueOf(p.ParseItemExpr());
}

// ------------------------------------------------------------------------------ blocks

namespace {
const KeywordInfo* FindBlockKeyword(Interp& in, std::string_view name, support::SourceRange at) {
    const KeywordInfo* k = in.registry.FindBlock(name);
    if (k) return k;
    support::Diagnostic d{support::Severity::Error, at, fmt::format("unknown keyword '{}'", name),
                          {}};
    Interp::AddSuggestion(d, name, in.registry.BlockNames());
    in.Error(std::move(d));
    return nullptr;
}
}  // namespace

Value Interp::BuildBlockLive(const grammar::Token& name, const BlockState* context,
                             std::shared_ptr<const grammar::Expr>* head) {
    auto owned = std::make_shared<grammar::Expr>();
    grammar::Expr& header = *owned;
    header.kind = grammar::Expr::Kind::Block;
    header.text = std::string(name.text);
    header.nameRange = name.range;
    grammar::Token open = engine->Take();  // '{'
    header.range = engine->BlockExtent(name.range);
    if (head) *head = owned;
    Stream s(*this, Tok::RBrace, open.range);
    s.SetOpenerName(header.text);
    const KeywordInfo* k = FindBlockKeyword(*this, header.text, name.range);
    if (!k) {
        s.SkipRest();
        throw EvalError{};
    }
    CheckNativeStack(name.range);
    Value v;
    try {
        v = k->block(*this, s, header, context);
    } catch (const EvalError&) {
        s.SkipRest();
        throw;
    }
    s.SkipRest();
    return v;
}

Value Interp::BuildBlock(const grammar::Expr& block, const BlockState* context) {
    support::SourceRange nameAt = block.nameRange.IsValid() ? block.nameRange : block.range;
    const KeywordInfo* k = FindBlockKeyword(*this, block.text, nameAt);
    if (!k) throw EvalError{};
    CheckNativeStack(block.range);
    Stream s(*this, block.body);
    s.SetEndRange({block.range.file,
                   block.range.end > block.range.begin ? block.range.end - 1 : block.range.end,
                   block.range.end});
    return k->block(*this, s, block, context);
}

}  // namespace snell::interp
