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

    scene::Pattern pattern;
    std::shared_ptr<const scene::ColourMap> colourMap;
    /// Colours listed after brick/hexagon (checker keeps its own pair).
    std::array<scene::Colour, 3> listColours{};
    int listCount = 0;
    /// Any modifier that only a general pattern can honour (turbulence, wave types...).
    bool patternModifiers = false;
};

/// The items of a map entry `[ ... ]` (colour_map, slope_map), evaluated.
std::vector<Token> MapEntryTokens(Interp& in, const grammar::Expr& entry);

/// What a texture keeps of a `normal { }`: null when it perturbs nothing (no pattern, or one
/// snell does not render).
std::shared_ptr<const scene::Normal> TextureNormalOf(const NormalValue& v);

/// The rows of the pattern keywords and modifiers (ctx::Pigment) and of color_map.
std::span<const KeywordInfo> PatternKeywords();

}  // namespace snell::interp
