#pragma once

#include <glm/vec3.hpp>

/// POV-Ray 3.7's solid noise, the one implementation in snell: patterns (bozo, granite,
/// turbulence...) in the renderer and functions.inc's f_noise3d & co. in the function VM both
/// call these. Values match POV-Ray's to rounding (tests/function checks them against numbers
/// printed by the reference binary, tests/povray against its pictures).
///
/// The lattice noise is DKBTrace's: each integer lattice point gets, through a 4096-entry
/// permutation (shuffled by POV-Ray's LCG from seed 0), four consecutive entries of a fixed
/// 267-entry table (a constant and a gradient); the point's value is the s-curve
/// (3t^2 - 2t^3) weighted sum of the eight corners' linear functions.
///
/// functions.inc's f_noise3d(x, y, z) is Noise(p, G) with G the global_settings
/// noise_generator (default 2), measured against the reference binary.
namespace snell::fn {

/// POV-Ray's noise_generator values.
enum class NoiseGenerator : int {
    Original = 1,        ///< POV-Ray 3.1's: offset by 0.5, clipped to [0, 1] (plateaus)
    RangeCorrected = 2,  ///< the default: stretched to about [0, 1] before clipping
    /// POV-Ray's "Perlin noise": not reproduced yet (its lattice differs from Perlin's 2002
    /// reference); computed as RangeCorrected until it is.
    Perlin = 3,
};

/// A noise_generator number (1, 2, 3) as the enum; anything else is RangeCorrected.
NoiseGenerator NoiseGeneratorFrom(int n);

/// POV-Ray's Noise(): scalar noise in [0, 1]. Non-finite points give 0.5.
double Noise(const glm::dvec3& p, NoiseGenerator generator = NoiseGenerator::RangeCorrected);

/// POV-Ray's DNoise(): vector noise, each component about [-1, 1] (mean near 0). Non-finite
/// points give zero. (POV-Ray uses the original lattice for it whatever the generator.)
glm::dvec3 DNoise(const glm::dvec3& p);

/// Octave sums after POV-Ray's turbulence (octaves, omega, lambda).
struct TurbulenceParams {
    int octaves = 6;
    double omega = 0.5;
    double lambda = 2.0;
};

/// POV-Ray's scalar Turbulence(), as marble, agate and friends use it: the sum over octaves
/// i = 0..octaves-1 of omega^i * noise(lambda^i * p), where noise is Noise() for the original
/// generator and 2 * Noise() - 0.5 for the others (the first octave clipped to [0, 1]).
double Turbulence(const glm::dvec3& p, const TurbulenceParams& t, NoiseGenerator generator);

/// POV-Ray's DTurbulence(): the vector sum over octaves of omega^i * DNoise(lambda^i * p), the
/// displacement of the `turbulence` warp (times the turbulence amount per axis).
glm::dvec3 DTurbulence(const glm::dvec3& p, const TurbulenceParams& t);

}  // namespace snell::fn
