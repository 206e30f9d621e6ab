#include "grammar/parser.h"

#include <algorithm>
#include <utility>

namespace snell::grammar {

namespace {

support::SourceRange Span(support::SourceRange a, support::SourceRange b) {
    if (a.file != b.file) return a;
    return {a.file, std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

bool IsRgbWord(Tok k) { return k == Tok::Rgb || k == Tok::Rgbf || k == Tok::Rgbt || k == Tok::Rgbft; }

ColourPart PartOf(Tok k) {
    switch (k) {
        case Tok::Rgb: return ColourPart::Rgb;
        case Tok::Rgbf: return ColourPart::Rgbf;
        case Tok::Rgbt: return ColourPart::Rgbt;
        case Tok::Rgbft: return ColourPart::Rgbft;
        case Tok::Red: return ColourPart::Red;
        case Tok::Green: return ColourPart::Green;
        case Tok::Blue: return ColourPart::Blue;
        case Tok::Filter: return ColourPart::Filter;
        case Tok::Transmit: return ColourPart::Transmit;
        default: return ColourPart::Base;
    }
}

}  // namespace

Parser::Parser(TokenSource& in, support::Diagnostics& diags, const ParseLimits& limits)
    : in(in), diags(diags), limits(limits) {}

// ------------------------------------------------------------------------------ errors

std::string Parser::Spell(const Token& t) const {
    switch (t.kind) {
        case Tok::End: return "end of file";
        case Tok::Ident: return "identifier '" + std::string(t.text) + "'";
        case Tok::Keyword: return "keyword '" + std::string(t.text) + "'";
        case Tok::Number:
            return t.text.empty() ? "number" : "number '" + std::string(t.text.substr(0, 40)) + "'";
        case Tok::String: return "string";
        case Tok::Directive: return "'#" + std::string(t.text) + "'";
        default: return TokenName(t.kind);
    }
}

bool Parser::IsColourWord(Tok k) const { return k >= Tok::Rgb && k <= Tok::Transmit; }

void Parser::Fail(support::SourceRange range, std::string message) {
    diags.Error(range, std::move(message));
    throw ParseError{};
}

void Parser::ExpectCloser(Tok kind, const Token& opener, std::string_view what) {
    if (in.Peek().kind == kind) return;
    if (in.Peek().kind == Tok::End) {
        // Report the missing closer once, at what it should close (the innermost one).
        if (reportedEnd) throw ParseError{};
        reportedEnd = true;
        Fail(opener.range, "expected " + TokenName(kind) + " to close " + std::string(what) +
                               " opened here");
    }
    Token t = in.Peek();
    Unexpected(t, TokenName(kind) + " to close " + std::string(what));
}

void Parser::Unexpected(const Token& t, std::string_view expected) {
    if (t.kind == Tok::End && reportedEnd) throw ParseError{};
    if (t.kind == Tok::End) reportedEnd = true;
    std::string message = "unexpected " + Spell(t);
    if (!expected.empty()) message += ", expected " + std::string(expected);
    Fail(t.range, std::move(message));
}

Token Parser::Expect(Tok kind, std::string_view context) {
    if (in.Peek().kind == kind) return in.Take();
    Token t = in.Peek();
    std::string expected = TokenName(kind);
    if (!context.empty()) expected += " " + std::string(context);
    Unexpected(t, expected);
}

struct Parser::InParens {
    explicit InParens(Parser& p) : p(p) { ++p.parens; }
    ~InParens() { --p.parens; }
    InParens(const InParens&) = delete;
    InParens& operator=(const InParens&) = delete;
    Parser& p;
};

void Parser::StrictOperator(const Token& op) {
    // POV-Ray's float expressions read these only inside parentheses (function bodies have
    // their own grammar, which takes them anywhere).
    if (!povStrict || parens > 0 || !functionParams.empty()) return;
    diags.Warning(op.range, Spell(op) + " outside parentheses: POV-Ray 3.7 rejects it here; write "
                                        "the comparison or condition in '( )' (--pov-strict)");
}

void Parser::Enter(support::SourceRange where) {
    if (++nesting > limits.maxDepth) {
        nesting = 0;  // the error unwinds everything; the next parse starts afresh
        Fail(where, "expression nested too deeply (the limit is " +
                        std::to_string(limits.maxDepth) + " levels)");
    }
}

// ------------------------------------------------------------------------------ nodes

ExprPtr Parser::Leaf(Expr::Kind kind, const Token& t) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->range = t.range;
    e->text = std::string(t.text);
    e->number = t.number;
    e->bound = t.bound;
    return e;
}

ExprPtr Parser::Node(Expr::Kind kind, support::SourceRange range, ExprPtr a, ExprPtr b,
                     ExprPtr c) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->range = range;
    int depth = 0;
    for (ExprPtr* child : {&a, &b, &c}) {
        if (!*child) continue;
        depth = std::max(depth, (*child)->depth);
        e->args.push_back(std::move(*child));
    }
    e->depth = depth + 1;
    if (e->depth > limits.maxDepth)
        Fail(range, "expression nested too deeply (the limit is " +
                        std::to_string(limits.maxDepth) + " levels)");
    return e;
}

// ------------------------------------------------------------------------------ expressions

ExprPtr Parser::ParseValue() {
    while (in.ExpandMacro(*this)) {
    }
    const Token& t = in.Peek();
    if (IsColourWord(t.kind) || t.kind == Tok::Color) return ParseColour();
    if (t.kind == Tok::Array) return ParseArray();
    if (t.kind == Tok::Keyword || t.kind == Tok::Ident) {
        Token name = in.Take();
        Tok next = in.PeekOperator().kind;
        if (name.kind == Tok::Ident && name.text == "function" &&
            (next == Tok::LBrace || next == Tok::LParen))
            return ParseFunction(std::move(name));
        if (next == Tok::LBrace) {
            if (in.Live()) return in.BlockValue(*this, std::move(name));
            return ParseBlock(std::move(name));
        }
        if (name.kind == Tok::Keyword) Unexpected(name, "an expression");
        in.Unget(std::move(name));
    }
    return ParseTernary(Level::Full);
}

ExprPtr Parser::ParseItemExpr() { return ParseTernary(Level::Item); }

ExprPtr Parser::ParseTernary(Level level) {
    ExprPtr cond = ParseOr(level);
    if (in.PeekOperator().kind != Tok::Question) return cond;
    Enter(in.Peek().range);
    StrictOperator(in.Take());
    ExprPtr yes = ParseValue();
    Expect(Tok::Colon, "in '?:'");
    ExprPtr no = ParseTernary(level);
    Leave();
    support::SourceRange r = Span(cond->range, no->range);
    return Node(Expr::Kind::Ternary, r, std::move(cond), std::move(yes), std::move(no));
}

ExprPtr Parser::ParseOr(Level level) {
    ExprPtr left = ParseAnd(level);
    while (in.PeekOperator().kind == Tok::Or) {
        StrictOperator(in.Take());
        ExprPtr right = ParseAnd(level);
        support::SourceRange r = Span(left->range, right->range);
        left = Node(Expr::Kind::Binary, r, std::move(left), std::move(right));
        left->binaryOp = BinaryOp::Or;
    }
    return left;
}

ExprPtr Parser::ParseAnd(Level level) {
    ExprPtr left = ParseRelational(level);
    while (in.PeekOperator().kind == Tok::And) {
        StrictOperator(in.Take());
        ExprPtr right = ParseRelational(level);
        support::SourceRange r = Span(left->range, right->range);
        left = Node(Expr::Kind::Binary, r, std::move(left), std::move(right));
        left->binaryOp = BinaryOp::And;
    }
    return left;
}

ExprPtr Parser::ParseRelational(Level level) {
    ExprPtr left = ParseAdditive();
    // At item level a comparison needs parentheses: there a '<' nearly always starts a vector.
    if (level == Level::Item) return left;
    for (;;) {
        Tok k = in.PeekOperator().kind;
        BinaryOp op;
        if (k == Tok::Lt) op = BinaryOp::Less;
        else if (k == Tok::Le) op = BinaryOp::LessEqual;
        else if (k == Tok::Eq) op = BinaryOp::Equal;
        else if (k == Tok::Ne) op = BinaryOp::NotEqual;
        else if (k == Tok::Gt && level != Level::Vector) op = BinaryOp::Greater;
        else if (k == Tok::Ge && level != Level::Vector) op = BinaryOp::GreaterEqual;
        else return left;
        StrictOperator(in.Take());
        ExprPtr right = ParseAdditive();
        support::SourceRange r = Span(left->range, right->range);
        left = Node(Expr::Kind::Binary, r, std::move(left), std::move(right));
        left->binaryOp = op;
    }
}

ExprPtr Parser::ParseAdditive() {
    ExprPtr left = ParseMultiplicative();
    for (;;) {
        Tok k = in.PeekOperator().kind;
        if (k != Tok::Plus && k != Tok::Minus) return left;
        in.Take();
        ExprPtr right = ParseMultiplicative();
        support::SourceRange r = Span(left->range, right->range);
        left = Node(Expr::Kind::Binary, r, std::move(left), std::move(right));
        left->binaryOp = k == Tok::Plus ? BinaryOp::Add : BinaryOp::Sub;
    }
}

ExprPtr Parser::ParseMultiplicative() {
    ExprPtr left = ParseUnary();
    for (;;) {
        Tok k = in.PeekOperator().kind;
        if (k != Tok::Star && k != Tok::Slash) return left;
        in.Take();
        ExprPtr right = ParseUnary();
        support::SourceRange r = Span(left->range, right->range);
        left = Node(Expr::Kind::Binary, r, std::move(left), std::move(right));
        left->binaryOp = k == Tok::Star ? BinaryOp::Mul : BinaryOp::Div;
    }
}

ExprPtr Parser::ParseUnary() {
    while (in.ExpandMacro(*this)) {
    }
    Tok k = in.Peek().kind;
    if (k != Tok::Minus && k != Tok::Plus && k != Tok::Not) return ParsePostfix();
    Token op = in.Take();
    Enter(op.range);
    ExprPtr operand = ParseUnary();
    Leave();
    support::SourceRange r = Span(op.range, operand->range);
    ExprPtr e = Node(Expr::Kind::Unary, r, std::move(operand));
    e->unaryOp = k == Tok::Minus ? UnaryOp::Negate : k == Tok::Plus ? UnaryOp::Plus : UnaryOp::Not;
    return e;
}

ExprPtr Parser::ParsePostfix() {
    ExprPtr e = ParsePrimary();
    for (;;) {
        Tok k = in.PeekOperator().kind;
        if (k == Tok::Dot) {
            in.Take();
            Token m = in.Take();
            std::string member;
            if (m.kind == Tok::Ident) member = std::string(m.text);
            else if (m.kind == Tok::Red) member = "red";
            else if (m.kind == Tok::Green) member = "green";
            else if (m.kind == Tok::Blue) member = "blue";
            else if (m.kind == Tok::Filter) member = "filter";
            else if (m.kind == Tok::Transmit) member = "transmit";
            else Unexpected(m, "a component name after '.'");
            support::SourceRange r = Span(e->range, m.range);
            e = Node(Expr::Kind::Member, r, std::move(e));
            e->text = std::move(member);
        } else if (k == Tok::LBracket && e->kind != Expr::Kind::Number &&
                   e->kind != Expr::Kind::Vector) {
            Token open = in.Take();
            Enter(open.range);
            ExprPtr index = ParseValue();
            Token close = Expect(Tok::RBracket, "to close the index");
            Leave();
            support::SourceRange r = Span(e->range, close.range);
            e = Node(Expr::Kind::Index, r, std::move(e), std::move(index));
        } else {
            return e;
        }
    }
}

ExprPtr Parser::ParsePrimary() {
    switch (in.Peek().kind) {
        case Tok::Number:
        case Tok::String:
        case Tok::Ident:
        case Tok::LParen:
        case Tok::Lt:
            break;
        default: {
            Token bad = in.Peek();
            Unexpected(bad, "an expression");
        }
    }
    Token t = in.Take();
    switch (t.kind) {
        case Tok::Number: return Leaf(Expr::Kind::Number, t);
        case Tok::String: return Leaf(Expr::Kind::String, t);
        case Tok::Ident: {
            for (const std::vector<std::string>& params : functionParams)
                if (std::find(params.begin(), params.end(), t.text) != params.end())
                    t.bound.reset();  // a function parameter, whatever the name holds outside
            if (in.PeekOperator().kind == Tok::LParen && in.IsCallable(t))
                return ParseCallArgs(std::move(t));
            return Leaf(Expr::Kind::Ident, t);
        }
        case Tok::LParen: {
            Enter(t.range);
            InParens inParens(*this);
            ExprPtr inner = ParseValue();
            ExpectCloser(Tok::RParen, t, "'('");
            Token close = in.Take();
            Leave();
            inner->range = Span(t.range, close.range);
            return inner;
        }
        case Tok::Lt: return ParseVector(std::move(t));
        default: Unexpected(t, "an expression");
    }
}

ExprPtr Parser::ParseCallArgs(Token name) {
    Token open = in.Take();  // '('
    Enter(open.range);
    InParens inParens(*this);
    auto call = Leaf(Expr::Kind::Call, name);
    call->nameRange = name.range;
    int depth = 0;
    if (in.Peek().kind != Tok::RParen) {
        for (;;) {
            ExprPtr arg = ParseValue();
            depth = std::max(depth, arg->depth);
            call->args.push_back(std::move(arg));
            if (in.Peek().kind != Tok::Comma) break;
            in.Take();
        }
    }
    ExpectCloser(Tok::RParen, open, "'('");
    Token close = in.Take();
    Leave();
    call->range = Span(name.range, close.range);
    call->depth = depth + 1;
    return call;
}

ExprPtr Parser::ParseVector(Token open) {
    Enter(open.range);
    if (++vectors > limits.maxNesting) {
        vectors = 0;
        nesting = 0;
        Fail(open.range, "vectors nested too deeply (the limit is " +
                             std::to_string(limits.maxNesting) + ")");
    }
    struct Count {
        int& n;
        ~Count() { if (n > 0) --n; }
    } count{vectors};
    auto v = std::make_unique<Expr>();
    v->kind = Expr::Kind::Vector;
    int depth = 0;
    for (;;) {
        Tok k = in.Peek().kind;
        if (k == Tok::Gt) break;
        if (k == Tok::Comma) {
            // Commas between components are optional, and POV-Ray accepts a trailing one.
            in.Take();
            continue;
        }
        if (k == Tok::End) ExpectCloser(Tok::Gt, open, "'<'");
        if (k == Tok::RBrace || k == Tok::Semi || k == Tok::RParen || k == Tok::RBracket) {
            Token bad = in.Peek();
            Unexpected(bad, "'>', ',' or an expression");
        }
        ExprPtr c = ParseTernary(Level::Vector);
        depth = std::max(depth, c->depth);
        v->args.push_back(std::move(c));
    }
    Token close = in.Take();
    Leave();
    v->range = Span(open.range, close.range);
    v->depth = depth + 1;
    if (v->args.empty()) Fail(v->range, "a vector needs components");
    return v;
}

ExprPtr Parser::ParseColour() {
    auto c = std::make_unique<Expr>();
    c->kind = Expr::Kind::Colour;
    support::SourceRange range = in.Peek().range;
    int depth = 0;
    bool sawColourWord = false;
    if (in.Peek().kind == Tok::Color) {
        range = in.Take().range;
        sawColourWord = true;
        if (!IsColourWord(in.Peek().kind)) {
            ExprPtr base = ParseTernary(Level::Full);
            depth = std::max(depth, base->depth);
            range = Span(range, base->range);
            support::SourceRange at = base->range;
            c->colour.push_back({ColourPart::Base, std::move(base), at});
        }
    }
    while (IsColourWord((c->colour.empty() ? in.Peek() : in.PeekOperator()).kind)) {
        // Any rgb word after a complete colour starts a new one (`checker rgb 0.9 rgb 0.2` is
        // two colours); red, green, blue, filter and transmit change the one being read.
        if (!c->colour.empty() && IsRgbWord(in.Peek().kind)) break;
        Token word = in.Take();
        if (in.Peek().kind == Tok::Keyword) Unexpected(in.Peek(), "a value after " + Spell(word));
        ExprPtr value = ParseTernary(Level::Full);
        depth = std::max(depth, value->depth);
        range = Span(range, value->range);
        c->colour.push_back({PartOf(word.kind), std::move(value), word.range});
    }
    if (c->colour.empty() && sawColourWord) Unexpected(in.Peek(), "a colour after 'color'");
    c->range = range;
    c->depth = depth + 1;
    return c;
}

ExprPtr Parser::ParseParenthesised(std::string_view what) {
    Token open = Expect(Tok::LParen, "after " + std::string(what));
    Enter(open.range);
    InParens inParens(*this);
    ExprPtr e = ParseValue();
    Expect(Tok::RParen, "to close the " + std::string(what) + " condition");
    Leave();
    return e;
}

ExprPtr Parser::ParseArray() {
    Token word = in.Take();
    auto a = std::make_unique<Expr>();
    a->kind = Expr::Kind::Array;
    a->range = word.range;
    int depth = 0;
    // POV-Ray 3.8's `array mixed[...]` names the element kind; 3.7 has no such word.
    while ((a->args.empty() ? in.Peek() : in.PeekOperator()).kind == Tok::LBracket) {
        in.Take();
        ExprPtr d = ParseValue();
        depth = std::max(depth, d->depth);
        a->args.push_back(std::move(d));
        Token close = Expect(Tok::RBracket, "to close the array size");
        a->range = Span(a->range, close.range);
    }
    if (a->args.empty()) Unexpected(in.Peek(), "'[' with the size of the array");
    if (in.PeekOperator().kind == Tok::LBrace) {
        support::SourceRange open = in.Peek().range;
        ParseInitialiser(a->body);
        a->range = Span(a->range, open);
        for (const Item& item : a->body)
            if (item.expr) depth = std::max(depth, item.expr->depth);
    }
    a->depth = depth + 1;
    return a;
}

void Parser::ParseInitialiser(Body& out) {
    Token open = in.Take();  // '{'
    Enter(open.range);
    for (;;) {
        Tok k = in.Peek().kind;
        if (k == Tok::RBrace) break;
        if (k == Tok::Comma) {
            in.Take();
            continue;
        }
        if (k == Tok::End) Unexpected(in.Peek(), "'}' to close the array initialiser");
        Item item;
        item.kind = Item::Kind::Expr;
        if (k == Tok::LBrace) {
            auto list = std::make_unique<Expr>();
            list->kind = Expr::Kind::List;
            list->range = in.Peek().range;
            ParseInitialiser(list->body);
            item.range = list->range;
            item.expr = std::move(list);
        } else {
            item.expr = ParseValue();
            item.range = item.expr->range;
        }
        out.push_back(std::move(item));
    }
    in.Take();
    Leave();
}

ExprPtr Parser::ParseFunction(Token name) {
    auto f = Leaf(Expr::Kind::Block, name);
    f->bound.reset();
    f->nameRange = name.range;
    std::vector<std::string> params;
    if (in.Peek().kind == Tok::LParen) {
        in.Take();
        while (in.Peek().kind != Tok::RParen) {
            Token p = Expect(Tok::Ident, "as a function parameter");
            params.emplace_back(p.text);
            auto arg = Leaf(Expr::Kind::Ident, p);
            arg->bound.reset();
            f->args.push_back(std::move(arg));
            if (in.Peek().kind != Tok::Comma) break;
            in.Take();
        }
        Expect(Tok::RParen, "to close the parameter list");
    } else {
        params = {"x", "y", "z", "u", "v"};
    }
    Token open = Expect(Tok::LBrace, "to open the function body");
    Enter(open.range);
    functionParams.push_back(std::move(params));
    struct Pop {
        std::vector<std::vector<std::string>>& stack;
        ~Pop() { stack.pop_back(); }
    } pop{functionParams};
    while (in.Peek().kind != Tok::RBrace) {
        if (in.Peek().kind == Tok::End) Unexpected(in.Peek(), "'}' to close the function");
        Item item;
        item.kind = Item::Kind::Expr;
        Tok k = in.Peek().kind;
        if (k == Tok::Keyword || k == Tok::Ident) {
            Token kw = in.Take();
            if (kw.kind == Tok::Ident && in.Peek().kind != Tok::LBrace) {
                in.Unget(std::move(kw));
                item.expr = ParseValue();
                item.range = item.expr->range;
                f->depth = std::max(f->depth, item.expr->depth + 1);
                f->body.push_back(std::move(item));
                continue;
            }
            if (in.Peek().kind != Tok::LBrace) {
                item.kind = Item::Kind::Keyword;
                item.name = std::string(kw.text);
                item.range = kw.range;
                f->body.push_back(std::move(item));
                continue;
            }
            // Kept as a tree (also when live): the function compiler decides what a block in a
            // function means (`function { pigment {..} }`, `function { pattern {..} }`).
            item.expr = ParseBlock(std::move(kw));
        } else {
            item.expr = ParseValue();
        }
        item.range = item.expr->range;
        f->depth = std::max(f->depth, item.expr->depth + 1);
        f->body.push_back(std::move(item));
    }
    Token close = in.Take();
    Leave();
    f->range = Span(name.range, close.range);
    return f;
}

ExprPtr Parser::ParseBlock(Token name) {
    auto b = Leaf(Expr::Kind::Block, name);
    b->bound.reset();
    b->nameRange = name.range;
    Token open = in.Take();  // '{'
    Enter(open.range);
    b->body = ParseItems(Tok::RBrace);
    ExpectCloser(Tok::RBrace, open, "'" + std::string(name.text) + "'");
    Token close = in.Take();
    Leave();
    b->range = Span(name.range, close.range);
    for (const Item& item : b->body)
        if (item.expr) b->depth = std::max(b->depth, item.expr->depth + 1);
    return b;
}

}  // namespace snell::grammar
