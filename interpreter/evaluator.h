#pragma once

#include "grammar/ast.h"
#include "grammar/token.h"
#include "interpreter/interpreter.h"
#include "interpreter/symbols.h"
#include "interpreter/value.h"
#include "scene/scene.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

/// The evaluator core: expressions, the item stream and the shared state every builder uses
/// (diagnostics, budget, the scene under construction).
///
/// Evaluation model. The engine (engine.h) runs directives and macro calls on the token stream
/// and marks identifiers with their current values. A Stream reads one block body from it
/// and hands its consumer (a block builder) one Token at a time: a bare keyword, a value (an
/// expression parsed and evaluated on the spot, or a nested block built on the spot), or an
/// unknown word. Nothing of a body is kept as a tree, so a union of a million spheres made by
/// a loop never exists as syntax.
namespace snell::interp {

class Registry;
class BlockState;
class Engine;
struct KeywordInfo;
struct MacroDef;

/// Thrown after an error was reported: unwinds the current item, which is then skipped.
struct EvalError {};
/// Thrown when evaluation must stop altogether (budget, #error, too many errors).
struct EvalFatal {};

struct Token {
    enum class Kind : std::uint8_t { End, Keyword, Value, Word };
    Kind kind = Kind::End;
    std::string_view name;  ///< Keyword/Word: the text
    Value value;            ///< Value
    support::SourceRange range;
    const grammar::Expr* source = nullptr;  ///< the expression a Value came from
    std::shared_ptr<const grammar::Expr> owner;  ///< keeps `source` alive (live parsing)

    bool IsValue(ValueKind k) const { return kind == Kind::Value && value.Is(k); }
    bool IsKeyword(std::string_view k) const {
        return (kind == Kind::Keyword || kind == Kind::Word) && name == k;
    }
};

class Interp;

/// The tokens of one block body: read live from the engine up to the closer (`}` of a block,
/// `]` of a map entry, the end of the main file), or from an already parsed body (a function
/// block's items).
class Stream {
  public:
    Stream(Interp& in, grammar::Tok closer, support::SourceRange opener);
    Stream(Interp& in, const grammar::Body& body);
    Stream(const Stream&) = delete;
    Stream& operator=(const Stream&) = delete;

    const Token& Peek();
    Token Take();
    bool AtEnd() { return Peek().kind == Token::Kind::End; }
    /// Where the body ends (for "expected ... before '}'" messages).
    support::SourceRange EndRange() const { return endRange; }
    void SetEndRange(support::SourceRange r) { endRange = r; }
    /// Consumes what is left of a live body, up to and including its closer.
    void SkipRest();
    /// The block keyword, for "expected '}' to close 'sphere' opened here".
    void SetOpenerName(std::string name) { openerName = std::move(name); }

    Interp& in;
    /// The block builder reading this stream (set by ReadBody): nested blocks start from its
    /// current pigment/finish/interior, as POV-Ray edits those in place.
    BlockState* consumer = nullptr;

  private:
    bool Advance(Token& out);
    bool AdvanceLive(Token& out);
    bool ReadLiveItem(Token& out);
    const grammar::Body* body = nullptr;
    std::size_t index = 0;
    grammar::Tok closer = grammar::Tok::End;
    support::SourceRange opener;
    std::string openerName;
    bool ended = false;
    std::uint64_t entry = 0;  ///< the map entry this stream handed out, until it is read
    Token peeked;
    bool hasPeeked = false;
    support::SourceRange endRange;
};

/// `#declare deprecated [once] "message" Name = ...`: warns where the name is used.
struct Deprecation {
    std::string message;
    bool once = false;
    bool warned = false;
};

/// The state every builder shares. One per Evaluate call.
class Interp {
  public:
    Interp(support::SourceManager& sources, support::Diagnostics& diags, const Options& options);
    ~Interp();

    /// Evaluates the main file into `scene`. Never throws.
    void Run(support::FileId file);

    // ------------------------------------------------------------------ diagnostics
    /// Reports an error (with the macro call stack as notes) and throws EvalError.
    [[noreturn]] void Fail(support::SourceRange range, std::string message);
    [[noreturn]] void Fail(support::Diagnostic d);
    /// An error about a POV-Ray feature snell does not support. Inside a #declare it is kept
    /// with the declared name and reported at the name's first use instead.
    [[noreturn]] void FailUnsupported(support::SourceRange range, std::string message);
    /// Reports (once) the kept errors of a deferred value used at `use`, then throws.
    [[noreturn]] void UseDeferred(const Value& v, std::string_view name, support::SourceRange use);
    /// Reports an error and carries on.
    void Error(support::SourceRange range, std::string message);
    void Error(support::Diagnostic d);
    /// Reports a warning once per place and message (a macro run 10^5 times warns once).
    void Warn(support::SourceRange range, std::string message);
    void Warn(support::Diagnostic d);
    /// Reports a budget overrun at the current item and stops evaluation.
    [[noreturn]] void BudgetExceeded(std::string message);
    /// Adds the running macros as notes, innermost first.
    void AddMacroNotes(support::Diagnostic& d) const;
    /// "did you mean" note for `word` among `candidates`, if one is close.
    static void AddSuggestion(support::Diagnostic& d, std::string_view word,
                              const std::vector<std::string_view>& candidates);

    // ------------------------------------------------------------------ budget
    void CountStep() {
        if (++steps > options.budget.steps) StepsExceeded();
    }
    /// Accounts for `n` new scene objects made by the block at `where`.
    void CountObjects(std::uint64_t n, support::SourceRange where);
    /// Accounts for a new string or array of `bytes` (checked against the memory budget).
    void CountBytes(std::size_t bytes);
    /// Guards native recursion (block and expression nesting, expression-level macro calls):
    /// fails cleanly long before the evaluation thread's stack runs out.
    void CheckNativeStack(support::SourceRange where);

    // ------------------------------------------------------------------ expressions
    Value Eval(const grammar::Expr& e);
    /// Evaluates and requires a float (conditions, loop bounds...).
    double EvalFloat(const grammar::Expr& e, std::string_view what);
    /// POV-Ray's truth: |v| > 1e-10.
    static bool Truthy(double v) { return v > 1e-10 || v < -1e-10; }
    /// Builds a parsed block (`function { ... }` bodies) through the keyword registry.
    Value BuildBlock(const grammar::Expr& block, const BlockState* context);
    /// Builds the block whose keyword `name` was just taken from the engine (its '{' is next):
    /// the body is read live. `context` is the enclosing block's builder (null in declarations
    /// and at top level).
    /// `head`, when given, receives the block's head (kind Block, its keyword, its range).
    Value BuildBlockLive(const grammar::Token& name, const BlockState* context,
                         std::shared_ptr<const grammar::Expr>* head = nullptr);

    // ------------------------------------------------------------------ names
    std::vector<std::string_view> IdentifierCandidates() const;
    /// Warns where a name declared `deprecated` is used.
    void CheckDeprecated(SymbolId id, support::SourceRange use);
    /// `#declare A[i][j] = value`.
    void AssignElement(std::string_view name, support::SourceRange at,
                       const std::vector<grammar::ExprPtr>& indices, Value value);
    /// `#ifdef (A[i])`: the array exists and the element has a value.
    bool ElementDefined(std::string_view name, support::SourceRange at,
                        const std::vector<grammar::ExprPtr>& indices);

    /// Records a snell-only construct in scene.features.
    void UseExtension(std::string_view name);

    support::SourceManager& sources;
    support::Diagnostics& diags;
    const Options& options;
    const Registry& registry;

    SymbolTable symbols;
    std::unique_ptr<Engine> engine;
    std::map<SymbolId, Deprecation> deprecated;
    struct MacroCall {
        const MacroDef* macro;
        support::SourceRange callSite;
    };
    std::vector<MacroCall> macroStack;
    std::vector<std::string> includeStack;  ///< canonical paths of the files being included
    /// Collects unsupported-feature errors while a #declare is evaluated.
    struct Deferral {
        std::vector<support::Diagnostic> diagnostics;
        bool otherErrors = false;
    };
    Deferral* deferral = nullptr;
    support::SourceRange currentItem;  ///< the item being evaluated (budget errors)

    scene::Scene scene;
    /// `default { texture {...} }`: applied to top-level objects without a texture.
    std::shared_ptr<const scene::Texture> defaultTexture;
    bool normalWarned = false;
    double version = 3.7;  ///< the current #version (the `version` identifier)
    /// The states of the random streams made by seed(): seed() returns the stream's number,
    /// as in POV-Ray, and rand(S) advances that stream.
    std::vector<std::uint32_t> randomStreams;

    /// Files opened by #fopen; written ones are renamed into place by CommitFiles().
    std::vector<std::weak_ptr<struct FileHandle>> openFiles;
    void CommitFiles();
    /// Map entries handed out by streams and read so far (see Stream::entry).
    std::uint64_t entriesMade = 0;
    std::uint64_t entriesRead = 0;

    struct IncludedFile {
        support::FileId id = 0;
        std::shared_ptr<const grammar::TokenFile> tokens;
    };
    std::map<std::string, IncludedFile> includeCache;

    /// Objects made ready for trace()/inside()/min_extent()/max_extent(), most recent last;
    /// each keeps its object value's payload alive, so the key cannot be reused.
    struct PreparedObject {
        std::shared_ptr<void> payload;
        std::shared_ptr<const scene::PreparedGeometry> geometry;
    };
    std::vector<PreparedObject> preparedObjects;

  private:
    friend class Stream;
    [[noreturn]] void StepsExceeded();
    Value EvalIdent(const grammar::Expr& e);
    Value EvalCall(const grammar::Expr& e);
    Value EvalColour(const grammar::Expr& e);
    Value EvalMember(const grammar::Expr& e);
    Value EvalVector(const grammar::Expr& e);
    Value EvalArray(const grammar::Expr& e);
    Value EvalIndex(const grammar::Expr& e);
    void RunDeclares();
    void AddTopLevel(Token& t);

    std::uint64_t steps = 0;
    std::uint64_t objects = 0;
    std::uint64_t stringBytes = 0;
    int nativeDepth = 0;
    const char* stackBase = nullptr;
    std::size_t stackLimit = 0;

    std::set<std::tuple<support::FileId, std::uint32_t, std::string>> warned;
  public:
    /// Set by the evaluation thread: where its stack begins and how much of it may be used.
    void SetNativeStack(const char* base, std::size_t usable) {
        stackBase = base;
        stackLimit = usable;
    }
};

}  // namespace snell::interp
