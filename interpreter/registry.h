#pragma once

#include "grammar/ast.h"
#include "interpreter/value.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

/// The keyword registry: one table of every block keyword (sphere, texture, camera...) and
/// every modifier keyword (translate, ambient, look_at...) with its builder, syntax and a
/// one-line description. The same table drives dispatch, "did you mean" hints, the "valid in"
/// notes of misplaced keywords and `snell help KEYWORD`. Each builder family contributes its
/// rows from the file that implements them, next to the code.
namespace snell::interp {

class Interp;
class Stream;
class BlockState;
struct Token;

/// Where a modifier keyword is accepted: a bit set of block contexts.
using CtxSet = std::uint32_t;
namespace ctx {
constexpr CtxSet Object = 1u << 0;  ///< any object body: shapes, CSG, object { }
constexpr CtxSet Texture = 1u << 1;
constexpr CtxSet Pigment = 1u << 2;
constexpr CtxSet Finish = 1u << 3;
constexpr CtxSet Reflection = 1u << 4;
constexpr CtxSet Interior = 1u << 5;
constexpr CtxSet Camera = 1u << 6;
constexpr CtxSet Light = 1u << 7;
constexpr CtxSet Global = 1u << 8;
constexpr CtxSet Transform = 1u << 9;
constexpr CtxSet ImageMap = 1u << 10;
constexpr CtxSet Material = 1u << 11;
constexpr CtxSet Background = 1u << 12;
constexpr CtxSet Default = 1u << 13;
constexpr CtxSet Normal = 1u << 14;
constexpr CtxSet SkySphere = 1u << 15;
constexpr CtxSet Fog = 1u << 16;
constexpr CtxSet Tiles = 1u << 17;  ///< tiles { texture { } tile2 texture { } }
/// Blocks that take translate/rotate/scale/matrix/transform.
constexpr CtxSet Transformable =
    Object | Texture | Pigment | Camera | Light | Transform | Material | Normal | SkySphere | Fog;
}  // namespace ctx

/// Reads a modifier's arguments from the stream and applies it to the block being built.
using ModifierFn = void (*)(Interp& in, Stream& s, BlockState& state, const Token& keyword);
/// Builds a whole block: `s` streams its body; `context` is the block being built around it
/// (null for a declaration), so that `finish { phong 1 }` inside an object can start from the
/// object's current finish as POV-Ray does.
using BlockFn = Value (*)(Interp& in, Stream& s, const grammar::Expr& block,
                          const BlockState* context);

struct KeywordInfo {
    std::string_view name;
    CtxSet where = 0;               ///< modifier contexts (0 for a block keyword)
    ModifierFn modifier = nullptr;  ///< set for modifiers
    BlockFn block = nullptr;        ///< set for blocks
    std::string_view syntax;        ///< e.g. "translate <vector>"
    std::string_view doc;           ///< one line
};

class Registry {
  public:
    /// The registry with every family's rows.
    static const Registry& Get();

    /// The modifier `name` in context `where`, or null.
    const KeywordInfo* FindModifier(std::string_view name, CtxSet where) const;
    /// The block keyword `name`, or null.
    const KeywordInfo* FindBlock(std::string_view name) const;
    /// Every row named `name` (for help and "valid in" notes).
    std::vector<const KeywordInfo*> Named(std::string_view name) const;
    /// Modifier names valid in `where` plus every block name (did-you-mean candidates).
    std::vector<std::string_view> CandidatesIn(CtxSet where) const;
    std::vector<std::string_view> BlockNames() const;
    std::span<const KeywordInfo> All() const { return rows; }

  private:
    Registry();
    std::vector<KeywordInfo> rows;
    std::unordered_map<std::string_view, std::vector<std::size_t>> byName;
};

/// Human name of a context bit ("object", "finish"...).
std::string_view ContextName(CtxSet c);

/// `snell help KEYWORD`: every row of the keyword, its syntax, description and where it is
/// allowed; empty when the registry does not know the word.
std::string KeywordHelp(std::string_view name);

// Each family's rows (defined next to their builders).
std::span<const KeywordInfo> ObjectKeywords();
std::span<const KeywordInfo> MaterialKeywords();
std::span<const KeywordInfo> SceneKeywords();
std::span<const KeywordInfo> AtmosphereKeywords();  ///< sky_sphere, fog (in SceneKeywords)
std::span<const KeywordInfo> TransformKeywords();
std::span<const KeywordInfo> FunctionKeywords();
std::span<const KeywordInfo> SurfaceKeywords();  ///< build_surfaces.cpp
std::span<const KeywordInfo> ImplicitKeywords();

}  // namespace snell::interp
