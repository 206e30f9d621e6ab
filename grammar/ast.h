#pragma once

#include <memory>
#include <string>
#include <vector>

#include "support/source.h"

/// The immutable syntax tree the parser produces and the interpreter walks.
///
/// The grammar is generic where the language is regular: a block is `KEYWORD '{' body '}'`
/// whatever the keyword, and a body is a flat list of items (bare keywords, expressions,
/// blocks, directives). Which keyword takes which arguments is decided by the interpreter's
/// keyword registry, not by one grammar rule per primitive. So `translate <1,0,0>` in a body
/// is two items: Keyword "translate", then Expr <1,0,0>; `sphere { <0,0,0>, 1 }` is an Expr of
/// kind Block holding two Expr items.
namespace snell::grammar {

struct Expr;
struct Item;
using ExprPtr = std::unique_ptr<Expr>;
using Body = std::vector<Item>;

enum class UnaryOp { Negate, Plus, Not };
enum class BinaryOp { Add, Sub, Mul, Div, Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual,
                      And, Or };

/// The parts of a colour expression: `color red 1 green 0.5`, `rgbf <1,1,1,0.9>`,
/// `color Red filter 0.5` (Base holds `Red`).
enum class ColourPart { Base, Rgb, Rgbf, Rgbt, Rgbft, Red, Green, Blue, Filter, Transmit };

struct ColourItem {
    ColourPart part;
    ExprPtr value;
    support::SourceRange range;  ///< the keyword (or the base expression)
};

struct Expr {
    enum class Kind {
        Number,   ///< number
        String,   ///< text (escapes already resolved)
        Ident,    ///< text = name (user identifier or built-in constant such as pi, x, on)
        Vector,   ///< <args...>, usually 2 to 5 components (matrix: 12; the parser does not check)
        Unary,    ///< unaryOp args[0]
        Binary,   ///< args[0] binaryOp args[1]
        Ternary,  ///< args[0] ? args[1] : args[2]
        Call,     ///< text(args...): built-in function or macro; nameRange = the name
        Member,   ///< args[0] . text   (x y z t u v red green blue filter transmit gray)
        Colour,   ///< colour: the items, in order
        Block,    ///< text { body }: object, texture, pigment, ...; nameRange = the keyword;
                  ///< args = the parameters of `function(x, y) { ... }` (grammar addition)
        // Added by the grammar stage (not in the first contract):
        Index,    ///< args[0] [ args[1] ]: array element
        Entry,    ///< [ body ]: an entry of color_map, pigment_map, ... (a body item)
        Array,    ///< array[args...] { body }: dimensions; body = initialisers (may be empty)
        List,     ///< { body }: a nested array initialiser (inside Array bodies only)
    };

    Kind kind = Kind::Number;
    support::SourceRange range;  ///< the whole expression
    double number = 0.0;
    std::string text;
    UnaryOp unaryOp = UnaryOp::Negate;
    BinaryOp binaryOp = BinaryOp::Add;
    std::vector<ExprPtr> args;
    std::vector<ColourItem> colour;
    std::vector<Item> body;
    support::SourceRange nameRange;
    /// Height of the tree below and including this node (bounded by ParseLimits::maxDepth).
    int depth = 1;
    /// Set by live parsing (the interpreter's engine): for an Ident, the value the name had when
    /// it was read; for a block built live, the block's value. Opaque to the grammar.
    std::shared_ptr<const void> bound;
};

/// One arm of #if/#elseif or one #case/#range/#else of a #switch.
struct Branch {
    enum class Kind { If, Case, Range, Else };
    Kind kind = Kind::If;
    std::vector<ExprPtr> exprs;  ///< If/Case: the condition or value; Range: low, high
    Body body;
    support::SourceRange range;  ///< the directive
};

struct MacroParam {
    std::string name;
    support::SourceRange range;
    bool optional = false;  ///< `#macro M(A, optional B)`: may be left out by the caller
};

/// A body item or a statement: everything that can stand at top level or inside a block.
struct Item {
    enum class Kind {
        Keyword,  ///< bare keyword: name (`translate`, `no_shadow`, `checker`, `on`...)
        Expr,     ///< expr: an expression, a block, a macro call
        Declare,  ///< #declare / #local name = expr   (isLocal); exprs = indices of name[i][j]
        Undef,    ///< #undef name
        If,       ///< branches (Kind::If...), elseBody
        Ifdef,    ///< #ifdef (name) body #else elseBody #end; exprs = indices of name[i]
        Ifndef,   ///< #ifndef (name) body #else elseBody #end; exprs = indices of name[i]
        While,    ///< #while (expr) body #end
        For,      ///< #for (name, exprs[0], exprs[1] [, exprs[2]]) body #end
        Switch,   ///< #switch (expr) branches (Case/Range/Else) #end
        Break,    ///< #break
        Macro,    ///< #macro name(params) body #end
        Include,  ///< #include expr
        Version,  ///< #version expr
        Debug,    ///< #debug expr
        Warning,  ///< #warning expr
        Error,    ///< #error expr
        Default,  ///< #default { body }   (grammar addition)
    };

    Kind kind = Kind::Keyword;
    support::SourceRange range;      ///< the whole item (for directives: the directive word)
    std::string name;
    support::SourceRange nameRange;  ///< the identifier or keyword
    bool isLocal = false;
    ExprPtr expr;
    std::vector<ExprPtr> exprs;
    std::vector<Branch> branches;
    std::vector<MacroParam> params;
    Body body;
    Body elseBody;
    bool hasElse = false;
};

/// A parsed file: its top-level items. Kept alive as long as any macro defined in it may run.
struct File {
    support::FileId id = 0;
    Body items;
};

}  // namespace snell::grammar
