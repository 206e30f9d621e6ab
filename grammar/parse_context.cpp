#include "grammar/parse_context.h"

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>

namespace snell::grammar {

namespace {

// Tokens that can begin an expression: when the parser would accept one, they are summarised
// as "an expression" instead of being listed.
bool StartsExpression(std::string_view name) {
    static constexpr std::string_view kStarters[] = {
        "number",  "string", "identifier", "keyword", "'('",      "'<'",        "'-'",
        "'+'",     "'!'",    "'array'",    "'color'", "'rgb'",    "'rgbf'",     "'rgbt'",
        "'rgbft'", "'red'",  "'green'",    "'blue'",  "'filter'", "'transmit'", "'['"};
    return std::find(std::begin(kStarters), std::end(kStarters), name) != std::end(kStarters);
}

// Operators that could continue a complete expression; listing them helps nobody. ('>' is
// handled by the caller: inside a vector it is the closer the user most likely forgot.)
bool ContinuesExpression(std::string_view name) {
    static constexpr std::string_view kOperators[] = {"'?'", "'|'",  "'&'",  "'<'", "'<='",
                                                      "'='", "'!='", "'>='", "'+'", "'-'",
                                                      "'*'", "'/'",  "'.'",  "'['", "'('"};
    return std::find(std::begin(kOperators), std::end(kOperators), name) != std::end(kOperators);
}

bool IsColourWord(std::string_view name) {
    static constexpr std::string_view kWords[] = {"'color'",  "'rgb'",     "'rgbf'",  "'rgbt'",
                                                  "'rgbft'",  "'red'",     "'green'", "'blue'",
                                                  "'filter'", "'transmit'"};
    return std::find(std::begin(kWords), std::end(kWords), name) != std::end(kWords);
}

std::string Article(const std::string& name) {
    if (name == "identifier") return "an identifier";
    if (name == "number") return "a number";
    if (name == "string") return "a string";
    if (name == "keyword") return "a keyword";
    return name;
}

std::string JoinAlternatives(const std::vector<std::string>& words) {
    std::string out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) out += i + 1 == words.size() ? " or " : ", ";
        out += words[i];
    }
    return out;
}

}  // namespace

ParseContext::ParseContext(const support::SourceManager& sources, support::FileId file,
                           support::Diagnostics& diags, const ParseLimits& limits, File& out)
    : lexer(sources, file, diags, limits),
      diags(diags),
      fileId(file),
      limits(limits),
      out(out),
      maxDepth(std::max(limits.maxDepth, 8)),
      sources(sources) {}

void ParseContext::SyntaxError(Location where, std::string_view unexpected,
                               const std::vector<std::string>& expected, bool atEnd) {
    // After a lexer error that ended the input, or past the error limit, the parser's
    // complaints about the missing rest would only be noise.
    if (lexer.EndedByError() || diags.ShouldStop()) return;
    if (atEnd && ReportUnclosed()) return;

    std::string message = "unexpected ";
    std::string token(unexpected);
    support::SourceRange range = Range(where);
    std::string_view text = sources.Text(fileId);
    std::string_view spelling;
    if (range.end > range.begin && range.end <= text.size())
        spelling = text.substr(range.begin, std::min<std::uint32_t>(range.end - range.begin, 40));
    if (atEnd || token.empty()) {
        message += "end of file";
    } else if (token == "identifier" || token == "keyword" || token == "number") {
        message += token + " '" + std::string(spelling) + "'";
    } else {
        message += token;
    }

    auto has = [&](std::string_view name) {
        return std::find(expected.begin(), expected.end(), name) != expected.end();
    };
    // Classify the state from what it accepts: '*' only follows a complete expression, a
    // number only starts one, '#declare' only starts a body item; a vector component accepts
    // '>' but not '>='.
    bool afterExpression = has("'*'");
    bool expressionPossible = has("number");
    bool bodyPossible = has("'#declare'");
    bool inVector = has("'>'") && !has("'>='");
    std::vector<std::string> words;
    for (const std::string& name : expected) {
        if (expressionPossible && StartsExpression(name)) continue;
        if (afterExpression && ContinuesExpression(name)) continue;
        if (name == "'>'" && !inVector) continue;
        if (has("identifier") && !expressionPossible && IsColourWord(name)) continue;
        if (name.rfind("'#", 0) == 0 && name != "'#end'") continue;
        if (bodyPossible && (name == "','" || name == "';'")) continue;
        if (name == "end of file") continue;
        words.push_back(Article(name));
    }
    if (expressionPossible) words.push_back("an expression");
    bool closer = token == "'}'" || token == "')'" || token == "']'" || token == "'#end'";
    bool directive = token.rfind("'#", 0) == 0;
    if (closer && lexer.LastCloserUnmatched()) {
        message += token == "'}'"   ? " without a matching '{'"
                   : token == "')'" ? " without a matching '('"
                   : token == "']'" ? " without a matching '['"
                                    : " without an open #if, #while, #for, #switch or #macro";
    } else if (directive && bodyPossible && !has("'#end'")) {
        // `#else` where no #if is open: what could come instead is "anything", so say nothing.
    } else if (!words.empty() && words.size() <= 4) {
        message += ", expected " + JoinAlternatives(words);
    }
    diags.Error(range, message);
}

Token ParseContext::NextToken(std::size_t stackHeight) {
    // Legitimate input needs a few entries per nesting level and per level of a
    // right-recursive chain, both of which are limited anyway; this bound only stops input
    // that would be rejected later, before its stack grows without bound.
    std::size_t bound = 2 * static_cast<std::size_t>(maxDepth) +
                        8 * static_cast<std::size_t>(std::max(limits.maxNesting, 1)) + 64;
    if (stackHeight <= bound || stackExhausted) return lexer.Next();
    stackExhausted = true;
    Token token = lexer.Next();
    diags.Error(Range(token.location), "expression nested too deeply (the limit is " +
                                           std::to_string(maxDepth) + " levels)");
    lexer.Stop();
    return BisonParser::make_END_OF_FILE(token.location);
}

bool ParseContext::ReportUnclosed() {
    const OpenBracket* open = lexer.InnermostOpen();
    if (!open || reportedUnclosed) return false;
    std::string closer = open->kind == '{'   ? "'}'"
                         : open->kind == '(' ? "')'"
                         : open->kind == '[' ? "']'"
                                             : "'#end'";
    std::string what = open->kind == '#' ? "'#" + open->name + "'"
                       : open->kind == '{' && !open->name.empty()
                           ? "'" + open->name + "'"
                           : "'" + std::string(1, open->kind) + "'";
    diags.Error(open->range, "expected " + closer + " to close " + what + " opened here");
    reportedUnclosed = true;
    return true;
}

void ParseContext::Abandoned() {
    // Bison stays quiet about an error at end of file shortly after another one; but if the
    // parse was abandoned there with something still open, that is worth saying.
    if (lexer.EndedByError() || diags.ShouldStop()) return;
    ReportUnclosed();
}

template <typename T>
void ParseContext::CheckDepth(Node<T>& node, support::SourceRange range) {
    ++node.depth;
    bool tooDeep = node.depth > maxDepth;
    bool tooManyVectors = node.vectors > limits.maxNesting;
    if (!tooDeep && !tooManyVectors) return;
    if (!node.poisoned) {
        diags.Error(range, tooManyVectors ? "vectors nested too deeply (the limit is " +
                                                std::to_string(limits.maxNesting) + ")"
                                          : "expression nested too deeply (the limit is " +
                                                std::to_string(maxDepth) + " levels)");
    }
    // Replace the subtree by a placeholder: what is dropped is at most maxDepth deep, so its
    // destruction is bounded, and the placeholder restarts the count.
    T placeholder{};
    if constexpr (std::is_same_v<T, ExprPtr>) {
        placeholder = std::make_unique<Expr>();
        placeholder->range = range;
    } else if constexpr (std::is_same_v<T, ItemPtr>) {
        placeholder = std::make_unique<Item>();
        placeholder->kind = Item::Kind::Expr;
        placeholder->range = range;
        placeholder->expr = std::make_unique<Expr>();
        placeholder->expr->range = range;
    }
    node.value = std::move(placeholder);
    node.depth = 1;
    node.vectors = 0;
    node.poisoned = true;
}

ExprNode ParseContext::Number(double value, Location loc) {
    ExprNode node;
    node.value = std::make_unique<Expr>();
    node.value->kind = Expr::Kind::Number;
    node.value->number = value;
    node.value->range = Range(loc);
    node.depth = 1;
    return node;
}

ExprNode ParseContext::Leaf(Expr::Kind kind, std::string text, Location loc) {
    ExprNode node = Number(0.0, loc);
    node.value->kind = kind;
    node.value->text = std::move(text);
    return node;
}

namespace {

ExprNode NewExpr(Expr::Kind kind, support::SourceRange range) {
    ExprNode node;
    node.value = std::make_unique<Expr>();
    node.value->kind = kind;
    node.value->range = range;
    return node;
}

void AddArg(ExprNode& parent, ExprNode child) {
    parent.Absorb(child);
    parent.value->args.push_back(std::move(child.value));
}

}  // namespace

ExprNode ParseContext::Unary(UnaryOp op, ExprNode operand, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Unary, Range(loc));
    node.value->unaryOp = op;
    AddArg(node, std::move(operand));
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Binary(BinaryOp op, ExprNode left, ExprNode right, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Binary, Range(loc));
    node.value->binaryOp = op;
    AddArg(node, std::move(left));
    AddArg(node, std::move(right));
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Ternary(ExprNode cond, ExprNode yes, ExprNode no, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Ternary, Range(loc));
    AddArg(node, std::move(cond));
    AddArg(node, std::move(yes));
    AddArg(node, std::move(no));
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Call(std::string name, Location nameLoc, ExprList args, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Call, Range(loc));
    node.value->text = std::move(name);
    node.value->nameRange = Range(nameLoc);
    node.Absorb(args);
    node.value->args = std::move(args.value);
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Member(ExprNode object, std::string member, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Member, Range(loc));
    node.value->text = std::move(member);
    AddArg(node, std::move(object));
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Index(ExprNode object, ExprNode index, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Index, Range(loc));
    AddArg(node, std::move(object));
    AddArg(node, std::move(index));
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Vector(ExprList components, Location loc) {
    // No arity check here: `matrix <...>` takes 12 components and `poly` many more; the
    // interpreter knows what each use needs.
    ExprNode node = NewExpr(Expr::Kind::Vector, Range(loc));
    node.Absorb(components);
    node.value->args = std::move(components.value);
    ++node.vectors;
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Colour(ColourList parts, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Colour, Range(loc));
    node.Absorb(parts);
    node.value->colour = std::move(parts.value);
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Block(Expr::Kind kind, std::string name, Location nameLoc, BodyNode body,
                             Location loc) {
    ExprNode node = NewExpr(kind, Range(loc));
    node.value->text = std::move(name);
    node.value->nameRange = Range(nameLoc);
    node.Absorb(body);
    node.value->body = std::move(body.value);
    CheckDepth(node, Range(loc));
    return node;
}

ExprNode ParseContext::Array(ExprList dims, std::optional<BodyNode> init, Location loc) {
    ExprNode node = NewExpr(Expr::Kind::Array, Range(loc));
    node.value->text = "array";
    node.Absorb(dims);
    node.value->args = std::move(dims.value);
    if (init) {
        node.Absorb(*init);
        node.value->body = std::move(init->value);
    }
    CheckDepth(node, Range(loc));
    return node;
}

void ParseContext::AddArgs(ExprNode& block, ExprList args) {
    block.Absorb(args);
    block.value->args = std::move(args.value);
}

ExprList ParseContext::List(ExprList list, ExprNode next) {
    list.Absorb(next);
    list.value.push_back(std::move(next.value));
    return list;
}

ColourList ParseContext::Colours(ColourList list, ColourPart part, Location partLoc,
                                 ExprNode value) {
    list.Absorb(value);
    list.value.push_back({part, std::move(value.value), Range(partLoc)});
    return list;
}

ItemNode ParseContext::Keyword(std::string word, Location loc) {
    ItemNode node;
    node.value = std::make_unique<Item>();
    node.value->kind = Item::Kind::Keyword;
    node.value->name = std::move(word);
    node.value->range = Range(loc);
    node.value->nameRange = Range(loc);
    node.depth = 1;
    return node;
}

ItemNode ParseContext::FromExpr(ExprNode expr) {
    ItemNode node;
    node.value = std::make_unique<Item>();
    node.value->kind = Item::Kind::Expr;
    node.value->range = expr.value->range;
    node.Absorb(expr);
    node.value->expr = std::move(expr.value);
    CheckDepth(node, node.value->range);
    return node;
}

ItemNode ParseContext::Directive(Item::Kind kind, Location loc) {
    ItemNode node;
    node.value = std::make_unique<Item>();
    node.value->kind = kind;
    node.value->range = Range(loc);
    return node;
}

void ParseContext::SetName(ItemNode& item, std::string name, Location loc) {
    item.value->name = std::move(name);
    item.value->nameRange = Range(loc);
}

void ParseContext::SetExpr(ItemNode& item, ExprNode expr) {
    item.Absorb(expr);
    item.value->expr = std::move(expr.value);
}

void ParseContext::AddExpr(ItemNode& item, ExprNode expr) {
    item.Absorb(expr);
    item.value->exprs.push_back(std::move(expr.value));
}

void ParseContext::AddExprs(ItemNode& item, ExprList exprs) {
    item.Absorb(exprs);
    for (ExprPtr& e : exprs.value) item.value->exprs.push_back(std::move(e));
}

void ParseContext::SetBody(ItemNode& item, BodyNode body) {
    item.Absorb(body);
    item.value->body = std::move(body.value);
}

void ParseContext::SetElse(ItemNode& item, BodyNode body) {
    item.Absorb(body);
    item.value->elseBody = std::move(body.value);
    item.value->hasElse = true;
}

void ParseContext::SetBranches(ItemNode& item, BranchList branches) {
    item.Absorb(branches);
    item.value->branches = std::move(branches.value);
}

BranchList ParseContext::AddBranch(BranchList list, Branch::Kind kind, Location loc,
                                   std::vector<ExprNode> exprs, BodyNode body) {
    Branch branch;
    branch.kind = kind;
    branch.range = Range(loc);
    for (ExprNode& e : exprs) {
        list.Absorb(e);
        branch.exprs.push_back(std::move(e.value));
    }
    list.Absorb(body);
    branch.body = std::move(body.value);
    list.value.push_back(std::move(branch));
    return list;
}

ItemNode ParseContext::Finish(ItemNode item) {
    if (item.value) CheckDepth(item, item.value->range);
    return item;
}

// A null item is one that error recovery dropped.
BodyNode ParseContext::Append(BodyNode body, ItemNode item) {
    if (!item.value) return body;
    body.Absorb(item);
    body.value.push_back(std::move(*item.value));
    return body;
}

void ParseContext::AddTopLevel(ItemNode item) {
    if (item.value) out.items.push_back(std::move(*item.value));
}

std::unique_ptr<File> Parse(const support::SourceManager& sources, support::FileId file,
                            support::Diagnostics& diags, const ParseLimits& limits) {
    auto result = std::make_unique<File>();
    result->id = file;
    // Bison's tables are fine with any input, but nothing may escape this stage: an
    // allocation failure or a bug surfaces as a diagnostic, not an exception.
    try {
        ParseContext ctx(sources, file, diags, limits, *result);
        BisonParser parser(ctx);
        if (parser.parse() != 0) ctx.Abandoned();
    } catch (const std::exception& e) {
        diags.Error({file, 0, 0}, std::string("internal parser error: ") + e.what());
    }
    return result;
}

}  // namespace snell::grammar
