#include "function/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace snell::fn {

namespace {

/// See rtable.inc for where the numbers come from.
constexpr double kRTable[267] = {
#include "function/rtable.inc"
};

/// The lattice hash: 0..4095 shuffled back to front by POV-Ray's generator (seed 0, the LCG
/// x' = 1812433253 x + 12345 in 32 bits, output (x' >> 16) & 0x7fff), each swap with entry
/// output % 4096 (DKBTrace's noise table initialisation).
struct HashTable {
    std::array<std::uint16_t, 4096> t{};
    HashTable() {
        for (int i = 0; i < 4096; ++i)
            t[static_cast<std::size_t>(i)] = static_cast<std::uint16_t>(i);
        std::uint32_t next = 0;
        for (int i = 4095; i >= 0; --i) {
            next = next * 1812433253u + 12345u;
            int j = static_cast<int>((next >> 16) & 0x7fffu) % 4096;
            std::swap(t[static_cast<std::size_t>(i)], t[static_cast<std::size_t>(j)]);
        }
    }
};
const HashTable kHash;

inline int Hash2(int a, int b) {
    return kHash.t[static_cast<std::size_t>(kHash.t[a & 0xfff] ^ (b & 0xfff))];
}
/// Index of the corner's quadruple in kRTable.
inline int Hash1(int h, int c) { return kHash.t[static_cast<std::size_t>(h ^ (c & 0xfff))] & 0xff; }

inline double SCurve(double a) { return a * a * (3.0 - 2.0 * a); }

/// The lattice cell of one coordinate: its integer corner (as POV-Ray, offset by 10000 so the
/// hash sees non-negative numbers) and the fraction.
struct Axis {
    int i, j;       ///< corner indices (masked to 12 bits)
    double lo, hi;  ///< offsets from the two corners (f and f - 1)
    double s;       ///< s-curve weight of the upper corner
};

inline Axis AxisOf(double x) {
    double f = std::floor(x);
    Axis a;
    long long k = static_cast<long long>(f) + 10000;
    a.i = static_cast<int>(k & 0xfff);
    a.j = static_cast<int>((k + 1) & 0xfff);
    a.lo = x - f;
    a.hi = a.lo - 1.0;
    a.s = SCurve(a.lo);
    return a;
}

inline bool Finite(const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// Coordinates beyond this are folded back by whole hash periods (4096) so the fraction keeps
/// its precision and the int conversion is defined; the noise is 4096-periodic anyway.
constexpr double kFold = 1e9;
inline double Fold(double x) {
    if (std::fabs(x) < kFold) return x;
    return std::fmod(x, 4096.0);
}

/// The lattice sum of DKBTrace's noise, range about [-0.5, 0.5] (before POV-Ray's offsets).
double LatticeSum(const glm::dvec3& p) {
    Axis X = AxisOf(Fold(p.x)), Y = AxisOf(Fold(p.y)), Z = AxisOf(Fold(p.z));
    double sum = 0.0;
    const int hxy[4] = {Hash2(X.i, Y.i), Hash2(X.j, Y.i), Hash2(X.i, Y.j), Hash2(X.j, Y.j)};
    for (int c = 0; c < 8; ++c) {
        bool ux = c & 1, uy = c & 2, uz = c & 4;
        double w = (ux ? X.s : 1.0 - X.s) * (uy ? Y.s : 1.0 - Y.s) * (uz ? Z.s : 1.0 - Z.s);
        const double* m = &kRTable[Hash1(hxy[c & 3], uz ? Z.j : Z.i)];
        sum += w * (m[0] * 0.5 + m[1] * (ux ? X.hi : X.lo) + m[2] * (uy ? Y.hi : Y.lo) +
                    m[3] * (uz ? Z.hi : Z.lo));
    }
    return sum;
}

}  // namespace

NoiseGenerator NoiseGeneratorFrom(int n) {
    if (n == 1) return NoiseGenerator::Original;
    if (n == 3) return NoiseGenerator::Perlin;
    return NoiseGenerator::RangeCorrected;
}

double Noise(const glm::dvec3& p, NoiseGenerator generator) {
    if (!Finite(p)) return 0.5;
    double sum = LatticeSum(p);
    if (generator != NoiseGenerator::Original)
        sum = (sum + 1.05242) * 0.48985582;
    else
        sum += 0.5;
    return std::clamp(sum, 0.0, 1.0);
}

glm::dvec3 DNoise(const glm::dvec3& p) {
    if (!Finite(p)) return glm::dvec3(0.0);
    Axis X = AxisOf(Fold(p.x)), Y = AxisOf(Fold(p.y)), Z = AxisOf(Fold(p.z));
    glm::dvec3 sum(0.0);
    const int hxy[4] = {Hash2(X.i, Y.i), Hash2(X.j, Y.i), Hash2(X.i, Y.j), Hash2(X.j, Y.j)};
    for (int c = 0; c < 8; ++c) {
        bool ux = c & 1, uy = c & 2, uz = c & 4;
        double w = (ux ? X.s : 1.0 - X.s) * (uy ? Y.s : 1.0 - Y.s) * (uz ? Z.s : 1.0 - Z.s);
        double dx = ux ? X.hi : X.lo, dy = uy ? Y.hi : Y.lo, dz = uz ? Z.hi : Z.lo;
        const double* m = &kRTable[Hash1(hxy[c & 3], uz ? Z.j : Z.i)];
        for (int k = 0; k < 3; ++k, m += 4)
            sum[k] += w * (m[0] * 0.5 + m[1] * dx + m[2] * dy + m[3] * dz);
    }
    return sum;
}

double Turbulence(const glm::dvec3& p, const TurbulenceParams& t, NoiseGenerator generator) {
    auto octave = [&](const glm::dvec3& q) {
        double n = Noise(q, generator);
        return generator == NoiseGenerator::Original ? n : 2.0 * n - 0.5;
    };
    double value = octave(p);
    // The first octave is clipped to [0, 1] (measured: where 2 Noise - 1/2 is negative POV-Ray
    // uses 0); later octaves are not.
    if (generator != NoiseGenerator::Original) value = std::clamp(value, 0.0, 1.0);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i) {
        value += o * octave(p * l);
        l *= t.lambda;
        o *= t.omega;
    }
    return value;
}

glm::dvec3 DTurbulence(const glm::dvec3& p, const TurbulenceParams& t) {
    glm::dvec3 sum = DNoise(p);
    double l = t.lambda, o = t.omega;
    for (int i = 2; i <= t.octaves; ++i) {
        sum += o * DNoise(p * l);
        l *= t.lambda;
        o *= t.omega;
    }
    return sum;
}

}  // namespace snell::fn
