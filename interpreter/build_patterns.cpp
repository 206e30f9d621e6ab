// Patterns: the pattern keywords, their modifiers and color_map.
#include "interpreter/build_patterns.h"

#include "interpreter/registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string_view>

namespace snell::interp {

namespace {

using scene::PatternKind;

PatternBlock& Pat(BlockState& st) { return static_cast<PatternBlock&>(st); }

/// Up to `n` entries after a block pattern's keyword (checker, brick, hexagon).
void ReadListEntries(Interp& in, Stream& s, PatternBlock& b, int n) {
    for (int i = 0; i < n && b.TakeListEntry(in, s, i); ++i) {
    }
}

/// POV-Ray keeps these in single precision (measured: see function/README.md).
double Single(double v) { return static_cast<double>(static_cast<float>(v)); }

struct PatternName {
    std::string_view name;
    PatternKind kind;
    std::string_view doc;
};
constexpr PatternName kPatterns[] = {
    {"agate", PatternKind::Agate, "veined agate (built-in brown and white map)"},
    {"average", PatternKind::Average,
     "the weighted average of a pigment_map's, normal_map's or texture_map's entries"},
    {"boxed", PatternKind::Boxed, "1 at the origin falling to 0 at the unit cube's faces"},
    {"bozo", PatternKind::Bozo, "smooth noise (built-in map)"},
    {"bumps", PatternKind::Bumps, "smooth noise"},
    {"cylindrical", PatternKind::Cylindrical, "1 on the y axis falling to 0 at radius 1"},
    {"dents", PatternKind::Dents, "noise cubed"},
    {"granite", PatternKind::Granite, "sum of six octaves of folded noise"},
    {"leopard", PatternKind::Leopard, "regular spots"},
    {"marble", PatternKind::Marble, "bands along x bent by turbulence (built-in map)"},
    {"onion", PatternKind::Onion, "concentric spheres"},
    {"planar", PatternKind::Planar, "1 in the xz plane falling to 0 at y = +-1"},
    {"ripples", PatternKind::Ripples, "concentric waves around ten sources"},
    {"waves", PatternKind::Waves, "waves of ten frequencies around ten sources"},
    {"radial", PatternKind::Radial, "angle around the y axis (built-in map)"},
    {"spherical", PatternKind::Spherical, "1 at the origin falling to 0 at radius 1"},
    {"spotted", PatternKind::Spotted, "smooth noise (as bozo)"},
    {"wood", PatternKind::Wood, "cylinders around the z axis (built-in map)"},
    {"wrinkles", PatternKind::Wrinkles, "sum of octaves of absolute noise"},
};

void PatternKeyword(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    PatternBlock& b = Pat(st);
    for (const PatternName& p : kPatterns)
        if (p.name == kw.name) {
            b.StartPattern(p.kind);
            if (p.kind == PatternKind::Agate) b.pattern.param = 1.0;  // agate_turb's default
        }
}

// gradient V
void Gradient(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    glm::dvec3 v = ReadVector(in, s, "the gradient direction (a vector)", &at);
    double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (!(len > 0)) in.Fail(at, "the gradient direction must not be zero");
    PatternBlock& b = Pat(st);
    b.StartPattern(PatternKind::Gradient);
    b.pattern.vector = v;  // normalised where it is used (an export then reads back the same)
}

void RequirePattern(Interp& in, const BlockState& st, const Token& kw) {
    if (!static_cast<const PatternBlock&>(st).HasPattern())
        in.Fail(kw.range, fmt::format("'{}' needs a pattern before it (bozo, marble, "
                                      "gradient...)",
                                      kw.name));
}

/// brick [colour [, colour]]: mortar and brick colours (grey and red by default).
void Brick(Interp& in, Stream& s, BlockState& st, const Token&) {
    PatternBlock& b = Pat(st);
    b.StartPattern(PatternKind::Brick);
    b.pattern.vector = {8, 3, 4.5};
    b.pattern.mortar = 0.5;
    b.listColours = {scene::Colour{glm::dvec3(0.5), 0, 0}, scene::Colour{{0.6, 0.15, 0.15}, 0, 0},
                     scene::Colour{}};
    b.listCount = 2;
    ReadListEntries(in, s, b, 2);
}

/// checker [entry [, entry]]: blue and green by default.
void Checker(Interp& in, Stream& s, BlockState& st, const Token&) {
    PatternBlock& b = Pat(st);
    b.StartPattern(PatternKind::Checker);
    b.listColours = {scene::Colour{{0, 0, 1}, 0, 0}, scene::Colour{{0, 1, 0}, 0, 0},
                     scene::Colour{}};
    b.listCount = 2;
    ReadListEntries(in, s, b, 2);
}

/// hexagon [colour [, colour [, colour]]]: blue, green and red by default.
void Hexagon(Interp& in, Stream& s, BlockState& st, const Token&) {
    PatternBlock& b = Pat(st);
    b.StartPattern(PatternKind::Hexagon);
    b.listColours = {scene::Colour{{0, 0, 1}, 0, 0}, scene::Colour{{0, 1, 0}, 0, 0},
                     scene::Colour{{1, 0, 0}, 0, 0}};
    b.listCount = 3;
    ReadListEntries(in, s, b, 3);
}

/// spiral1 N: N arms winding around the z axis.
void Spiral1(Interp& in, Stream& s, BlockState& st, const Token&) {
    PatternBlock& b = Pat(st);
    b.StartPattern(PatternKind::Spiral1);
    b.pattern.param = ReadFloat(in, s, "the number of arms of spiral1 (a float)");
}

/// The iteration count of a fractal pattern (at least 1).
int ReadIterations(Interp& in, Stream& s) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "the number of iterations (a float)", &at);
    if (!(v >= 1) || v > 1e9) in.Fail(at, fmt::format("{} iterations is not in 1..1e9", v));
    return static_cast<int>(v);
}

/// mandel N: the Mandelbrot set of the point's (x, y), N iterations.
void Mandel(Interp& in, Stream& s, BlockState& st, const Token&) {
    PatternBlock& b = Pat(st);
    b.StartPattern(PatternKind::Mandel);
    b.pattern.iterations = ReadIterations(in, s);
}

/// julia <a, b>, N: the Julia set of the constant a + b i, N iterations.
void Julia(Interp& in, Stream& s, BlockState& st, const Token&) {
    PatternBlock& b = Pat(st);
    b.StartPattern(PatternKind::Julia);
    glm::dvec3 c = ReadVector(in, s, "the julia constant (a 2-vector)");
    b.pattern.juliaParam = {c.x, c.y};
    b.pattern.iterations = ReadIterations(in, s);
}

// exponent N (2..33): the power of z in mandel and julia
void FractalExponent(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    support::SourceRange at;
    double v = ReadFloat(in, s, "the exponent (an integer 2..33)", &at);
    if (v < 2 || v > 33) in.Fail(at, fmt::format("exponent {} is outside 2..33", v));
    Pat(st).pattern.exponent = std::floor(v);
}

// exterior TYPE, FACTOR | interior TYPE, FACTOR: how a fractal pattern colours its points
void FractalColouring(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    bool exterior = kw.name == "exterior";
    support::SourceRange at;
    double type = ReadFloat(in, s, fmt::format("the {} type (an integer)", kw.name), &at);
    int t = static_cast<int>(type);
    // POV-Ray 3.7 knows types 0..6 for both (later versions add exterior 7 and 8).
    if (t < 0 || t > 6) in.Fail(at, fmt::format("{} type {} is outside 0..6", kw.name, type));
    double factor = ReadFloat(in, s, fmt::format("the {} factor (a float)", kw.name));
    scene::Pattern& p = Pat(st).pattern;
    (exterior ? p.exteriorType : p.interiorType) = t;
    (exterior ? p.exteriorFactor : p.interiorFactor) = factor;
}

void BrickSize(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    support::SourceRange at;
    glm::dvec3 v = ReadVector(in, s, "the brick_size (a vector)", &at);
    if (!(v.x > 0 && v.y > 0 && v.z > 0)) in.Fail(at, "brick_size must be positive");
    Pat(st).pattern.vector = v;
}

void Mortar(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    Pat(st).pattern.mortar = ReadFloat(in, s, "the mortar width (a float)");
}

scene::Warp& Classic(PatternBlock& b) {
    if (b.pattern.classicTurbulence < 0) {
        b.pattern.warps.insert(b.pattern.warps.begin(), scene::Warp{});
        b.pattern.classicTurbulence = 0;
    }
    return b.pattern.warps[static_cast<std::size_t>(b.pattern.classicTurbulence)];
}

// turbulence V (a float means the same amount on every axis)
void Turbulence(Interp& in, Stream& s, BlockState& st, const Token&) {
    glm::dvec3 v = ReadVector(in, s, "the turbulence amount (a float or vector)");
    PatternBlock& b = Pat(st);
    Classic(b).turbulence = v;
    b.patternModifiers = true;
}

void Octaves(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "the number of octaves (a float)", &at);
    int n = static_cast<int>(v);
    if (n < 1 || n > 10) {
        in.Warn(at, fmt::format("octaves {} is outside 1..10 (POV-Ray's limits); clamped", v));
        n = std::clamp(n, 1, 10);
    }
    Classic(Pat(st)).octaves = n;
}

void Omega(Interp& in, Stream& s, BlockState& st, const Token&) {
    Classic(Pat(st)).omega = Single(ReadFloat(in, s, "the omega (a float)"));
}

void Lambda(Interp& in, Stream& s, BlockState& st, const Token&) {
    Classic(Pat(st)).lambda = Single(ReadFloat(in, s, "the lambda (a float)"));
}

void Frequency(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    Pat(st).pattern.frequency = Single(ReadFloat(in, s, "the frequency (a float)"));
    Pat(st).patternModifiers = true;
}

void Phase(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    Pat(st).pattern.phase = Single(ReadFloat(in, s, "the phase (a float)"));
    Pat(st).patternModifiers = true;
}

struct WaveName {
    std::string_view name;
    scene::WaveType wave;
};
constexpr WaveName kWaves[] = {
    {"ramp_wave", scene::WaveType::Ramp},   {"triangle_wave", scene::WaveType::Triangle},
    {"sine_wave", scene::WaveType::Sine},   {"scallop_wave", scene::WaveType::Scallop},
    {"cubic_wave", scene::WaveType::Cubic}, {"poly_wave", scene::WaveType::Poly},
};

void Wave(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    PatternBlock& b = Pat(st);
    for (const WaveName& w : kWaves)
        if (w.name == kw.name) b.pattern.wave = w.wave;
    b.pattern.waveSet = true;
    if (b.pattern.wave == scene::WaveType::Poly)
        b.pattern.waveExponent = OptionalFloat(in, s).value_or(1.0);
    b.patternModifiers = true;
}

void NoiseGenerator(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "the noise_generator (1, 2 or 3)", &at);
    int n = static_cast<int>(v);
    if (n < 1 || n > 3) in.Fail(at, fmt::format("noise_generator {} is not 1, 2 or 3", v));
    if (n == 3)
        in.Warn(at,
                "noise_generator 3 (POV-Ray's Perlin noise) is not reproduced by snell; "
                "noise_generator 2 is used");
    Pat(st).pattern.noiseGenerator = n;
}

void AgateTurb(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePattern(in, st, kw);
    Pat(st).pattern.param = ReadFloat(in, s, "the agate_turb (a float)");
}

// ------------------------------------------------------------------------------ color_map

/// color_map { [Ident] [V colour] ... [V1 V2 colour C1 colour C2] ... }
///   entries   the colour at each value; between entries colours blend linearly, outside
///             the first and last they stay constant. Entries must come in increasing order.
class ColourMapState : public BlockState {
  public:
    using BlockState::BlockState;
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        if (t.value.Is(ValueKind::ColourMap)) {
            map = t.value.Payload<scene::ColourMap>();
            return true;
        }
        if (!t.source || t.source->kind != grammar::Expr::Kind::Entry) return false;
        ReadEntry(in, *t.source);
        return true;
    }
    void ReadEntry(Interp& in, const grammar::Expr& entry);
    scene::ColourMap map;
};

void ColourMapState::ReadEntry(Interp& in, const grammar::Expr& entry) {
    std::vector<Token> items = MapEntryTokens(in, entry);
    auto isFloat = [](const Token& t) { return t.IsValue(ValueKind::Float); };
    auto colourOf = [&](const Token& t) {
        if (t.kind != Token::Kind::Value)
            in.Fail(t.range,
                    fmt::format("expected a colour in the map entry, found {}", Describe(t)));
        return Convert(in, t.value, ArgType::Colour, t.range, "a colour").AsColour();
    };
    if (items.size() == 4 && isFloat(items[0]) && isFloat(items[1])) {
        map.entries.push_back({items[0].value.AsFloat(), colourOf(items[2])});
        map.entries.push_back({items[1].value.AsFloat(), colourOf(items[3])});
    } else if (items.size() == 2 && isFloat(items[0])) {
        map.entries.push_back({items[0].value.AsFloat(), colourOf(items[1])});
    } else {
        in.Fail(entry.range,
                "a color_map entry is [value colour] or "
                "[value1 value2 colour1 colour2]");
    }
    if (map.entries.size() > 256) in.Fail(entry.range, "a color_map has at most 256 entries");
}

Value BuildColourMap(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    ColourMapState st(0, block);
    ReadBody(in, s, st);
    for (std::size_t i = 1; i < st.map.entries.size(); ++i)
        if (st.map.entries[i].value < st.map.entries[i - 1].value) {
            in.Warn(block.range, "color_map entries are not in increasing order; sorted");
            std::stable_sort(st.map.entries.begin(), st.map.entries.end(),
                             [](const scene::MapEntry& a, const scene::MapEntry& b) {
                                 return a.value < b.value;
                             });
            break;
        }
    return Value::Block(ValueKind::ColourMap,
                        std::make_shared<scene::ColourMap>(std::move(st.map)));
}

// ------------------------------------------------------------------------------ slope_map

/// slope_map { [Ident] [V <height, slope>] ... }
///   entries   the bump height and its slope at each pattern value (a normal's height field:
///             cubic between entries, constant outside); entries in increasing order
class SlopeMapState : public BlockState {
  public:
    using BlockState::BlockState;
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        if (t.value.Is(ValueKind::SlopeMap)) {
            map = t.value.Payload<SlopeMapValue>();
            return true;
        }
        if (!t.source || t.source->kind != grammar::Expr::Kind::Entry) return false;
        std::vector<Token> items = MapEntryTokens(in, *t.source);
        if (items.size() != 2 || !items[0].IsValue(ValueKind::Float))
            in.Fail(t.source->range, "a slope_map entry is [value <height, slope>]");
        glm::dvec3 hs = Convert(in, items[1].value, ArgType::Vector, items[1].range,
                                "the height and slope (a 2-vector)")
                            .AsVec3();
        map.entries.push_back({items[0].value.AsFloat(), hs.x, hs.y});
        if (map.entries.size() > 256) in.Fail(t.source->range, "a slope_map has at most 256 entries");
        return true;
    }
    SlopeMapValue map;
};

Value BuildSlopeMap(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    SlopeMapState st(0, block);
    ReadBody(in, s, st);
    for (std::size_t i = 1; i < st.map.entries.size(); ++i)
        if (st.map.entries[i].value < st.map.entries[i - 1].value)
            in.Fail(block.range, "slope_map entries must be in increasing order");
    return Value::Block(ValueKind::SlopeMap, std::make_shared<SlopeMapValue>(std::move(st.map)));
}

constexpr CtxSet kPig = ctx::Pigment | ctx::Normal | ctx::Texture;

const KeywordInfo kRows[] = {
    {"color_map", 0, nullptr, BuildColourMap, "color_map { [value colour] ... }",
     "the colours of a pattern's values"},
    {"colour_map", 0, nullptr, BuildColourMap, "colour_map { [value colour] ... }",
     "the colours of a pattern's values"},
    {"slope_map", 0, nullptr, BuildSlopeMap, "slope_map { [value <height, slope>] ... }",
     "the bump heights of a normal pattern's values"},
    {"gradient", kPig, Gradient, nullptr, "gradient V", "ramps along the direction V"},
    {"turbulence", kPig, Turbulence, nullptr, "turbulence F | V",
     "stirs the pattern with noise (octaves, omega, lambda)"},
    {"octaves", kPig, Octaves, nullptr, "octaves N", "noise octaves of turbulence (6)"},
    {"omega", kPig, Omega, nullptr, "omega F", "amplitude ratio between octaves (0.5)"},
    {"lambda", kPig, Lambda, nullptr, "lambda F", "frequency ratio between octaves (2)"},
    {"frequency", kPig, Frequency, nullptr, "frequency F", "repeats of the map per unit (1)"},
    {"phase", kPig, Phase, nullptr, "phase F", "shifts the map (0)"},
    {"noise_generator", kPig, NoiseGenerator, nullptr, "noise_generator N",
     "1 original, 2 range-corrected (default), 3 Perlin"},
    {"agate_turb", kPig, AgateTurb, nullptr, "agate_turb F", "agate's turbulence scale (1)"},
    {"brick", kPig, Brick, nullptr, "brick [mortar colour [, brick colour]]",
     "bricks with mortar (brick_size <8, 3, 4.5>, mortar 0.5)"},
    {"spiral1", kPig, Spiral1, nullptr, "spiral1 ARMS", "a spiral of ARMS arms around the z axis"},
    {"brick_size", kPig, BrickSize, nullptr, "brick_size V", "size of a brick (<8, 3, 4.5>)"},
    {"mortar", kPig, Mortar, nullptr, "mortar F", "width of the mortar (0.5)"},
    {"hexagon", kPig, Hexagon, nullptr, "hexagon [colour [, colour [, colour]]]",
     "three colours of hexagons in the xz plane"},
    {"mandel", kPig, Mandel, nullptr, "mandel ITERATIONS",
     "the Mandelbrot set over x, y (exponent, exterior, interior)"},
    {"julia", kPig, Julia, nullptr, "julia <a, b>, ITERATIONS",
     "the Julia set of a + b i over x, y (exponent, exterior, interior)"},
    {"exponent", kPig, FractalExponent, nullptr, "exponent N", "power of mandel/julia (2)"},
    {"exterior", kPig, FractalColouring, nullptr, "exterior TYPE, FACTOR",
     "value outside a fractal's set: 0..6 (1: iterations to escape)"},
    {"interior", kPig, FractalColouring, nullptr, "interior TYPE, FACTOR",
     "value inside a fractal's set: 0..6 (0: 1)"},
    {"checker", kPig, Checker, nullptr, "checker [colour [, colour]]",
     "alternating unit cubes of two colours (pigments, textures)"},
};

}  // namespace

std::vector<Token> MapEntryTokens(Interp& in, const grammar::Expr& entry) {
    // The one place that streams a map entry's items (colour_map, slope_map), read live up
    // to the entry's ']'.
    Stream s(in, grammar::Tok::RBracket, entry.range);
    s.SetEndRange(EntryEndRange(entry));
    std::vector<Token> items;
    while (!s.AtEnd()) items.push_back(s.Take());
    return items;
}

support::SourceRange EntryEndRange(const grammar::Expr& entry) {
    return {entry.range.file,
            entry.range.end > entry.range.begin ? entry.range.end - 1 : entry.range.end,
            entry.range.end};
}

std::span<const KeywordInfo> PatternKeywords() {
    static const std::vector<KeywordInfo> rows = [] {
        std::vector<KeywordInfo> r(std::begin(kRows), std::end(kRows));
        for (const PatternName& p : kPatterns)
            r.push_back({p.name, kPig, PatternKeyword, nullptr, p.name, p.doc});
        for (const WaveName& w : kWaves)
            r.push_back({w.name, kPig, Wave, nullptr, w.name, "the wave type of the pattern"});
        return r;
    }();
    return rows;
}

}  // namespace snell::interp
