#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "support/diagnostics.h"
#include "support/source.h"

/// Tokens: what the lexer makes of a file, once. Directives act on token streams (POV-Ray's
/// semantics), so a file is lexed into a TokenFile that loops, macro calls and repeated
/// includes replay by index; text is never lexed twice.
namespace snell::grammar {

enum class Tok : std::uint8_t {
    End,        ///< end of the input
    Number,     ///< number
    String,     ///< text = the string with escapes resolved
    Ident,      ///< text = the word (user identifiers and built-ins such as pi, x, sin)
    Keyword,    ///< text = a reserved word that is not an expression (sphere, translate...)
    Array,      ///< 'array'
    Color,      ///< 'color' / 'colour'
    Rgb, Rgbf, Rgbt, Rgbft, Red, Green, Blue, Filter, Transmit,
    Directive,  ///< '#word': dir says which; text = the word
    LBrace, RBrace, LParen, RParen, LBracket, RBracket,
    Lt, Gt, Comma, Semi, Dot, Question, Colon,
    Plus, Minus, Star, Slash, Eq, Ne, Le, Ge, Not, And, Or,
};

enum class Dir : std::uint8_t {
    None, Declare, Local, Undef, If, Elseif, Else, Ifdef, Ifndef, While, For, Switch, Case,
    Range, Break, Macro, Include, Version, Debug, Warning, Error, End, Default,
    Fopen, Fclose, Read, Write,
};

struct Token {
    Tok kind = Tok::End;
    Dir dir = Dir::None;
    support::SourceRange range;
    double number = 0.0;
    std::string_view text;  ///< into the source text or the TokenFile's string pool
    /// Set by a live token source (the interpreter): the value an identifier had when the token
    /// was produced, opaque to the grammar. Null for other tokens and for undefined names.
    std::shared_ptr<const void> bound;

    bool Is(Tok k) const { return kind == k; }
    bool IsDirective(Dir d) const { return kind == Tok::Directive && dir == d; }
};

/// The tokens of one file, lexed once. The last token is always End.
struct TokenFile {
    support::FileId file = 0;
    std::vector<Token> tokens;
    std::deque<std::string> strings;  ///< texts of String tokens (escapes resolved)
    bool ok = true;                   ///< false when lexing reported an error
    /// Lexing stopped early (nesting limit, unterminated comment, binary file): syntax errors
    /// about the missing rest would be noise.
    bool endedByError = false;
};

/// Limits that keep hostile input (deep nesting, huge files) from exhausting the stack.
struct ParseLimits {
    int maxNesting = 256;  ///< blocks, parentheses, vectors, directives nested in each other
    /// Physical depth of the tree (long operator chains such as `- - - x` or `1+1+...+1` count
    /// too). The parser guarantees that no tree is deeper, so code walking it recursively (the
    /// interpreter, the printers, destructors) needs stack for this many levels only.
    int maxDepth = 2048;
};

/// Lexes a whole file. Lexical errors are reported to `diags` (and make `ok` false); the
/// tokens around them are kept.
std::shared_ptr<const TokenFile> LexFile(const support::SourceManager& sources,
                                         support::FileId file, support::Diagnostics& diags,
                                         const ParseLimits& limits = {});

/// How a token kind reads in messages: "'{'", "a number", "an identifier", "'#end'".
std::string TokenName(Tok kind);
/// "'#declare'" etc.
std::string DirectiveName(Dir dir);
/// True for directives that open a block closed by #end.
bool OpensDirectiveBlock(Dir dir);

}  // namespace snell::grammar
