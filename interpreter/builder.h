#pragma once

#include "interpreter/evaluator.h"
#include "interpreter/registry.h"
#include "scene/scene.h"
#include "scene/transform.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <string_view>

/// What every block builder shares: the state base class, the body loop that dispatches
/// keywords through the registry, and the one set of argument readers (float, vector, colour)
/// that reports type errors at the argument's own range.
namespace snell::interp {

/// The block being built. Builders derive from it; modifiers registered for its context cast
/// it to the concrete type.
class BlockState {
  public:
    BlockState(CtxSet where, const grammar::Expr& block) : where(where), block(block) {}
    virtual ~BlockState() = default;

    /// translate/rotate/scale/matrix/transform (only called in ctx::Transformable contexts).
    virtual void ApplyTransform(Interp& in, const scene::Transform& t, support::SourceRange at);
    /// A value item in the body (a nested block, a colour...). False: not accepted here.
    virtual bool TakeValue(Interp& in, Stream& s, Token& t) { return false; }

    /// What a nested `pigment { }` / `finish { }` / `interior { }` starts from: POV-Ray edits
    /// the current one in place. Null means the default.
    virtual const scene::Pigment* CurrentPigment() const { return nullptr; }
    virtual const scene::Finish* CurrentFinish() const { return nullptr; }
    virtual const scene::Interior* CurrentInterior() const { return nullptr; }
    virtual const scene::Normal* CurrentNormal() const { return nullptr; }
    /// Where a pigment of this block sits, as a map from pigment-placement space to this
    /// block's space, so a nested pigment's own transforms apply where the pattern is now.
    virtual scene::Transform PigmentPlacement() const { return {}; }

    /// "sphere", "finish"... (the block keyword as written).
    std::string_view Name() const { return block.text; }

    CtxSet where;
    const grammar::Expr& block;
};

/// Reads the rest of a body: keywords go to the registry rows of `state.where`, values to
/// `state.TakeValue`. An error in one modifier skips that modifier only. Returns false when
/// the body had errors (so builders can skip checks that would only repeat them).
bool ReadBody(Interp& in, Stream& s, BlockState& state);

/// Reports a keyword or word that has no row in this context: unknown (with "did you mean"),
/// or valid elsewhere (with where it belongs).
[[noreturn]] void UnknownKeyword(Interp& in, const Token& t, const BlockState& state);

/// How a token reads in a message: "a float", "keyword 'translate'", "the end of the block".
std::string Describe(const Token& t);
/// How a value reads in a message: "a float", "a 3-component vector", "an object".
std::string Describe(const Value& v);

enum class ArgType { Float, Vector, Colour };

/// One argument: its value already converted to `type`, and where it came from.
struct Arg {
    Value value;
    support::SourceRange range;
    const grammar::Expr* source = nullptr;
    std::shared_ptr<const grammar::Expr> owner;  ///< keeps `source` alive
};

/// Takes the next token as an argument of type `type`. `what` names it for messages
/// ("the radius of sphere"). Converts as POV-Ray promotes: a float is a vector with equal
/// components and a colour with all five; a 2-vector is padded with zeros.
Arg ReadArg(Interp& in, Stream& s, ArgType type, std::string_view what);
/// Converts a value already read; fails at `range` with a message naming `what`.
Value Convert(Interp& in, const Value& v, ArgType type, support::SourceRange range,
              std::string_view what);

double ReadFloat(Interp& in, Stream& s, std::string_view what, support::SourceRange* at = nullptr);
/// A file a scene names (image, font), found like an include file: an absolute name as it is,
/// else in the folder of the file that names it (`at`), the -L folders, snell's stdlib, then
/// `extraDir` if given. Empty when it is nowhere.
std::string FindDataFile(Interp& in, const std::string& name, support::SourceRange at,
                         const char* extraDir = nullptr);
glm::dvec3 ReadVector(Interp& in, Stream& s, std::string_view what,
                      support::SourceRange* at = nullptr);
scene::Colour ReadColour(Interp& in, Stream& s, std::string_view what,
                         support::SourceRange* at = nullptr);
/// A float if the next token is one (`metallic [amount]`), else nothing is consumed.
std::optional<double> OptionalFloat(Interp& in, Stream& s);
/// `keyword [on|off]`: the float if present (non-zero = on), else true.
bool OptionalBool(Interp& in, Stream& s);

/// True when the expression is a literal number or vector of literal numbers equal to
/// `value` in every component (so `scale 1` warns but `scale S` with S = 1 does not).
bool IsLiteral(const grammar::Expr* e, double value);

/// `object { L ... }` of a declared light: the rest of the body as light modifiers.
Value ContinueLight(Interp& in, Stream& s, const grammar::Expr& block, scene::Light base);

/// Shape families in files of their own (build_implicit.cpp) build through the object
/// builder: `args` reads leading arguments and sets the shape, `take` gets body values first
/// (true: used), `check` runs at the end. Any may be null.
using ShapeArgsFn = void (*)(Interp& in, Stream& s, scene::Object& object);
using ShapeValueFn = bool (*)(Interp& in, Stream& s, scene::Object& object, Token& t);
using ShapeCheckFn = void (*)(Interp& in, scene::Object& object, const grammar::Expr& block);
Value BuildFamilyShape(Interp& in, Stream& s, const grammar::Expr& block, ShapeArgsFn args,
                       ShapeValueFn take, ShapeCheckFn check);
/// sphere { } or cylinder { } inside a blob: a blob component (build_implicit.cpp).
Value BuildBlobComponent(Interp& in, Stream& s, const grammar::Expr& block, bool cylinder);
inline bool InBlob(const BlockState* context) { return context && context->Name() == "blob"; }
/// `<c0, c1, ...>` with more than 5 numbers (not 12, a matrix): a one-dimensional array of
/// floats (poly coefficients).
Value EvalLongVector(Interp& in, const grammar::Expr& e);
/// The object an object-context modifier applies to.
scene::Object& ObjectOf(BlockState& state);

/// POV-Ray's layered texture: `top` over `bottom` (either may be layered already), each
/// placed by its transform (the object's texture placement when it was attached). A patterned
/// texture as a layer is an error at `at`.
TextureValue LayerTextures(Interp& in, const TextureValue& bottom,
                           const scene::Transform& bottomPlacement, const TextureValue& top,
                           const scene::Transform& topPlacement, support::SourceRange at);

/// Runs `#default { ... }`: changes the default texture for the objects that follow.
void RunDefault(Interp& in, Stream& s);

/// Drops the values that follow an ignored keyword (its arguments, whatever they are).
void SkipArguments(Stream& s);
/// "'kw' is not supported by snell; <effect>" (a warning, once per place).
void WarnUnsupported(Interp& in, const Token& keyword, std::string_view effect);

}  // namespace snell::interp
