// The scene language grammar (bison 3.8, lalr1.cc). Generated into the build tree only.
//
// The grammar is generic: a body is a flat list of items (bare keywords, expressions, blocks,
// directives); which keyword takes which arguments is the interpreter's business. Items may
// be juxtaposed (`sphere { <0,0,0> 1 }`, `checker color Red color Blue`), which makes every
// token that can both continue an expression and start a new item ambiguous. POV-Ray is greedy
// there and so are we: the expression continues. That is encoded with precedence, not with
// %expect: the rules that end an expression at item level carry %prec JUXT (the lowest level),
// so any operator-like lookahead wins the shift. The ambiguous lookaheads are:
//   '-' '+'      `<0,0,0> -1` is one binary expression
//   '<'          `#declare B = a <b` is a comparison (but see the exception below)
//   '('          `f (1)` is a call
//   '['          `A [1]` indexes A (a map entry `[...]` after an identifier needs a comma)
//   '{'          in an array initialiser, `A {...}` is a block named A
//   colour words `rgb 1 filter 0.5` is one colour; `color` always starts a new one
// One exception: an expression standing alone as a body item does not take a '<' after it
// (its rule has precedence ITEM, above the relational operators), because there the '<' starts
// a vector far more often than a comparison: `warp { repeat z offset <0.5,5,0> }` is the
// identifier `offset` followed by a vector, whatever the keyword table says about `offset`.
// Comparisons at item level need parentheses; everywhere else (#declare values, arguments,
// conditions, vector components) '<' after an expression is less-than.
// Vector components use `vexpr`, the same operators without '>' and '>=', so the first
// top-level '>' closes the vector; comparisons inside a vector need parentheses.

%require "3.8"
%language "c++"
%skeleton "lalr1.cc"

%define api.namespace {snell::grammar}
%define api.parser.class {BisonParser}
%define api.token.constructor
%define api.value.type variant
%define api.value.automove
%define api.location.type {snell::grammar::Location}
%define parse.error custom
%define parse.lac full
%locations

%param {ParseContext& ctx}

%code requires {
#include <optional>
#include <string>
#include <vector>

#include "grammar/ast.h"
#include "grammar/location.h"
#include "grammar/parse_nodes.h"

namespace snell::grammar {
class ParseContext;
}
}

%code {
#include "grammar/parse_context.h"

// The lexer is asked for each token with the parser's stack height: right-recursive input
// (`- - - ... 1`, `a ? b : c ? ...`) grows bison's heap-allocated stack without any reduction
// running, so only here can a hostile file be stopped before it eats memory. (The macro is
// expanded inside BisonParser::parse(), where yystack_ is in scope.)
#define yylex(context) (context).NextToken(yystack_.size())

namespace snell::grammar {
namespace {

const char* ColourWordName(ColourPart part) {
    switch (part) {
        case ColourPart::Rgb: return "rgb";
        case ColourPart::Rgbf: return "rgbf";
        case ColourPart::Rgbt: return "rgbt";
        case ColourPart::Rgbft: return "rgbft";
        case ColourPart::Red: return "red";
        case ColourPart::Green: return "green";
        case ColourPart::Blue: return "blue";
        case ColourPart::Filter: return "filter";
        case ColourPart::Transmit: return "transmit";
        case ColourPart::Base: break;
    }
    return "color";
}
}  // namespace
}  // namespace snell::grammar
}

%token END_OF_FILE 0 "end of file"
%token <double> NUMBER "number"
%token <std::string> STRING "string"
%token <std::string> IDENT "identifier"
%token <std::string> KEYWORD "keyword"
%token ARRAY "'array'"
%token COLOR "'color'" RGB "'rgb'" RGBF "'rgbf'" RGBT "'rgbt'" RGBFT "'rgbft'"
       RED "'red'" GREEN "'green'" BLUE "'blue'" FILTER "'filter'" TRANSMIT "'transmit'"
%token DIR_DECLARE "'#declare'" DIR_LOCAL "'#local'" DIR_UNDEF "'#undef'"
       DIR_IF "'#if'" DIR_ELSEIF "'#elseif'" DIR_ELSE "'#else'"
       DIR_IFDEF "'#ifdef'" DIR_IFNDEF "'#ifndef'" DIR_WHILE "'#while'" DIR_FOR "'#for'"
       DIR_SWITCH "'#switch'" DIR_CASE "'#case'" DIR_RANGE "'#range'" DIR_BREAK "'#break'"
       DIR_MACRO "'#macro'" DIR_INCLUDE "'#include'" DIR_VERSION "'#version'"
       DIR_DEBUG "'#debug'" DIR_WARNING "'#warning'" DIR_ERROR "'#error'" DIR_END "'#end'"
       DIR_DEFAULT "'#default'"
%token LBRACE "'{'" RBRACE "'}'" LPAREN "'('" RPAREN "')'" LBRACKET "'['" RBRACKET "']'"
       LT "'<'" GT "'>'" COMMA "','" SEMI "';'" DOT "'.'" QUESTION "'?'" COLON "':'"
       PLUS "'+'" MINUS "'-'" STAR "'*'" SLASH "'/'" EQ "'='" NE "'!='" LE "'<='" GE "'>='"
       NOT "'!'" AND "'&'" OR "'|'"

%type <ExprNode> expr cexpr vexpr unary postfix primary block colour array
%type <ExprList> args arglist vexprs dims indices
%type <ColourList> cparts
%type <ColourPart> cword
%type <std::string> member
%type <BodyNode> items inits init
%type <ItemNode> item directive
%type <BranchList> elseifs cases
%type <std::optional<BodyNode>> elsepart
%type <std::optional<ExprNode>> step
%type <ParamList> params paramlist

%precedence JUXT
%right QUESTION COLON
%left OR
%left AND
%left LT GT LE GE EQ NE
%precedence ITEM
%left PLUS MINUS
%left STAR SLASH
%precedence LPAREN LBRACKET LBRACE RGB RGBF RGBT RGBFT RED GREEN BLUE FILTER TRANSMIT

%start file

%%

// Top-level items go straight into the File as they are reduced, so that everything before
// an unrecoverable error (end of file inside a block) is kept.
file:
  %empty
| file item         { ctx.AddTopLevel($2); }
| file COMMA
| file SEMI
| file error
;

items:
  %empty            { }
| items item        { $$ = ctx.Append($1, $2); }
// `image_map { ... filter all 0.5 }`: a colour word followed by a keyword is not a colour
// part but two bare words.
| items cword KEYWORD {
      $$ = ctx.Append(ctx.Append($1, ctx.Keyword(ColourWordName($2), @2)), ctx.Keyword($3, @3));
  }
| items COMMA       { $$ = $1; }
| items SEMI        { $$ = $1; }
| items error       { $$ = $1; }
;

item:
  KEYWORD                       { $$ = ctx.Keyword($1, @1); }
| cexpr %prec ITEM              { $$ = ctx.FromExpr($1); }
| colour                        { $$ = ctx.FromExpr($1); }
| block                         { $$ = ctx.FromExpr($1); }
| array                         { $$ = ctx.FromExpr($1); }
| LBRACKET items RBRACKET       { $$ = ctx.FromExpr(ctx.Block(Expr::Kind::Entry, "", @1, $2, @$)); }
| directive                     { $$ = ctx.Finish($1); }
;

// ---- directives ----------------------------------------------------------------------------

directive:
  DIR_DECLARE IDENT indices EQ expr {
      $$ = ctx.Directive(Item::Kind::Declare, @1);
      ctx.SetName($$, $2, @2);
      ctx.AddExprs($$, $3);
      ctx.SetExpr($$, $5);
  }
| DIR_LOCAL IDENT indices EQ expr {
      $$ = ctx.Directive(Item::Kind::Declare, @1);
      $$.value->isLocal = true;
      ctx.SetName($$, $2, @2);
      ctx.AddExprs($$, $3);
      ctx.SetExpr($$, $5);
  }
| DIR_UNDEF IDENT {
      $$ = ctx.Directive(Item::Kind::Undef, @1);
      ctx.SetName($$, $2, @2);
  }
| DIR_IF LPAREN expr RPAREN items elseifs elsepart DIR_END {
      $$ = ctx.Directive(Item::Kind::If, @1);
      std::vector<ExprNode> cond;
      cond.push_back($3);
      BranchList branches = ctx.AddBranch({}, Branch::Kind::If, @1, std::move(cond), $5);
      BranchList more = $6;
      branches.Absorb(more);
      for (Branch& b : more.value) branches.value.push_back(std::move(b));
      ctx.SetBranches($$, std::move(branches));
      std::optional<BodyNode> otherwise = $7;
      if (otherwise) ctx.SetElse($$, std::move(*otherwise));
  }
| DIR_IFDEF LPAREN IDENT indices RPAREN items elsepart DIR_END {
      $$ = ctx.Directive(Item::Kind::Ifdef, @1);
      ctx.SetName($$, $3, @3);
      ctx.AddExprs($$, $4);
      ctx.SetBody($$, $6);
      std::optional<BodyNode> otherwise = $7;
      if (otherwise) ctx.SetElse($$, std::move(*otherwise));
  }
| DIR_IFNDEF LPAREN IDENT indices RPAREN items elsepart DIR_END {
      $$ = ctx.Directive(Item::Kind::Ifndef, @1);
      ctx.SetName($$, $3, @3);
      ctx.AddExprs($$, $4);
      ctx.SetBody($$, $6);
      std::optional<BodyNode> otherwise = $7;
      if (otherwise) ctx.SetElse($$, std::move(*otherwise));
  }
| DIR_WHILE LPAREN expr RPAREN items DIR_END {
      $$ = ctx.Directive(Item::Kind::While, @1);
      ctx.SetExpr($$, $3);
      ctx.SetBody($$, $5);
  }
| DIR_FOR LPAREN IDENT COMMA expr COMMA expr step RPAREN items DIR_END {
      $$ = ctx.Directive(Item::Kind::For, @1);
      ctx.SetName($$, $3, @3);
      ctx.AddExpr($$, $5);
      ctx.AddExpr($$, $7);
      std::optional<ExprNode> stride = $8;
      if (stride) ctx.AddExpr($$, std::move(*stride));
      ctx.SetBody($$, $10);
  }
| DIR_SWITCH LPAREN expr RPAREN cases elsepart DIR_END {
      $$ = ctx.Directive(Item::Kind::Switch, @1);
      ctx.SetExpr($$, $3);
      ctx.SetBranches($$, $5);
      std::optional<BodyNode> otherwise = $6;
      if (otherwise) ctx.SetElse($$, std::move(*otherwise));
  }
| DIR_BREAK                     { $$ = ctx.Directive(Item::Kind::Break, @1); }
// A broken directive head (`#if (1` then a newline) is reported once; the body is still
// parsed so that its #end does not cascade, and the directive is dropped.
| DIR_IF error items elseifs elsepart DIR_END { }
| DIR_IFDEF error items elsepart DIR_END { }
| DIR_IFNDEF error items elsepart DIR_END { }
| DIR_WHILE error items DIR_END { }
| DIR_FOR error items DIR_END   { }
| DIR_SWITCH error cases elsepart DIR_END { }
| DIR_MACRO error items DIR_END { }
| DIR_DEFAULT LBRACE items RBRACE {
      $$ = ctx.Directive(Item::Kind::Default, @1);
      ctx.SetBody($$, $3);
  }
| DIR_MACRO IDENT LPAREN params RPAREN items DIR_END {
      $$ = ctx.Directive(Item::Kind::Macro, @1);
      ctx.SetName($$, $2, @2);
      $$.value->params = $4;
      ctx.SetBody($$, $6);
  }
| DIR_INCLUDE expr              { $$ = ctx.Directive(Item::Kind::Include, @1); ctx.SetExpr($$, $2); }
| DIR_VERSION expr              { $$ = ctx.Directive(Item::Kind::Version, @1); ctx.SetExpr($$, $2); }
| DIR_DEBUG expr                { $$ = ctx.Directive(Item::Kind::Debug, @1); ctx.SetExpr($$, $2); }
| DIR_WARNING expr              { $$ = ctx.Directive(Item::Kind::Warning, @1); ctx.SetExpr($$, $2); }
| DIR_ERROR expr                { $$ = ctx.Directive(Item::Kind::Error, @1); ctx.SetExpr($$, $2); }
;

indices:
  %empty                        { }
| indices LBRACKET expr RBRACKET { $$ = ctx.List($1, $3); }
;

elseifs:
  %empty                        { }
| elseifs DIR_ELSEIF LPAREN expr RPAREN items {
      std::vector<ExprNode> cond;
      cond.push_back($4);
      $$ = ctx.AddBranch($1, Branch::Kind::If, @2, std::move(cond), $6);
  }
| elseifs DIR_ELSEIF error items { $$ = $1; }
;

elsepart:
  %empty                        { }
| DIR_ELSE items                { $$ = $2; }
;

step:
  %empty                        { }
| COMMA expr                    { $$ = $2; }
;

cases:
  %empty                        { }
| cases DIR_CASE LPAREN expr RPAREN items {
      std::vector<ExprNode> value;
      value.push_back($4);
      $$ = ctx.AddBranch($1, Branch::Kind::Case, @2, std::move(value), $6);
  }
| cases DIR_RANGE LPAREN expr COMMA expr RPAREN items {
      std::vector<ExprNode> bounds;
      bounds.push_back($4);
      bounds.push_back($6);
      $$ = ctx.AddBranch($1, Branch::Kind::Range, @2, std::move(bounds), $8);
  }
| cases DIR_CASE error items    { $$ = $1; }
| cases DIR_RANGE error items   { $$ = $1; }
;

params:
  %empty                        { }
| paramlist                     { $$ = $1; }
;

paramlist:
  IDENT                         { $$.push_back({$1, ctx.Range(@1)}); }
| paramlist COMMA IDENT         { $$ = $1; $$.push_back({$3, ctx.Range(@3)}); }
;

// ---- expressions ---------------------------------------------------------------------------

// A full expression: arithmetic, a colour, a block or an array. Colours, blocks and arrays
// are not operands: `rgb 1 + 2` is rgb(1+2), and `pigment {...} <1,0,0>` is a block followed
// by a vector, not a comparison. Parenthesise one to compute with it.
expr:
  cexpr %prec JUXT              { $$ = $1; }
| colour                        { $$ = $1; }
| block                         { $$ = $1; }
| array                         { $$ = $1; }
;

cexpr:
  unary                         { $$ = $1; }
| cexpr QUESTION expr COLON cexpr { $$ = ctx.Ternary($1, $3, $5, @$); }
| cexpr OR cexpr                { $$ = ctx.Binary(BinaryOp::Or, $1, $3, @$); }
| cexpr AND cexpr               { $$ = ctx.Binary(BinaryOp::And, $1, $3, @$); }
| cexpr LT cexpr                { $$ = ctx.Binary(BinaryOp::Less, $1, $3, @$); }
| cexpr LE cexpr                { $$ = ctx.Binary(BinaryOp::LessEqual, $1, $3, @$); }
| cexpr GT cexpr                { $$ = ctx.Binary(BinaryOp::Greater, $1, $3, @$); }
| cexpr GE cexpr                { $$ = ctx.Binary(BinaryOp::GreaterEqual, $1, $3, @$); }
| cexpr EQ cexpr                { $$ = ctx.Binary(BinaryOp::Equal, $1, $3, @$); }
| cexpr NE cexpr                { $$ = ctx.Binary(BinaryOp::NotEqual, $1, $3, @$); }
| cexpr PLUS cexpr              { $$ = ctx.Binary(BinaryOp::Add, $1, $3, @$); }
| cexpr MINUS cexpr             { $$ = ctx.Binary(BinaryOp::Sub, $1, $3, @$); }
| cexpr STAR cexpr              { $$ = ctx.Binary(BinaryOp::Mul, $1, $3, @$); }
| cexpr SLASH cexpr             { $$ = ctx.Binary(BinaryOp::Div, $1, $3, @$); }
;

// A vector component: as cexpr but without '>' and '>=' (they close the vector).
vexpr:
  unary                         { $$ = $1; }
| vexpr QUESTION expr COLON vexpr { $$ = ctx.Ternary($1, $3, $5, @$); }
| vexpr OR vexpr                { $$ = ctx.Binary(BinaryOp::Or, $1, $3, @$); }
| vexpr AND vexpr               { $$ = ctx.Binary(BinaryOp::And, $1, $3, @$); }
| vexpr LT vexpr                { $$ = ctx.Binary(BinaryOp::Less, $1, $3, @$); }
| vexpr LE vexpr                { $$ = ctx.Binary(BinaryOp::LessEqual, $1, $3, @$); }
| vexpr EQ vexpr                { $$ = ctx.Binary(BinaryOp::Equal, $1, $3, @$); }
| vexpr NE vexpr                { $$ = ctx.Binary(BinaryOp::NotEqual, $1, $3, @$); }
| vexpr PLUS vexpr              { $$ = ctx.Binary(BinaryOp::Add, $1, $3, @$); }
| vexpr MINUS vexpr             { $$ = ctx.Binary(BinaryOp::Sub, $1, $3, @$); }
| vexpr STAR vexpr              { $$ = ctx.Binary(BinaryOp::Mul, $1, $3, @$); }
| vexpr SLASH vexpr             { $$ = ctx.Binary(BinaryOp::Div, $1, $3, @$); }
;

unary:
  postfix %prec JUXT            { $$ = $1; }
| MINUS unary                   { $$ = ctx.Unary(UnaryOp::Negate, $2, @$); }
| PLUS unary                    { $$ = ctx.Unary(UnaryOp::Plus, $2, @$); }
| NOT unary                     { $$ = ctx.Unary(UnaryOp::Not, $2, @$); }
;

postfix:
  primary                       { $$ = $1; }
| postfix DOT member            { $$ = ctx.Member($1, $3, @$); }
| postfix LBRACKET expr RBRACKET { $$ = ctx.Index($1, $3, @$); }
;

member:
  IDENT                         { $$ = $1; }
| RED                           { $$ = "red"; }
| GREEN                         { $$ = "green"; }
| BLUE                          { $$ = "blue"; }
| FILTER                        { $$ = "filter"; }
| TRANSMIT                      { $$ = "transmit"; }
;

primary:
  NUMBER                        { $$ = ctx.Number($1, @1); }
| STRING                        { $$ = ctx.Leaf(Expr::Kind::String, $1, @1); }
| IDENT %prec JUXT              { $$ = ctx.Leaf(Expr::Kind::Ident, $1, @1); }
| IDENT LPAREN args RPAREN %prec JUXT { $$ = ctx.Call($1, @1, $3, @$); }
| LPAREN expr RPAREN            { $$ = $2; $$.value->range = ctx.Range(@$); }
| LT vexprs GT                  { $$ = ctx.Vector($2, @$); }
;

block:
  KEYWORD LBRACE items RBRACE   { $$ = ctx.Block(Expr::Kind::Block, $1, @1, $3, @$); }
| IDENT LBRACE items RBRACE     { $$ = ctx.Block(Expr::Kind::Block, $1, @1, $3, @$); }
| IDENT LPAREN args RPAREN LBRACE items RBRACE {
      $$ = ctx.Block(Expr::Kind::Block, $1, @1, $6, @$);
      ctx.AddArgs($$, $3);
  }
;

array:
  ARRAY dims %prec JUXT         { $$ = ctx.Array($2, std::nullopt, @$); }
| ARRAY dims init               { $$ = ctx.Array($2, $3, @$); }
;

dims:
  LBRACKET expr RBRACKET        { $$ = ctx.List({}, $2); }
| dims LBRACKET expr RBRACKET   { $$ = ctx.List($1, $3); }
;

// An array initialiser: elements separated by commas, nested braces for more dimensions.
init:
  LBRACE inits RBRACE           { $$ = $2; }
;

inits:
  %empty                        { }
| inits expr                    { $$ = ctx.Append($1, ctx.FromExpr($2)); }
| inits init                    {
      $$ = ctx.Append($1, ctx.FromExpr(ctx.Block(Expr::Kind::List, "", @2, $2, @2)));
  }
| inits COMMA                   { $$ = $1; }
;

args:
  %empty                        { }
| arglist                       { $$ = $1; }
;

arglist:
  expr                          { $$ = ctx.List({}, $1); }
| arglist COMMA expr            { $$ = ctx.List($1, $3); }
;

// POV-Ray makes the commas optional (`< -1 0 0 >`); a component that could continue the
// previous one does (`<1 -1>` has one component), as everywhere else.
vexprs:
  vexpr %prec JUXT              { $$ = ctx.List({}, $1); }
| vexprs COMMA vexpr %prec JUXT { $$ = ctx.List($1, $3); }
| vexprs vexpr %prec JUXT       { $$ = ctx.List($1, $2); }
;

// `color Red filter 0.5`, `rgb <1,0,0>`, `color red 1 green 0.5`. Each part's value is a cexpr,
// so it stops at the next colour word; `color` always begins a new colour.
colour:
  cparts %prec JUXT             { $$ = ctx.Colour($1, @$); }
| COLOR cparts %prec JUXT       { $$ = ctx.Colour($2, @$); }
| COLOR cexpr %prec JUXT        {
      $$ = ctx.Colour(ctx.Colours({}, ColourPart::Base, @2, $2), @$);
  }
| COLOR cexpr cparts %prec JUXT {
      ColourList parts = ctx.Colours({}, ColourPart::Base, @2, $2);
      ColourList rest = $3;
      parts.Absorb(rest);
      for (ColourItem& c : rest.value) parts.value.push_back(std::move(c));
      $$ = ctx.Colour(std::move(parts), @$);
  }
;

cparts:
  cword cexpr %prec JUXT        { $$ = ctx.Colours({}, $1, @1, $2); }
| cparts cword cexpr %prec JUXT { $$ = ctx.Colours($1, $2, @2, $3); }
;

cword:
  RGB                           { $$ = ColourPart::Rgb; }
| RGBF                          { $$ = ColourPart::Rgbf; }
| RGBT                          { $$ = ColourPart::Rgbt; }
| RGBFT                         { $$ = ColourPart::Rgbft; }
| RED                           { $$ = ColourPart::Red; }
| GREEN                         { $$ = ColourPart::Green; }
| BLUE                          { $$ = ColourPart::Blue; }
| FILTER                        { $$ = ColourPart::Filter; }
| TRANSMIT                      { $$ = ColourPart::Transmit; }
;

%%

namespace snell::grammar {

void BisonParser::error(const location_type& loc, const std::string& message) {
    ctx.diags.Error(ctx.Range(loc), message);
}

// Builds "unexpected X, expected Y or Z" from what bison knows; ParseContext decides how to
// word it (expression starters are summarised as "an expression").
void BisonParser::report_syntax_error(const context& yyctx) const {
    symbol_kind_type expected[64];
    int count = yyctx.expected_tokens(expected, 64);
    std::vector<std::string> names;
    for (int i = 0; i < count; ++i) names.emplace_back(symbol_name(expected[i]));
    symbol_kind_type got = yyctx.token();
    std::string unexpected = got == symbol_kind::S_YYEMPTY ? "" : symbol_name(got);
    ctx.SyntaxError(yyctx.location(), unexpected, names, got == symbol_kind::S_YYEOF);
}

}  // namespace snell::grammar
