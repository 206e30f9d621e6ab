#pragma once

#include "interpreter/builder.h"
#include "scene/scene.h"

#include <memory>
#include <span>
#include <vector>

/// POV-Ray's patterns and their modifiers inside pigment { } (and later normal { }): the
/// pattern keywords (agate, bozo, gradient V...), turbulence/octaves/omega/lambda, frequency,
/// phase, the wave types, noise_generator, agate_turb, and color_map { } blocks.
namespace snell::interp {

/// A block that can hold a pattern. The pattern keywords and modifiers edit `pattern`; the
/// block decides what the result becomes (a pigment's colour pattern...).
class PatternBlock : public BlockState {
  public:
    using BlockState::BlockState;
    /// Called when a pattern keyword is read: the block becomes patterned.
    virtual void StartPattern(scene::PatternKind kind) = 0;
    /// True when the block already has a pattern that modifiers can apply to.
    virtual bool HasPattern() const = 0;
    /// The entry `index` of a block pattern's list (checker, brick, hexagon), if the next
    /// item is one this block takes (a colour or pigment in a pigment, a texture in a
    /// texture). False: nothing was read.
    virtual bool TakeListEntry(Interp& in, Stream& s, int index) { return false; }

    scene::Pattern pattern;
    std::shared_ptr<const scene::ColourMap> colourMap;
    /// Colours listed after brick/hexagon (checker keeps its own pair).
    std::array<scene::Colour, 3> listColours{};
    int listCount = 0;
    /// Any modifier that only a general pattern can honour (turbulence, wave types...).
    bool patternModifiers = false;
};

/// checker, brick and hexagon: their values are the index of a list entry, not a map value.
inline bool IsBlockPattern(scene::PatternKind k) {
    return k == scene::PatternKind::Checker || k == scene::PatternKind::Brick ||
           k == scene::PatternKind::Hexagon;
}

/// The items of a map entry `[ ... ]` (colour_map, slope_map), evaluated.
std::vector<Token> MapEntryTokens(Interp& in, const grammar::Expr& entry);
/// Where a map entry's body ends (its ']'), for the entry's stream.
support::SourceRange EntryEndRange(const grammar::Expr& entry);

/// What a texture keeps of a `normal { }`: null when it perturbs nothing (no pattern, or one
/// snell does not render).
std::shared_ptr<const scene::Normal> TextureNormalOf(const NormalValue& v);

/// The rows of the pattern keywords and modifiers (ctx::Pigment) and of color_map.
std::span<const KeywordInfo> PatternKeywords();

}  // namespace snell::interp
