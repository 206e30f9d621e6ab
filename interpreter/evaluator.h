#pragma once

#include "grammar/ast.h"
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

/// The evaluator core: expressions, the item stream with directives and macro expansion, and
/// the shared state every builder uses (diagnostics, budget, the scene under construction).
///
/// Evaluation model. A body is a flat list of items. A Stream walks it and hands its consumer
/// (a block builder) one Token at a time: a bare keyword, a value, or an unknown word.
/// Directives are executed in place as the stream passes them and macro calls are expanded in
/// place, so a macro "returns" whatever tokens its body emits (POV-Ray's token substitution,
/// at item level). All streams share one frame stack; a block's stream sits on top of its
/// parent's and is drained before the parent moves on, so everything nests LIFO and item-level
/// macro recursion costs no native stack at all.
namespace snell::interp {

class Registry;
class BlockState;
struct KeywordInfo;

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

    bool IsValue(ValueKind k) const { return kind == Kind::Value && value.Is(k); }
    bool IsKeyword(std::string_view k) const {
        return (kind == Kind::Keyword || kind == Kind::Word) && name == k;
    }
};

/// One level of the shared frame stack.
struct Frame {
    enum class Kind : std::uint8_t { Body, While, For, Switch, Macro, Include };
    Kind kind = Kind::Body;
    const grammar::Body* body = nullptr;
    std::uint32_t index = 0;
    const grammar::Item* item = nullptr;  ///< While/For/Switch: the directive
    std::uint32_t branch = 0;             ///< Switch: the branch being run
    SymbolId var = 0;                     ///< For
    double end = 0.0, step = 0.0;         ///< For
};

class Interp;

/// Non-null when items[index] is a further layer of a `#declare T = texture {...} texture {...}`.
const grammar::Item* LayerOfDeclaredTexture(const grammar::Body& items, std::size_t index);

/// The token stream of one body. Pushes its frames on the interpreter's shared stack and pops
/// whatever is left of them when destroyed (also during error unwinding).
class Stream {
  public:
    /// A stream over nothing yet; Push* fills it.
    explicit Stream(Interp& in);
    Stream(Interp& in, const grammar::Body& body);
    ~Stream();
    Stream(const Stream&) = delete;
    Stream& operator=(const Stream&) = delete;

    const Token& Peek();
    Token Take();
    bool AtEnd() { return Peek().kind == Token::Kind::End; }
    /// Where the body ends (for "expected ... before '}'" messages).
    support::SourceRange EndRange() const { return endRange; }
    void SetEndRange(support::SourceRange r) { endRange = r; }
    std::size_t Base() const { return base; }

    Interp& in;
    /// The block builder reading this stream (set by ReadBody): nested blocks start from its
    /// current pigment/finish/interior, as POV-Ray edits those in place.
    BlockState* consumer = nullptr;

  private:
    bool Advance(Token& out);
    std::size_t base;
    Token peeked;
    bool hasPeeked = false;
    support::SourceRange endRange;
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
    /// Builds a block expression (`sphere { ... }`) through the keyword registry; `context`
    /// is the enclosing block's builder (null in declarations and at top level).
    Value BuildBlock(const grammar::Expr& block, const BlockState* context);
    /// Runs a macro whose body must produce exactly one value (macro used in an expression).
    Value CallMacroForValue(const grammar::Expr& call, const MacroDef& macro);

    // ------------------------------------------------------------------ streams
    /// Item-level expression: a macro call pushes a frame (returns false, no token); anything
    /// else is evaluated into `out`.
    bool ExpandItem(const grammar::Expr& e, Token& out, const BlockState* consumer);
    void ExecuteDirective(const grammar::Item& item, Stream& s);
    /// Called when the top frame's body is exhausted: loops go round again, others pop.
    void FinishFrame();
    /// Pops the top frame with its scope / macro / include bookkeeping.
    void PopFrame();
    void PushBody(const grammar::Body& body);
    void PushMacro(const grammar::Expr& call, const MacroDef& macro);

    // ------------------------------------------------------------------ names
    SymbolId SymbolOf(const void* node, std::string_view name);
    /// The user symbol an Ident or Call names, or nothing for a built-in (cached per node).
    std::optional<SymbolId> UserSymbol(const grammar::Expr& e);
    std::vector<std::string_view> IdentifierCandidates() const;

    /// Records a snell-only construct in scene.features.
    void UseExtension(std::string_view name);

    support::SourceManager& sources;
    support::Diagnostics& diags;
    const Options& options;
    const Registry& registry;

    SymbolTable symbols;
    std::vector<Frame> frames;
    struct MacroCall {
        const grammar::Item* macro;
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

  private:
    friend class Stream;
    [[noreturn]] void StepsExceeded();
    std::uint32_t Resolve(const grammar::Expr& e);
    Value EvalIdent(const grammar::Expr& e);
    Value EvalCall(const grammar::Expr& e);
    Value EvalColour(const grammar::Expr& e);
    Value EvalMember(const grammar::Expr& e);
    Value EvalVector(const grammar::Expr& e);
    Value EvalArray(const grammar::Expr& e);
    Value EvalIndex(const grammar::Expr& e);
    /// `#declare A[i][j] = value`.
    void AssignElement(const grammar::Item& item, Value value);
    /// `#ifdef (A[i])`: the array exists and the element has a value.
    bool ElementDefined(const grammar::Item& item);
    void Include(const grammar::Item& item);
    void RunDeclares();
    void RunTopLevel(const grammar::Body& items);
    void AddTopLevel(Token& t);

    // Name resolution cache: node address -> tag | id.
    NodeCache nodeCache;

    std::uint64_t steps = 0;
    std::uint64_t objects = 0;
    std::uint64_t stringBytes = 0;
    int nativeDepth = 0;
    const char* stackBase = nullptr;
    std::size_t stackLimit = 0;

    std::set<std::tuple<support::FileId, std::uint32_t, std::string>> warned;
    struct IncludedFile {
        support::FileId id = 0;
        std::unique_ptr<grammar::File> ast;
        bool ok = false;
    };
    std::map<std::string, IncludedFile> includeCache;
    std::vector<std::unique_ptr<grammar::File>> ownedFiles;

  public:
    /// Set by the evaluation thread: where its stack begins and how much of it may be used.
    void SetNativeStack(const char* base, std::size_t usable) {
        stackBase = base;
        stackLimit = usable;
    }
};

}  // namespace snell::interp
