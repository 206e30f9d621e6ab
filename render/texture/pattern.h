#pragma once

#include "scene/scene.h"

#include <glm/vec3.hpp>

/// POV-Ray 3.7's procedural patterns: the value in [0, 1] at a point of pattern space, and the
/// colour a colour_map gives it. Every formula was reproduced from the manual and checked
/// against values printed by the reference binary (`#debug` of `function { pattern { ... } }`,
/// tests/render/texture_pattern_test.cpp holds them).
///
/// The pipeline is POV-Ray's: the warps (the body's `turbulence` first) move the point, the
/// pattern's function gives a raw value, frequency and phase scale and shift it, the result is
/// wrapped with fmod(v, 1.00001) (POV-Ray's period, slightly over 1 so a value of exactly 1 is
/// reachable), and the wave type shapes it. Marble and wood read their classic turbulence
/// themselves instead of being warped by it.
namespace snell::render {

/// The pattern's value at `p` (pattern space), in [0, 1]. Non-finite p gives 0.
double PatternValue(const scene::Pattern& pattern, const glm::dvec3& p);

/// The point after the pattern's warps (the body's turbulence first, except where the pattern
/// reads it itself), as PatternValue evaluates it.
glm::dvec3 WarpedPoint(const scene::Pattern& pattern, const glm::dvec3& p);

/// ripples' and waves' ten wave sources (unit vectors) and waves' frequency per source.
struct WaveSource {
    glm::dvec3 centre{0.0};
    double frequency = 1.0;
};
constexpr int kWaveSourceCount = 10;
const WaveSource* WaveSources();

/// The colour of `map` at `value` (POV-Ray's rules: clamped to the first and last entries,
/// linear between neighbours, all five channels).
scene::Colour MapColour(const scene::ColourMap& map, double value);

/// The colour_map POV-Ray uses for a pattern without one (grey ramp for most, a colourful
/// built-in map for agate, bozo, marble, radial and wood).
const scene::ColourMap& DefaultColourMap(scene::PatternKind kind);

/// The wave type a pattern uses when none is given (triangle for marble and wood...).
scene::WaveType DefaultWave(scene::PatternKind kind);

/// True for patterns that give discrete indices (checker, brick, hexagon) rather than a
/// continuous value; their colours come from a list, not a map.
bool IsListPattern(scene::PatternKind kind);

/// True when no colour the pigment's pattern can give has filter or transmit.
bool PatternOpaque(const scene::Pigment& pigment);

/// The colour of a Pattern pigment at `p` (pattern space): the map's colour at the pattern's
/// value, or the listed colour of a checker/brick/hexagon cell.
scene::Colour PatternColour(const scene::Pigment& pigment, const glm::dvec3& p);

}  // namespace snell::render
