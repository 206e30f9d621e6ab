// Structural parsing: a file as a tree in which directives are items with bodies, for
// `snell dump-ast`, the tests and tools. The interpreter does not use this: it runs directives
// on the token stream (interpreter/engine.cpp), which also gives meaning to files whose
// directives split blocks (`#if (M) merge { #else union { #end`); here those are syntax errors.
#include "grammar/parser.h"

#include <utility>

namespace snell::grammar {

namespace {

/// A token list as a source.
class ListSource : public TokenSource {
  public:
    explicit ListSource(const TokenFile& file) : file(file) {}
    const Token& Peek() override {
        if (!pushed.empty()) return pushed.back();
        return file.tokens[index];
    }
    Token Take() override {
        if (!pushed.empty()) {
            Token t = std::move(pushed.back());
            pushed.pop_back();
            return t;
        }
        const Token& t = file.tokens[index];
        if (index + 1 < file.tokens.size()) ++index;
        return t;
    }
    void Unget(Token t) override { pushed.push_back(std::move(t)); }

  private:
    const TokenFile& file;
    std::size_t index = 0;
    std::vector<Token> pushed;
};

bool IsCloser(Tok k) { return k == Tok::RBrace || k == Tok::RBracket || k == Tok::End; }

bool EndsBody(const Token& t) {
    if (IsCloser(t.kind)) return true;
    if (t.kind != Tok::Directive) return false;
    return t.dir == Dir::End || t.dir == Dir::Else || t.dir == Dir::Elseif || t.dir == Dir::Case ||
           t.dir == Dir::Range;
}

}  // namespace

Body Parser::ParseItems(Tok closer) {
    Body out;
    for (;;) {
        if (diags.ShouldStop()) return out;
        const Token& t = in.Peek();
        if (t.kind == closer || EndsBody(t)) return out;
        if (t.kind == Tok::Comma || t.kind == Tok::Semi) {
            in.Take();
            continue;
        }
        try {
            ParseItem(out);
        } catch (const ParseError&) {
            if (diags.ShouldStop()) return out;
            // Recover: skip to the next token that can start an item at this level.
            int depth = 0;
            for (;;) {
                const Token& s = in.Peek();
                if (s.kind == Tok::End) return out;
                bool stops = s.kind == closer || (s.kind == Tok::Directive && EndsBody(s));
                if (depth == 0 && stops) break;
                if (s.kind == Tok::LBrace || s.kind == Tok::LParen) ++depth;
                if ((s.kind == Tok::RBrace || s.kind == Tok::RParen) && depth > 0) --depth;
                in.Take();
                if (depth == 0 && (s.kind == Tok::Semi || s.kind == Tok::RBrace)) break;
            }
        }
    }
}

void Parser::ParseItem(Body& out) {
    Item item;
    item.kind = Item::Kind::Expr;
    const Token& t = in.Peek();
    switch (t.kind) {
        case Tok::Directive:
            ParseDirective(out);
            return;
        case Tok::Keyword:
        case Tok::Ident: {
            Token name = in.Take();
            bool function = name.kind == Tok::Ident && name.text == "function" &&
                            (in.Peek().kind == Tok::LBrace || in.Peek().kind == Tok::LParen);
            if (function) {
                item.expr = ParseFunction(std::move(name));
            } else if (in.Peek().kind == Tok::LBrace) {
                item.expr = ParseBlock(std::move(name));
            } else if (name.kind == Tok::Keyword) {
                item.kind = Item::Kind::Keyword;
                item.name = std::string(name.text);
                item.range = name.range;
                item.nameRange = name.range;
                out.push_back(std::move(item));
                return;
            } else {
                in.Unget(std::move(name));
                item.expr = ParseItemExpr();
            }
            break;
        }
        case Tok::Array:
            item.expr = ParseArray();
            break;
        case Tok::LBracket: {
            Token open = in.Take();
            auto entry = std::make_unique<Expr>();
            entry->kind = Expr::Kind::Entry;
            Enter(open.range);
            entry->body = ParseItems(Tok::RBracket);
            ExpectCloser(Tok::RBracket, open, "'['");
            Token close = in.Take();
            Leave();
            entry->range = {open.range.file, open.range.begin, close.range.end};
            item.expr = std::move(entry);
            break;
        }
        case Tok::RParen: {
            Token bad = in.Take();
            Fail(bad.range, "unexpected ')' without a matching '('");
        }
        default:
            if (IsColourWord(t.kind)) {
                // `image_map { ... filter all 0.5 }`: a colour word followed by a keyword is
                // two bare words.
                Token word = in.Take();
                if (in.Peek().kind == Tok::Keyword) {
                    item.kind = Item::Kind::Keyword;
                    item.name = std::string(word.text);
                    item.range = word.range;
                    out.push_back(std::move(item));
                    return;
                }
                in.Unget(std::move(word));
                item.expr = ParseColour();
            } else if (t.kind == Tok::Color) {
                item.expr = ParseColour();
            } else {
                item.expr = ParseItemExpr();
            }
    }
    item.range = item.expr->range;
    out.push_back(std::move(item));
}

void Parser::ParseDirective(Body& out) {
    Token d = in.Take();
    try {
        ParseDirectiveAfter(d, out);
    } catch (const ParseError&) {
        if (OpensDirectiveBlock(d.dir) && !diags.ShouldStop()) {
            // A broken head (`#if (1` then a newline): skip the body to its #end, so the
            // #end does not cascade.
            int depth = 1;
            while (in.Peek().kind != Tok::End) {
                Token t = in.Take();
                if (t.kind != Tok::Directive) continue;
                if (OpensDirectiveBlock(t.dir)) ++depth;
                if (t.dir == Dir::End && --depth == 0) return;
            }
        }
        throw;
    }
}

void Parser::ParseDirectiveAfter(const Token& d, Body& out) {
    Item item;
    item.range = d.range;
    auto name = [&](std::string_view what) {
        Token n = Expect(Tok::Ident, what);
        item.name = std::string(n.text);
        item.nameRange = n.range;
    };
    auto indices = [&]() {
        while (in.Peek().kind == Tok::LBracket) {
            in.Take();
            item.exprs.push_back(ParseValue());
            Expect(Tok::RBracket, "to close the index");
        }
    };
    auto body = [&](Body& into) { into = ParseItems(Tok::End); };
    auto elsePart = [&]() {
        if (!in.Peek().IsDirective(Dir::Else)) return;
        in.Take();
        item.hasElse = true;
        body(item.elseBody);
    };
    auto end = [&]() {
        if (!in.Peek().IsDirective(Dir::End)) {
            Token t = in.Peek();
            if (t.kind == Tok::End) {
                if (reportedEnd) throw ParseError{};
                reportedEnd = true;
                Fail(d.range, "expected '#end' to close " + DirectiveName(d.dir) + " opened here");
            }
            Unexpected(t, "'#end' to close " + DirectiveName(d.dir));
        }
        in.Take();
    };
    switch (d.dir) {
        case Dir::Declare:
        case Dir::Local: {
            item.kind = Item::Kind::Declare;
            item.isLocal = d.dir == Dir::Local;
            name("after " + DirectiveName(d.dir));
            indices();
            Expect(Tok::Eq, "after the name");
            item.expr = ParseValue();
            break;
        }
        case Dir::Undef:
            item.kind = Item::Kind::Undef;
            name("after '#undef'");
            break;
        case Dir::If: {
            item.kind = Item::Kind::If;
            Branch b;
            b.kind = Branch::Kind::If;
            b.range = d.range;
            b.exprs.push_back(ParseParenthesised("#if"));
            body(b.body);
            item.branches.push_back(std::move(b));
            while (in.Peek().IsDirective(Dir::Elseif)) {
                Branch e;
                e.kind = Branch::Kind::If;
                e.range = in.Take().range;
                e.exprs.push_back(ParseParenthesised("#elseif"));
                body(e.body);
                item.branches.push_back(std::move(e));
            }
            elsePart();
            end();
            break;
        }
        case Dir::Ifdef:
        case Dir::Ifndef: {
            item.kind = d.dir == Dir::Ifdef ? Item::Kind::Ifdef : Item::Kind::Ifndef;
            Expect(Tok::LParen, "after " + DirectiveName(d.dir));
            name("in " + DirectiveName(d.dir));
            indices();
            Expect(Tok::RParen, "to close the " + DirectiveName(d.dir) + " condition");
            body(item.body);
            elsePart();
            end();
            break;
        }
        case Dir::While:
            item.kind = Item::Kind::While;
            item.expr = ParseParenthesised("#while");
            body(item.body);
            end();
            break;
        case Dir::For: {
            item.kind = Item::Kind::For;
            Expect(Tok::LParen, "after '#for'");
            name("as the #for variable");
            Expect(Tok::Comma, "after the #for variable");
            item.exprs.push_back(ParseValue());
            Expect(Tok::Comma, "after the #for start");
            item.exprs.push_back(ParseValue());
            if (in.Peek().kind == Tok::Comma) {
                in.Take();
                item.exprs.push_back(ParseValue());
            }
            Expect(Tok::RParen, "to close the #for header");
            body(item.body);
            end();
            break;
        }
        case Dir::Switch: {
            item.kind = Item::Kind::Switch;
            item.expr = ParseParenthesised("#switch");
            while (in.Peek().IsDirective(Dir::Case) || in.Peek().IsDirective(Dir::Range)) {
                Token c = in.Take();
                Branch b;
                b.range = c.range;
                if (c.dir == Dir::Case) {
                    b.kind = Branch::Kind::Case;
                    b.exprs.push_back(ParseParenthesised("#case"));
                } else {
                    b.kind = Branch::Kind::Range;
                    Expect(Tok::LParen, "after '#range'");
                    b.exprs.push_back(ParseValue());
                    Expect(Tok::Comma, "between the #range bounds");
                    b.exprs.push_back(ParseValue());
                    Expect(Tok::RParen, "to close the #range bounds");
                }
                body(b.body);
                item.branches.push_back(std::move(b));
            }
            elsePart();
            end();
            break;
        }
        case Dir::Break:
            item.kind = Item::Kind::Break;
            break;
        case Dir::Macro: {
            item.kind = Item::Kind::Macro;
            name("after '#macro'");
            Expect(Tok::LParen, "after the macro name");
            while (in.Peek().kind != Tok::RParen) {
                MacroParam p;
                Token n = Expect(Tok::Ident, "as a macro parameter");
                if (n.text == "optional" && in.Peek().kind == Tok::Ident) {
                    p.optional = true;
                    n = in.Take();
                }
                p.name = std::string(n.text);
                p.range = n.range;
                item.params.push_back(std::move(p));
                if (in.Peek().kind == Tok::Comma) in.Take();
            }
            Expect(Tok::RParen, "to close the parameter list");
            body(item.body);
            end();
            break;
        }
        case Dir::Default: {
            item.kind = Item::Kind::Default;
            Expect(Tok::LBrace, "after '#default'");
            item.body = ParseItems(Tok::RBrace);
            Expect(Tok::RBrace, "to close '#default'");
            break;
        }
        case Dir::Include:
        case Dir::Version:
        case Dir::Debug:
        case Dir::Warning:
        case Dir::Error:
            item.kind = d.dir == Dir::Include   ? Item::Kind::Include
                        : d.dir == Dir::Version ? Item::Kind::Version
                        : d.dir == Dir::Debug   ? Item::Kind::Debug
                        : d.dir == Dir::Warning ? Item::Kind::Warning
                                                : Item::Kind::Error;
            item.expr = ParseValue();
            break;
        case Dir::End:
            Fail(d.range, "unexpected '#end' without an open #if, #while, #for, #switch or #macro");
        default:
            Fail(d.range, "unexpected " + DirectiveName(d.dir) + " here");
    }
    out.push_back(std::move(item));
}

std::unique_ptr<File> Parse(const support::SourceManager& sources, support::FileId file,
                            support::Diagnostics& diags, const ParseLimits& limits) {
    auto out = std::make_unique<File>();
    out->id = file;
    std::shared_ptr<const TokenFile> tokens = LexFile(sources, file, diags, limits);
    ListSource source(*tokens);
    Parser parser(source, diags, limits);
    if (tokens->endedByError) parser.QuietAtEnd();
    for (;;) {
        Body items = parser.ParseItems(Tok::End);
        for (Item& item : items) out->items.push_back(std::move(item));
        const Token& t = source.Peek();
        if (t.kind == Tok::End || diags.ShouldStop()) break;
        // A closer or an #else/#end at top level.
        std::string message = "unexpected " + parser.Spell(t);
        if (t.kind == Tok::RBrace) message += " without a matching '{'";
        else if (t.kind == Tok::RBracket) message += " without a matching '['";
        else if (t.IsDirective(Dir::End))
            message += " without an open #if, #while, #for, #switch or #macro";
        diags.Error(t.range, message);
        source.Take();
    }
    return out;
}

}  // namespace snell::grammar
