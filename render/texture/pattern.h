#pragma once

#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cstddef>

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

/// Where a pattern value falls in a map: the entries `lo` and `hi` to blend with weight `t`
/// of `hi` (lo == hi: that entry alone).
struct MapSpan {
    std::size_t lo = 0, hi = 0;
    double t = 0.0;
};

/// POV-Ray's map search over entries with a `value` member (colour_map, pigment_map,
/// normal_map, texture_map): the first entry at or below the first value, the last above the
/// last one, else the two neighbours around `value` (the upper one alone where two entries
/// share a value). `entries` must not be empty.
template <class Entries>
MapSpan SearchMap(const Entries& entries, double value) {
    std::size_t n = entries.size();
    if (value <= entries[0].value) return {0, 0, 0.0};
    for (std::size_t i = 1; i < n; ++i) {
        if (value > entries[i].value) continue;
        double span = entries[i].value - entries[i - 1].value;
        if (span <= 0.0) return {i, i, 0.0};
        return {i - 1, i, (value - entries[i - 1].value) / span};
    }
    return {n - 1, n - 1, 0.0};
}

/// The entry of a block pattern's list (checker, brick, hexagon: the value is the index) or
/// the map search of any other pattern, for maps of `count` entries.
template <class Entries>
MapSpan PatternSpan(scene::PatternKind kind, const Entries& entries, double value);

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

/// `average`: calls add(i, w) for each entry with its share w (entries' values are weights,
/// normalised to sum 1); false (and nothing called) when the weights sum to zero.
template <class Entries, class Add>
bool AverageEntries(const Entries& entries, Add&& add) {
    double total = 0.0;
    for (const auto& e : entries) total += e.value;
    if (!(total != 0.0)) return false;
    for (std::size_t i = 0; i < entries.size(); ++i) add(i, entries[i].value / total);
    return true;
}

template <class Entries>
MapSpan PatternSpan(scene::PatternKind kind, const Entries& entries, double value) {
    if (!IsListPattern(kind)) return SearchMap(entries, value);
    long last = static_cast<long>(entries.size()) - 1;
    auto i = static_cast<std::size_t>(std::clamp(static_cast<long>(value), 0L, last));
    return {i, i, 0.0};
}

/// True when no colour the pigment can give has filter or transmit (image maps may always
/// have some; a pigment_map is opaque when all its pigments are).
bool PigmentOpaque(const scene::Pigment& pigment);

/// The colour of a Pattern pigment at `p` (pattern space): the map's colour at the pattern's
/// value, or the listed colour of a checker/brick/hexagon cell.
scene::Colour PatternColour(const scene::Pigment& pigment, const glm::dvec3& p);

}  // namespace snell::render
