#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/ast.h"
#include "grammar/token.h"
#include "support/diagnostics.h"
#include "support/source.h"

/// The recursive-descent parser of the scene language. It reads tokens from a TokenSource: a
/// plain token list (Parse(), for `snell dump-ast` and tests, where directives become items of
/// the tree) or the interpreter's directive engine, which runs directives and macro calls on
/// the token stream as POV-Ray does and asks the parser for one expression, value or directive
/// header at a time (see grammar/README.md for why the parser is hand-written).
namespace snell::grammar {

class Parser;

/// Where the parser reads its tokens. Live sources run directives before handing tokens on,
/// mark identifiers with their current value, expand macro calls and build blocks.
class TokenSource {
  public:
    virtual ~TokenSource() = default;
    virtual const Token& Peek() = 0;
    virtual Token Take() = 0;
    /// Puts `t` back: it is the next token.
    virtual void Unget(Token t) = 0;
    /// True for the interpreter's engine (identifiers carry values, blocks are built live).
    virtual bool Live() const { return false; }
    /// Live sources: when the next token calls a macro, runs the call (its arguments read with
    /// `parser`) and returns true; the parser then looks at the next token again.
    virtual bool ExpandMacro(Parser& parser) { return false; }
    /// Live sources: `name` (a keyword or identifier) was taken and the next token is '{':
    /// reads and builds the block, returning a value expression (Kind::Ident, `bound` set).
    virtual ExprPtr BlockValue(Parser& parser, Token name) { return nullptr; }
    /// Whether `ident (` is a call. Live sources say no for names that hold a value that is not
    /// a function (`plane { y (-1) }` is a normal and a distance).
    virtual bool IsCallable(const Token& ident) { return true; }
    /// The next token where an operator may continue a complete operand. Live sources end a
    /// directive's value there when a directive or the end of a macro follows.
    virtual const Token& PeekOperator() { return Peek(); }
};

/// Thrown after a syntax error was reported; callers recover at a point of their choosing.
struct ParseError {};

class Parser {
  public:
    Parser(TokenSource& in, support::Diagnostics& diags, const ParseLimits& limits = {});

    /// A value: an expression with comparisons and `?:`, a colour, an array, a block
    /// (#declare values, arguments, conditions, initialisers).
    ExprPtr ParseValue();
    /// An expression standing alone as a body item: it does not take a comparison, '&', '|'
    /// or '?' after it (there a '<' nearly always starts a vector: `offset <0.5, 5, 0>`).
    ExprPtr ParseItemExpr();
    /// A colour starting at the next token (a colour word or 'color').
    ExprPtr ParseColour();
    /// `( value )` after a directive word; `what` names it for messages ("#if").
    ExprPtr ParseParenthesised(std::string_view what);
    /// `array[d]...[{ init }]`; the next token is 'array'.
    ExprPtr ParseArray();
    /// `function [(params)] { body }`; `name` (the word 'function') was taken.
    ExprPtr ParseFunction(Token name);
    /// Structural only: `name { items }` with `name` taken and '{' next.
    ExprPtr ParseBlock(Token name);
    /// Structural only: body items up to (not including) `closer` (or end of file).
    Body ParseItems(Tok closer);
    /// Structural only: one body item (the next token is not a closer).
    void ParseItem(Body& out);

    /// Takes a token of kind `kind` or reports "expected X <context>" and throws.
    Token Expect(Tok kind, std::string_view context);
    /// Checks that the next token is `kind`, which closes `opener` (`what` names it): at the
    /// end of the input the error is at the opener ("expected '}' to close 'sphere' opened
    /// here", once). Does not take the token.
    void ExpectCloser(Tok kind, const Token& opener, std::string_view what);
    /// Reports "unexpected T, expected `expected`" at `t` and throws ParseError.
    [[noreturn]] void Unexpected(const Token& t, std::string_view expected);
    /// Reports an error at `range` and throws ParseError.
    [[noreturn]] void Fail(support::SourceRange range, std::string message);

    /// "'{'", "identifier 'foo'", "number '12'", "end of file".
    std::string Spell(const Token& t) const;
    bool IsColourWord(Tok k) const;
    /// No errors about the end of the input (lexing stopped early: they would be noise).
    void QuietAtEnd() { reportedEnd = true; }
    /// How many brackets and operators the parser is inside now.
    int Nesting() const { return nesting; }
    /// --pov-strict: warn where snell accepts what POV-Ray 3.7 rejects (comparisons, '&', '|'
    /// and '?:' outside parentheses).
    void SetPovStrict(bool on) { povStrict = on; }

    TokenSource& in;
    support::Diagnostics& diags;

  private:
    enum class Level { Full, Vector, Item };
    ExprPtr ParseTernary(Level level);
    ExprPtr ParseOr(Level level);
    ExprPtr ParseAnd(Level level);
    ExprPtr ParseRelational(Level level);
    ExprPtr ParseAdditive();
    ExprPtr ParseMultiplicative();
    ExprPtr ParseUnary();
    ExprPtr ParsePostfix();
    ExprPtr ParsePrimary();
    ExprPtr ParseVector(Token open);
    ExprPtr ParseCallArgs(Token name);
    void ParseInitialiser(Body& out);
    void ParseDirective(Body& out);
    void ParseDirectiveAfter(const Token& d, Body& out);
    ExprPtr Leaf(Expr::Kind kind, const Token& t);
    ExprPtr Node(Expr::Kind kind, support::SourceRange range, ExprPtr a, ExprPtr b = nullptr,
                 ExprPtr c = nullptr);
    void Enter(support::SourceRange where);
    void Leave() { --nesting; }

    /// Warns (under --pov-strict) about operator `op` at `where` outside parentheses.
    void StrictOperator(const Token& op);
    struct InParens;

    ParseLimits limits;
    int nesting = 0;
    int parens = 0;  ///< '(' open around the expression being parsed (calls, conditions)
    bool povStrict = false;
    int vectors = 0;
    bool reportedEnd = false;
    /// Parameter names of the function bodies being parsed (innermost last).
    std::vector<std::vector<std::string>> functionParams;
};

/// Lexes and parses one file structurally (directives become items; nothing is evaluated), for
/// `snell dump-ast` and tests. Syntax errors are reported with recovery; never throws.
std::unique_ptr<File> Parse(const support::SourceManager& sources, support::FileId file,
                            support::Diagnostics& diags, const ParseLimits& limits = {});

/// Readable indented dump of the tree (`snell dump-ast`), one node per line, with line:col.
std::string DumpAst(const File& file, const support::SourceManager& sources);
/// The same as JSON (`snell dump-ast --json`).
std::string DumpAstJson(const File& file, const support::SourceManager& sources);

/// True for reserved words that are not expressions (block and modifier keywords such as
/// `sphere`, `translate`, `no_shadow`); the lexer turns them into keyword tokens.
bool IsReservedKeyword(std::string_view word);

}  // namespace snell::grammar
