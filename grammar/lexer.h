#pragma once

#include "grammar/token.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// Internal to the grammar stage: the re2c scanner behind LexFile().
namespace snell::grammar {

/// A bracket or block directive the lexer has seen open and not yet close, lexically (it gives
/// "opened here" locations and bounds the nesting before a parser's stack can grow).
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
          const ParseLimits& limits, std::deque<std::string>& strings);

    /// The next token; End forever once the text (or the error budget) is exhausted.
    Token Next();

    /// True when lexing ended because of an error that makes further syntax errors noise
    /// (nesting limit, unterminated comment, error limit, binary file).
    bool EndedByError() const { return endedByError; }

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

    Token Make(Tok kind, Cursor start) const {
        Token t;
        t.kind = kind;
        t.range = Range(start, cursor);
        return t;
    }
    Token MakeText(Tok kind, Cursor start, std::string text) {
        Token t = Make(kind, start);
        strings.push_back(std::move(text));
        t.text = strings.back();
        return t;
    }
    std::uint32_t Offset(Cursor p) const { return static_cast<std::uint32_t>(p - base); }
    support::SourceRange Range(Cursor from, Cursor to) const {
        return {file, Offset(from), Offset(to)};
    }

    support::FileId file;
    support::Diagnostics& diags;
    const ParseLimits& limits;
    std::deque<std::string>& strings;
    Cursor base = nullptr;
    Cursor cursor = nullptr;
    Cursor limit = nullptr;
    Cursor marker = nullptr;
    std::vector<OpenBracket> open;
    std::string_view lastWord;  ///< the previous token if it was a word, for naming brackets
    bool done = false;
    bool endedByError = false;
    int escapeWarnings = 0;
    static constexpr int kMaxEscapeWarnings = 10;
};

}  // namespace snell::grammar
