#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>

/// Sample placement for the render driver: deterministic jitter, stratified offsets and the
/// colour distance POV-Ray's anti-aliasing thresholds are measured in. Nothing here keeps state:
/// every value is a pure function of integer coordinates, so any thread computing a sample gets
/// the same bits.
namespace snell::render {

/// Mixes three integers into 64 well-distributed bits (a counter-based hash, no shared RNG).
std::uint64_t SampleHash(std::int64_t x, std::int64_t y, std::uint64_t stream);

/// Maps the top 53 bits of a hash to [0, 1).
inline double HashToUnit(std::uint64_t h) {
    return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

/// Jitter in [-0.5, 0.5)^2 for the sample at integer lattice point (x, y) of a sample grid,
/// POV-Ray's Jitter2d role: a fixed function of position, so re-rendering gives the same image
/// and a lattice point shared by two pixels gets the same offset in both. `stream` separates
/// grids (anti-aliasing method, stratified rate) that would otherwise share lattice points.
glm::dvec2 Jitter2d(std::int64_t x, std::int64_t y, std::uint64_t stream);

/// Offset of stratum (i, j) of a k x k grid inside pixel (px, py), in pixel units relative to
/// the pixel centre, each coordinate in (-0.5, 0.5). `jitter` in [0, 1] scales the random move
/// inside the stratum (0 = stratum centres, 1 = uniform over the stratum).
glm::dvec2 StratifiedOffset(int px, int py, int i, int j, int k, double jitter);

/// The colour POV-Ray compares against the anti-aliasing threshold: each linear channel
/// encoded with 1/gamma (POV-Ray 3.7's Antialias_Gamma, 2.5 by default). Negative channels
/// count as 0. Single precision, as POV-Ray's colours are.
class AaGamma {
  public:
    explicit AaGamma(double gamma);
    glm::vec3 Encode(const glm::vec3& linear) const;

  private:
    float inverse;
};

/// |dr| + |dg| + |db| of two gamma-encoded colours (POV-Ray's Colour_Distance for rgb).
inline float ColourDistance(const glm::vec3& a, const glm::vec3& b) {
    glm::vec3 d = a - b;
    return (d.x < 0 ? -d.x : d.x) + (d.y < 0 ? -d.y : d.y) + (d.z < 0 ? -d.z : d.z);
}

/// Rounds a requested sample count to the nearest k*k (at least 1) and returns k.
int StratifiedGridSize(int samplesPerPixel);

}  // namespace snell::render
