#pragma once

#include "pov_parser.hpp"

#include "grammar/ast.h"
#include "grammar/location.h"
#include "grammar/parse_nodes.h"
#include "grammar/parser.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Internal to the grammar stage: the lexer, and the state the bison actions build the tree with.
namespace snell::grammar {

using Token = BisonParser::symbol_type;

/// A bracket or block directive the lexer has seen open and not yet close. The lexer keeps
/// this stack itself (purely lexically), which gives the parser "opened here" locations for
/// errors at end of file and bounds the nesting before the parser's stack can grow.
struct OpenBracket {
    char kind = '{';             ///< '{', '(', '[' or '#' (a block directive such as #if)
    support::SourceRange range;  ///< the opening token
    std::string name;            ///< the word before a '{' or '(' ("sphere"), or the directive
};

/// re2c-generated scanner over one file's text (lexer.re). Never reads past the text: the
/// std::string behind SourceManager::Text() ends in a NUL used as the sentinel, and every NUL
/// is checked against the real end.
class Lexer {
  public:
    Lexer(const support::SourceManager& sources, support::FileId file, support::Diagnostics& diags,
          const ParseLimits& limits);

    /// The next token; END_OF_FILE forever once the text (or the error budget) is exhausted.
    Token Next();

    /// The innermost bracket or block directive still open, if any.
    const OpenBracket* InnermostOpen() const { return open.empty() ? nullptr : &open.back(); }
    /// True when lexing ended because of an error that makes further syntax errors noise
    /// (nesting limit, unterminated comment, error limit, binary file).
    bool EndedByError() const { return endedByError; }
    /// Ends the input here: every further token is end of file, and syntax errors about the
    /// missing rest are not reported.
    void Stop() { done = endedByError = true; }
    /// True when the last closing bracket had no opener of its kind.
    bool LastCloserUnmatched() const { return lastCloserUnmatched; }

  private:
    using Cursor = const unsigned char*;

    Token EndOfFile();
    Token LexNumber(Cursor start);
    Token LexString(Cursor start);
    Token LexWord(Cursor start);
    std::optional<Token> LexDirective(Cursor start);
    void SkipLineComment();
    void SkipDirectiveArguments();
    bool SkipBlockComment(Cursor start);
    void StrayRun(Cursor start);
    bool Push(char kind, Cursor start, std::string name);
    void Pop(char kind);
    bool LooksBinary() const;

    Location Loc(Cursor start) const { return {Offset(start), Offset(cursor)}; }
    std::uint32_t Offset(Cursor p) const { return static_cast<std::uint32_t>(p - base); }
    support::SourceRange Range(Cursor from, Cursor to) const {
        return {file, Offset(from), Offset(to)};
    }

    support::FileId file;
    support::Diagnostics& diags;
    const ParseLimits& limits;
    Cursor base = nullptr;
    Cursor cursor = nullptr;
    Cursor limit = nullptr;
    Cursor marker = nullptr;
    std::vector<OpenBracket> open;
    std::string lastWord;  ///< the previous token if it was a word, for naming brackets
    bool done = false;
    bool endedByError = false;
    bool lastCloserUnmatched = false;
    int escapeWarnings = 0;
    static constexpr int kMaxEscapeWarnings = 10;
};

/// Everything the grammar actions need: the lexer, the diagnostics, and the node builders that
/// enforce the depth limits. One per Parse() call.
class ParseContext {
  public:
    ParseContext(const support::SourceManager& sources, support::FileId file,
                 support::Diagnostics& diags, const ParseLimits& limits, File& out);

    Lexer lexer;
    support::Diagnostics& diags;

    support::SourceRange Range(Location loc) const { return {fileId, loc.begin, loc.end}; }

    /// The next token for the parser, or end of file once its stack is implausibly high.
    Token NextToken(std::size_t stackHeight);

    /// Reports a syntax error described by bison (lookahead, expected tokens).
    void SyntaxError(Location where, std::string_view unexpected,
                     const std::vector<std::string>& expected, bool atEnd);
    /// Called when bison gave up (at end of file after an error).
    void Abandoned();

    // Expression builders. Each takes its children by value (bison's automove) and returns the
    // new node with its depth checked.
    ExprNode Number(double value, Location loc);
    ExprNode Leaf(Expr::Kind kind, std::string text, Location loc);
    ExprNode Unary(UnaryOp op, ExprNode operand, Location loc);
    ExprNode Binary(BinaryOp op, ExprNode left, ExprNode right, Location loc);
    ExprNode Ternary(ExprNode cond, ExprNode yes, ExprNode no, Location loc);
    ExprNode Call(std::string name, Location nameLoc, ExprList args, Location loc);
    ExprNode Member(ExprNode object, std::string member, Location loc);
    ExprNode Index(ExprNode object, ExprNode index, Location loc);
    ExprNode Vector(ExprList components, Location loc);
    ExprNode Colour(ColourList parts, Location loc);
    ExprNode Block(Expr::Kind kind, std::string name, Location nameLoc, BodyNode body,
                   Location loc);
    ExprNode Array(ExprList dims, std::optional<BodyNode> init, Location loc);
    /// Adds `function(x, y)`'s parameter list to a block.
    void AddArgs(ExprNode& block, ExprList args);

    ExprList List(ExprList list, ExprNode next);
    ColourList Colours(ColourList list, ColourPart part, Location partLoc, ExprNode value);

    // Items.
    ItemNode Keyword(std::string word, Location loc);
    ItemNode FromExpr(ExprNode expr);
    /// A directive item with its word's range; fill it with the setters below.
    ItemNode Directive(Item::Kind kind, Location loc);
    void SetName(ItemNode& item, std::string name, Location loc);
    void SetExpr(ItemNode& item, ExprNode expr);
    void AddExpr(ItemNode& item, ExprNode expr);
    void AddExprs(ItemNode& item, ExprList exprs);
    void SetBody(ItemNode& item, BodyNode body);
    void SetElse(ItemNode& item, BodyNode body);
    void SetBranches(ItemNode& item, BranchList branches);
    BranchList AddBranch(BranchList list, Branch::Kind kind, Location loc,
                         std::vector<ExprNode> exprs, BodyNode body);
    /// Checks an item's depth once all its parts are in.
    ItemNode Finish(ItemNode item);

    BodyNode Append(BodyNode body, ItemNode item);
    void AddTopLevel(ItemNode item);

  private:
    template <typename T>
    void CheckDepth(Node<T>& node, support::SourceRange range);
    /// "expected '}' to close 'sphere' opened here" for the innermost open bracket, once.
    bool ReportUnclosed();

    support::FileId fileId;
    const ParseLimits& limits;
    File& out;
    int maxDepth;
    const support::SourceManager& sources;
    bool reportedUnclosed = false;
    bool stackExhausted = false;
};

}  // namespace snell::grammar
