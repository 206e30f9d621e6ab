#pragma once

#include "grammar/parser.h"
#include "grammar/token.h"
#include "interpreter/symbols.h"
#include "interpreter/value.h"

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

/// The directive engine: POV-Ray's token-level semantics. It replays the tokens of files
/// (lexed once), macro bodies and loop bodies, runs directives as the token stream reaches
/// them, marks each identifier with the value it has at that moment, and hands the rest to the
/// parser and the builders. A branch, a loop body or a macro may therefore open a block it
/// does not close, or be part of an expression (shapes.inc's `#if (M) merge { #else union {
/// #end`, `Sum(1, 2) * 3` with `#macro Sum(A, B) A + B #end` is 7). Untaken branches are
/// skipped token by token and never parsed.
namespace snell::interp {

class Interp;

/// A `#macro`: its parameters and the token range of its body in the file that defines it.
struct MacroDef {
    std::string name;
    std::vector<grammar::MacroParam> params;
    std::shared_ptr<const grammar::TokenFile> file;
    std::uint32_t begin = 0;  ///< first body token
    std::uint32_t end = 0;    ///< the body's #end
    support::SourceRange nameRange;
};

class Engine : public grammar::TokenSource {
  public:
    explicit Engine(Interp& in);
    ~Engine() override;

    const grammar::Token& Peek() override;
    grammar::Token Take() override;
    void Unget(grammar::Token t) override;
    bool Live() const override { return true; }
    bool ExpandMacro(grammar::Parser& parser) override;
    grammar::ExprPtr BlockValue(grammar::Parser& parser, grammar::Token name) override;
    bool IsCallable(const grammar::Token& ident) override;
    const grammar::Token& PeekOperator() override;

    enum class FrameKind : std::uint8_t { Main, Include, Macro };
    /// Starts reading `file` (the main file, a --declare buffer, or an include file).
    void PushFile(std::shared_ptr<const grammar::TokenFile> file, FrameKind kind);
    /// The value an identifier token carries (null when the name was not defined).
    static const Value* BoundValue(const grammar::Token& t) {
        return static_cast<const Value*>(t.bound.get());
    }
    static const Value* BoundValue(const grammar::Expr& e) {
        return static_cast<const Value*>(e.bound.get());
    }
    /// A value expression standing for an already-built value (a block read live).
    static grammar::ExprPtr ValueExpr(Value v, std::string name, support::SourceRange range);

    grammar::Parser parser;

  private:
    friend class Interp;
    /// A #if/#while/#for/#switch being run in a frame.
    struct Cond {
        enum class Kind : std::uint8_t { If, While, For, Switch };
        Kind kind = Kind::If;
        std::uint32_t start = 0;  ///< While: the '(' of the condition; For: the first body token
        SymbolId var = 0;         ///< For
        double end = 0.0, step = 0.0;
        support::SourceRange at;  ///< the directive
        bool inElse = false;      ///< If: its #else branch is running
        bool outermost = false;   ///< While/For: no other loop was open when it began
    };
    struct Frame {
        FrameKind kind = FrameKind::Main;
        std::shared_ptr<const grammar::TokenFile> file;
        std::uint32_t index = 0;
        std::uint32_t end = 0;  ///< one past the last token to read (a macro body's #end)
        std::vector<Cond> conds;
        std::shared_ptr<const MacroDef> macro;
        SymbolId* ids = nullptr;  ///< the file's identifier ids (IdsOf), one slot per token
    };
    /// Symbol ids of a file's identifier tokens, interned on first use: a macro body read a
    /// million times hashes its names once. Keyed by FileId (never reused).
    static constexpr SymbolId kNoId = 0xFFFFFFFFu;
    SymbolId* IdsOf(const grammar::TokenFile& file);
    std::unordered_map<support::FileId, std::vector<SymbolId>> idCaches;

    /// Makes `current` the next token that is not a directive, running directives. With
    /// `stopAtDirective`, stops (returns false) instead of running a directive or leaving a
    /// frame: the end of a directive's value is there.
    bool Fill(bool stopAtDirective);
    /// Puts an unconsumed look-ahead token back into its frame, so the effects of the
    /// directive whose value just ended come before it.
    void Rewind();
    void Bind(grammar::Token& t, SymbolId& slot);
    /// Loops fold their repeated diagnostics (Diagnostics::BeginFold): every loop cond is
    /// pushed by PushLoop and removed by DropConds, wherever it ends.
    void PushLoop(Cond c);
    void DropConds(Frame& f, std::size_t keep);
    int loopsOpen = 0;
    void LeaveFrame();
    void RunDirective(const grammar::Token& d);
    // Directives (directives.cpp).
    void Declare(const grammar::Token& d);
    void If(const grammar::Token& d);
    void Ifdef(const grammar::Token& d);
    void While(const grammar::Token& d);
    void For(const grammar::Token& d);
    void Switch(const grammar::Token& d);
    void End(const grammar::Token& d);
    void Break(const grammar::Token& d);
    void DefineMacro(const grammar::Token& d);
    void Include(const grammar::Token& d);
    void Message(const grammar::Token& d);
    void Version(const grammar::Token& d);
    void Undef(const grammar::Token& d);
    void Default(const grammar::Token& d);
    void FileIo(const grammar::Token& d);
    void Fopen(const grammar::Token& d);
    void Read(const grammar::Token& d);
    void Write(const grammar::Token& d);
    /// Skips raw tokens of the top frame. With `toElse`, stops after an #else, or after an
    /// #elseif whose condition holds, at the same level (returns true: that branch runs);
    /// else after the matching #end (returns false).
    bool SkipBranch(const grammar::Token& opener, bool toElse);
    /// Skips raw tokens to just after the #end that closes `levels` open directives.
    void SkipToEnd(const grammar::Token& opener, int levels, bool afterElse = false);
    bool skippedToElse = false;  ///< set by SkipBranch: it stopped after an #else
    /// In a #switch: skips to the next #case/#range that matches `value` (or #else); false
    /// when the #end came first (consumed).
    bool SkipToCase(const grammar::Token& opener, double value);
    /// Takes the ';' that may end a directive's value (not the one standing for a directive).
    /// True when there was one.
    bool TakeSemicolon();
    /// --pov-strict: POV-Ray 3.7 needs ';' after a float, vector or colour #declare/#local.
    void StrictSemicolon(bool took, const Value& v, const grammar::Token& name);
    /// After an error in a directive: drops the look-ahead and skips raw tokens to the
    /// directive's ';' or the next directive, so its pieces do not come out as items.
    void SkipRestOfDirective();
    /// Raw scan of the top frame for the next directive at the current level (`depth` counts
    /// the block directives opened on the way); null at the end of the frame.
    const grammar::Token* NextDirectiveAtLevel(int& depth);
    double ParseFloatInParens(std::string_view what);
    /// A directive's value (or parenthesised condition) parsed at the read position, or the
    /// tree parsed there before: a macro body or loop reads the same tokens again and again,
    /// and their parse only depends on which names are bound to what kind of value. Reused
    /// when every identifier in the tokens has the kind it had then; its nodes are rebound to
    /// the values now. Only plain expressions are kept (no directive, block, macro, function).
    const grammar::Expr& ParseValueCached(bool parenthesised, std::string_view what,
                                          grammar::ExprPtr& live);
    struct CachedParse {
        std::uint32_t end = 0;  ///< the first token after the value
        grammar::ExprPtr expr;
        std::vector<std::pair<SymbolId, ValueKind>> names;     ///< each identifier token
        std::vector<std::pair<grammar::Expr*, SymbolId>> idents;  ///< nodes to rebind
    };
    /// Keyed by the source file (FileIds are never reused) and the first token's index.
    std::unordered_map<std::uint64_t, CachedParse> parseCache;
    bool CacheParse(CachedParse& entry, std::uint32_t start, std::uint32_t end);
    /// A value for #declare and friends: parsed and evaluated here, with live blocks.
    Value ReadValue();

    Interp& in;
    std::vector<Frame> frames;
    std::vector<grammar::Token> pushed;  ///< Unget stack (top = next)
    grammar::Token current;
    bool hasCurrent = false;
    std::size_t currentFrame = 0;
    std::uint32_t currentIndex = 0;
    /// > 0 while a directive reads its value: there a directive or the end of a frame after a
    /// complete operand (outside brackets) ends the value instead of running.
    int directiveArgs = 0;
    std::size_t argFrameDepth = 0;  ///< frames open when the innermost directive value began
    struct ArgScope;
    /// Where the block whose '{' was just taken ends, if its braces match in this frame.
    support::SourceRange BlockExtent(support::SourceRange name);
    grammar::Token synthetic;  ///< the ';' returned where a directive ends a value
    grammar::Token endToken;
};

}  // namespace snell::interp
