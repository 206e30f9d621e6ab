#include "render/texture/pattern.h"

#include "function/noise.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace snell::render {

namespace {

using scene::PatternKind;
using scene::WaveType;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

fn::NoiseGenerator Generator(const scene::Pattern& p) {
    return fn::NoiseGeneratorFrom(p.noiseGenerator);
}

fn::TurbulenceParams Params(const scene::Warp& w) { return {w.octaves, w.omega, w.lambda}; }

/// POV-Ray's defaults when a pattern that needs turbulence parameters has none.
const scene::Warp kNoTurbulence{};

const scene::Warp& ClassicTurbulence(const scene::Pattern& p) {
    return p.classicTurbulence >= 0 ? p.warps[static_cast<std::size_t>(p.classicTurbulence)]
                                    : kNoTurbulence;
}

/// Whether the pattern evaluates its classic turbulence itself (it is then not a warp).
bool OwnsTurbulence(PatternKind k) {
    return k == PatternKind::Marble || k == PatternKind::Wood || k == PatternKind::Spiral1;
}

glm::dvec3 ApplyWarps(const scene::Pattern& pat, glm::dvec3 p) {
    for (std::size_t i = 0; i < pat.warps.size(); ++i) {
        const scene::Warp& w = pat.warps[i];
        if (static_cast<int>(i) == pat.classicTurbulence && OwnsTurbulence(pat.kind)) continue;
        if (w.isTransform) {
            p = glm::dvec3(w.transform.Inverse() * glm::dvec4(p, 1.0));
            continue;
        }
        switch (w.kind) {
            case scene::Warp::Kind::Turbulence:
                p += w.turbulence * fn::DTurbulence(p, Params(w));
                break;
            case scene::Warp::Kind::Repeat:
            case scene::Warp::Kind::BlackHole:
                break;  // not built by the interpreter yet
        }
    }
    return p;
}

double Granite(const glm::dvec3& p, fn::NoiseGenerator g) {
    double sum = 0.0, freq = 1.0;
    for (int i = 0; i < 6; ++i, freq *= 2.0) {
        double n = fn::Noise(4.0 * freq * p, g);
        // Each octave is clipped to 0.5 (measured; only the other generators reach it).
        double t = g == fn::NoiseGenerator::Original ? std::fabs(0.5 - n)
                                                     : std::min(std::fabs(1.0 - 2.0 * n), 0.5);
        sum += t / freq;
    }
    return sum;
}

/// One octave of POV-Ray's signed noise: Noise() for the original generator, 2 Noise() - 1/2
/// for the others.
double SignedNoise(const glm::dvec3& p, fn::NoiseGenerator g) {
    double n = fn::Noise(p, g);
    return g == fn::NoiseGenerator::Original ? n : 2.0 * n - 0.5;
}

/// wrinkles: ten octaves of the signed noise, each clipped to [0, 1] (measured).
double Wrinkles(const glm::dvec3& p, fn::NoiseGenerator g) {
    double value = std::clamp(SignedNoise(p, g), 0.0, 1.0);
    double lambda = 2.0, omega = 0.5;
    for (int i = 1; i < 10; ++i, lambda *= 2.0, omega *= 0.5)
        value += omega * std::clamp(SignedNoise(lambda * p, g), 0.0, 1.0);
    return value / 2.0;
}

double Agate(const scene::Pattern& pat, const glm::dvec3& p) {
    const scene::Warp& t = ClassicTurbulence(pat);
    double turb = pat.param * fn::Turbulence(p, Params(t), Generator(pat));
    double v = 0.5 * std::sin(kTwoPi * (1.1 * p.z + 1.3 * turb)) + 0.5;
    return std::pow(std::clamp(v, 0.0, 1.0), 0.77);
}

double Marble(const scene::Pattern& pat, const glm::dvec3& p) {
    if (pat.classicTurbulence < 0) return p.x;
    const scene::Warp& t = ClassicTurbulence(pat);
    return p.x + t.turbulence.x * fn::Turbulence(p, Params(t), Generator(pat));
}

double Wood(const scene::Pattern& pat, const glm::dvec3& p) {
    double x = p.x, y = p.y;
    if (pat.classicTurbulence >= 0) {
        const scene::Warp& t = ClassicTurbulence(pat);
        glm::dvec3 d = fn::DTurbulence(p, Params(t));
        x += std::sin(kTwoPi * (p.x + d.x) * t.turbulence.x);
        y += std::sin(kTwoPi * (p.y + d.y) * t.turbulence.y);
    }
    return std::sqrt(x * x + y * y);
}

/// radial: 0.25 + (atan2(x, z) + pi) / 2 pi, in [0.25, 1.25) (so the 1.00001 period shifts the
/// last quarter by 1e-5, as in POV-Ray); 0.25 on the y axis.
double Radial(const glm::dvec3& p) {
    if (p.x == 0 && p.z == 0) return 0.25;
    return 0.25 + (std::atan2(p.x, p.z) + std::numbers::pi) / kTwoPi;
}

/// ripples and waves: sums of spherical sine waves around the sources; the pattern's frequency
/// and phase act inside the sum and again on the result, as in POV-Ray.
double Ripples(const scene::Pattern& pat, const glm::dvec3& p, bool waves) {
    const WaveSource* src = WaveSources();
    double sum = 0.0;
    for (int i = 0; i < kWaveSourceCount; ++i) {
        double len = glm::length(p - src[i].centre);
        if (len == 0.0) len = 1.0;
        double f = waves ? src[i].frequency : 1.0;
        sum += std::sin(kTwoPi * (len * pat.frequency * f + pat.phase)) / f;
    }
    return waves ? 0.5 + 0.2 * sum / kWaveSourceCount : 0.5 * (1.0 + sum / kWaveSourceCount);
}

/// brick: 1 in a brick, 0 in the mortar. Rows of height size.y alternate their offsets: half
/// a brick along z in even rows, along x in odd ones (measured).
double Brick(const scene::Pattern& pat, const glm::dvec3& p) {
    const glm::dvec3& size = pat.vector;
    double m = pat.mortar;
    double row = std::floor(p.y / size.y);
    bool odd = std::fmod(row, 2.0) != 0.0;
    double x = p.x + (odd ? size.x / 2 : 0.0);
    double z = p.z + (odd ? 0.0 : size.z / 2);
    auto inMortar = [&](double v, double s) {
        double f = v - s * std::floor(v / s);
        return f >= s - m;
    };
    return inMortar(x, size.x) || inMortar(p.y, size.y) || inMortar(z, size.z) ? 0.0 : 1.0;
}

/// hexagon: unit hexagons in the xz plane (vertices on the x axis), the cell around the lattice
/// point a (1.5, sqrt(3)/2) + b (0, sqrt(3)) coloured (2a + b) mod 3 (measured).
double Hexagon(const glm::dvec3& p) {
    const double h = std::sqrt(3.0);
    double a0 = std::round(p.x / 1.5);
    double best = std::numeric_limits<double>::infinity();
    double index = 0.0;
    for (double a = a0 - 1; a <= a0 + 1; a += 1) {
        double b0 = std::round((p.z - a * h / 2) / h);
        for (double b = b0 - 1; b <= b0 + 1; b += 1) {
            double dx = p.x - 1.5 * a, dz = p.z - (a * h / 2 + b * h);
            double d = dx * dx + dz * dz;
            if (d < best) {
                best = d;
                double k = std::fmod(2 * a + b, 3.0);
                index = k < 0 ? k + 3 : k;
            }
        }
    }
    return index;
}

/// The checker's cell parity with POV-Ray's offset (see checker.h): 0 or 1.
double CheckerIndex(const glm::dvec3& p) {
    constexpr double e = 1e-10;
    long long s = static_cast<long long>(std::floor(p.x + e)) +
                  static_cast<long long>(std::floor(p.y + e)) +
                  static_cast<long long>(std::floor(p.z + e));
    return (s & 1) ? 1.0 : 0.0;
}

/// spiral1: r + arms * (angle around z, from the -y axis, in turns) + z, with the classic
/// turbulence added as for marble (measured; triangle_wave by default).
double Spiral1(const scene::Pattern& pat, const glm::dvec3& p) {
    double r = std::sqrt(p.x * p.x + p.y * p.y);
    double turns = 0.0;
    if (r > 0) {
        turns = std::atan2(p.y, p.x) / kTwoPi + 0.25;
        turns -= std::floor(turns);
    }
    double turb = 0.0;
    if (pat.classicTurbulence >= 0) {
        const scene::Warp& t = ClassicTurbulence(pat);
        turb = t.turbulence.x * fn::Turbulence(p, Params(t), Generator(pat));
    }
    return r + pat.param * turns + p.z + turb;
}

/// The complex power z^e (e >= 2) by repeated multiplication, as an integer exponent.
void ComplexPower(double& zr, double& zi, int e) {
    double r = zr, i = zi;
    for (int k = 1; k < e; ++k) {
        double t = r * zr - i * zi;
        i = r * zi + i * zr;
        r = t;
    }
    zr = r;
    zi = i;
}

/// Colouring types 2..6 of both kinds: re, im, re^2, im^2 or |z| of the last z, times f.
double LastPointValue(int type, double f, double zr, double zi) {
    switch (type) {
        case 2: return zr * f;
        case 3: return zi * f;
        case 4: return zr * zr * f;
        case 5: return zi * zi * f;
        case 6: return std::sqrt(zr * zr + zi * zi) * f;
        default: return 0.0;
    }
}

/// The value of a point outside the set, escaped after `n` of `max` iterations at z.
double FractalExterior(const scene::Pattern& pat, int n, int max, double zr, double zi) {
    if (pat.exteriorType == 0) return pat.exteriorFactor;
    if (pat.exteriorType == 1) return static_cast<double>(n) / max;
    return LastPointValue(pat.exteriorType, pat.exteriorFactor, zr, zi);
}

/// The value of a point of the set (no escape): `minNorm` is the smallest |z|^2 of the orbit.
double FractalInterior(const scene::Pattern& pat, double minNorm, double zr, double zi) {
    if (pat.interiorType == 0) return pat.interiorFactor;
    if (pat.interiorType == 1) return std::sqrt(minNorm) * pat.interiorFactor;
    return LastPointValue(pat.interiorType, pat.interiorFactor, zr, zi);
}

/// mandel and julia: z <- z^exponent + c from z = (x, y) (mandel: c = (x, y), julia: the
/// pattern's constant) until |z|^2 > 4 or the iterations run out.
double Fractal(const scene::Pattern& pat, const glm::dvec3& p) {
    bool julia = pat.kind == PatternKind::Julia;
    double cr = julia ? pat.juliaParam.x : p.x, ci = julia ? pat.juliaParam.y : p.y;
    double zr = p.x, zi = p.y;
    int max = std::max(pat.iterations, 1);
    int e = std::clamp(static_cast<int>(pat.exponent), 2, 33);
    double minNorm = zr * zr + zi * zi;
    // The starting point is not tested: the count is of the iterations before the one that
    // escaped (measured with function { pattern { mandel N } }).
    for (int n = 0; n < max; ++n) {
        ComplexPower(zr, zi, e);
        zr += cr;
        zi += ci;
        double norm = zr * zr + zi * zi;
        if (norm > 4.0) return FractalExterior(pat, n, max, zr, zi);
        minNorm = std::min(minNorm, norm);
    }
    return FractalInterior(pat, minNorm, zr, zi);
}

/// The raw value before frequency, phase and wave.
double Raw(const scene::Pattern& pat, const glm::dvec3& p) {
    fn::NoiseGenerator g = Generator(pat);
    switch (pat.kind) {
        case PatternKind::Agate:
            return Agate(pat, p);
        case PatternKind::Bozo:
        case PatternKind::Spotted:
        case PatternKind::Bumps:
            return fn::Noise(p, g);
        case PatternKind::Dents: {
            double n = fn::Noise(p, g);
            return n * n * n;
        }
        case PatternKind::Gradient: {
            double v = glm::dot(p, pat.vector) / glm::length(pat.vector);
            return v >= 0 ? std::fmod(v, 1.0) : v;
        }
        case PatternKind::Granite:
            return Granite(p, g);
        case PatternKind::Leopard: {
            double v = (std::sin(p.x) + std::sin(p.y) + std::sin(p.z)) / 3.0;
            return v * v;
        }
        case PatternKind::Marble:
            return Marble(pat, p);
        case PatternKind::Onion:
            return std::fmod(glm::length(p), 1.0);
        case PatternKind::Radial:
            return Radial(p);
        case PatternKind::Wood:
            return Wood(pat, p);
        case PatternKind::Wrinkles:
            return Wrinkles(p, g);
        case PatternKind::Spherical:
            return std::max(0.0, 1.0 - glm::length(p));
        case PatternKind::Cylindrical:
            return std::max(0.0, 1.0 - std::sqrt(p.x * p.x + p.z * p.z));
        case PatternKind::Planar:
            return std::max(0.0, 1.0 - std::fabs(p.y));
        case PatternKind::Boxed:
            return std::max(0.0, 1.0 - std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}));
        case PatternKind::Checker:
            return CheckerIndex(p);
        case PatternKind::Ripples:
            return Ripples(pat, p, false);
        case PatternKind::Waves:
            return Ripples(pat, p, true);
        case PatternKind::Brick:
            return Brick(pat, p);
        case PatternKind::Hexagon:
            return Hexagon(p);
        case PatternKind::Spiral1:
            return Spiral1(pat, p);
        case PatternKind::Mandel:
        case PatternKind::Julia:
            return Fractal(pat, p);
        default:
            return 0.0;
    }
}

double Shape(WaveType wave, double v, double exponent) {
    switch (wave) {
        case WaveType::Ramp:
            return v;
        case WaveType::Triangle:
            return v < 0.5 ? 2.0 * v : 2.0 - 2.0 * v;
        case WaveType::Sine:
            return 0.5 + 0.5 * std::sin(kTwoPi * v);
        case WaveType::Scallop:
            return std::fabs(std::sin(std::numbers::pi * v));
        case WaveType::Cubic:
            return v * v * (3.0 - 2.0 * v);
        case WaveType::Poly:
            return std::pow(v, exponent);
    }
    return v;
}

scene::ColourMap Map(std::initializer_list<std::pair<double, glm::dvec3>> entries) {
    scene::ColourMap m;
    for (const auto& [v, c] : entries) m.entries.push_back({v, scene::Colour{c, 0, 0}});
    return m;
}

}  // namespace

/// The sources (POV-Ray's ten, measured): source i is the unit vector along DNoise(i, 0, 0);
/// its frequency (waves only) is r/32767 + 0.01 with r the i-th output of POV-Ray's generator
/// seeded with -560851967.
const WaveSource* WaveSources() {
    static const auto table = [] {
        std::array<WaveSource, kWaveSourceCount> t{};
        std::uint32_t next = static_cast<std::uint32_t>(-560851967);
        for (int i = 0; i < kWaveSourceCount; ++i) {
            t[static_cast<std::size_t>(i)].centre = glm::normalize(fn::DNoise(glm::dvec3(i, 0, 0)));
            next = next * 1812433253u + 12345u;
            t[static_cast<std::size_t>(i)].frequency =
                static_cast<double>((next >> 16) & 0x7fffu) / 32767.0 + 0.01;
        }
        return t;
    }();
    return table.data();
}

glm::dvec3 WarpedPoint(const scene::Pattern& pattern, const glm::dvec3& p) {
    return ApplyWarps(pattern, p);
}

bool IsListPattern(PatternKind kind) {
    return kind == PatternKind::Checker || kind == PatternKind::Brick ||
           kind == PatternKind::Hexagon;
}

WaveType DefaultWave(PatternKind kind) {
    switch (kind) {
        case PatternKind::Marble:
        case PatternKind::Wood:
        case PatternKind::Spiral1:
        case PatternKind::Spiral2:
            return WaveType::Triangle;
        default:
            return WaveType::Ramp;
    }
}

double PatternValue(const scene::Pattern& pat, const glm::dvec3& pIn) {
    if (!std::isfinite(pIn.x) || !std::isfinite(pIn.y) || !std::isfinite(pIn.z)) return 0.0;
    glm::dvec3 p = ApplyWarps(pat, pIn);
    double raw = Raw(pat, p);
    if (IsListPattern(pat.kind)) return raw;
    double v = raw * pat.frequency + pat.phase;
    v = std::fmod(v, 1.00001);
    if (v < 0.0) v -= std::floor(v);
    if (!std::isfinite(v)) return 0.0;
    return std::clamp(Shape(pat.waveSet ? pat.wave : DefaultWave(pat.kind), v, pat.waveExponent),
                      0.0, 1.0);
}

scene::Colour MapColour(const scene::ColourMap& map, double value) {
    const auto& e = map.entries;
    if (e.empty()) return {};
    MapSpan span = SearchMap(e, value);
    const scene::Colour& a = e[span.lo].colour;
    if (span.lo == span.hi) return a;
    const scene::Colour& b = e[span.hi].colour;
    scene::Colour c;
    c.rgb = a.rgb + (b.rgb - a.rgb) * span.t;
    c.filter = a.filter + (b.filter - a.filter) * span.t;
    c.transmit = a.transmit + (b.transmit - a.transmit) * span.t;
    return c;
}

const scene::ColourMap& DefaultColourMap(PatternKind kind) {
    // Built-in maps measured from the reference binary (eval_pigment of the bare pattern along
    // a ramp of values).
    static const scene::ColourMap grey = Map({{0.0, glm::dvec3(0.0)}, {1.0, glm::dvec3(1.0)}});
    static const scene::ColourMap marble = Map({{0.0, {0.9, 0.8, 0.8}},
                                                {0.9, {0.9, 0.08, 0.08}},
                                                {0.9, {0.0, 0.0, 0.0}},
                                                {1.0, {0.0, 0.0, 0.0}}});
    static const scene::ColourMap wood = Map({{0.0, {0.666, 0.312, 0.2}},
                                              {0.6, {0.666, 0.312, 0.2}},
                                              {0.6, {0.4, 0.1333, 0.066}},
                                              {1.0, {0.4, 0.1333, 0.066}}});
    static const scene::ColourMap radial =
        Map({{0.0, {0, 1, 1}}, {0.333, {1, 1, 0}}, {0.666, {1, 0, 1}}, {1.0, {0, 1, 1}}});
    static const scene::ColourMap bozo = Map({{0.0, {1, 1, 1}},
                                              {0.4, {1, 1, 1}},
                                              {0.4, {0, 1, 0}},
                                              {0.6, {0, 1, 0}},
                                              {0.6, {0, 0, 1}},
                                              {0.8, {0, 0, 1}},
                                              {0.8, {1, 0, 0}},
                                              {1.0, {1, 0, 0}}});
    static const scene::ColourMap agate = Map({{0.0, {1, 1, 1}},
                                               {0.5, {0.95, 0.75, 0.5}},
                                               {0.5, {0.9, 0.7, 0.5}},
                                               {0.6, {0.9, 0.7, 0.4}},
                                               {0.6, {1.0, 0.7, 0.4}},
                                               {1.0, {0.6, 0.3, 0.0}}});
    switch (kind) {
        case PatternKind::Bozo:
        case PatternKind::Spotted:
            return bozo;
        case PatternKind::Agate:
            return agate;
        case PatternKind::Marble:
            return marble;
        case PatternKind::Wood:
            return wood;
        case PatternKind::Radial:
            return radial;
        default:
            return grey;
    }
}

bool PigmentOpaque(const scene::Pigment& pigment) {
    auto opaque = [](const scene::Colour& c) { return c.filter == 0 && c.transmit == 0; };
    switch (pigment.kind) {
        case scene::PigmentKind::Solid:
            return opaque(pigment.colour);
        case scene::PigmentKind::Checker:
            return opaque(pigment.checker[0]) && opaque(pigment.checker[1]);
        case scene::PigmentKind::ImageMap:
            return false;
        case scene::PigmentKind::Pattern:
            break;
    }
    if (!pigment.pattern) return opaque(pigment.colour);
    if (pigment.pigmentMap) {
        for (const scene::PigmentMapEntry& e : pigment.pigmentMap->entries)
            if (!PigmentOpaque(e.pigment)) return false;
        return true;
    }
    if (IsListPattern(pigment.pattern->kind)) {
        for (int i = 0; i < pigment.listCount; ++i)
            if (!opaque(pigment.listColours[static_cast<std::size_t>(i)])) return false;
        return true;
    }
    const scene::ColourMap& map =
        pigment.colourMap ? *pigment.colourMap : DefaultColourMap(pigment.pattern->kind);
    for (const scene::MapEntry& e : map.entries)
        if (!opaque(e.colour)) return false;
    return true;
}

scene::Colour PatternColour(const scene::Pigment& pigment, const glm::dvec3& p) {
    if (!pigment.pattern) return pigment.colour;
    const scene::Pattern& pat = *pigment.pattern;
    double v = PatternValue(pat, p);
    if (IsListPattern(pat.kind)) {
        int n = std::max(pigment.listCount, 1);
        int i = std::clamp(static_cast<int>(v), 0, n - 1);
        return pigment.listColours[static_cast<std::size_t>(i)];
    }
    return MapColour(pigment.colourMap ? *pigment.colourMap : DefaultColourMap(pat.kind), v);
}

}  // namespace snell::render
