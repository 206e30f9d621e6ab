#include "render/sampler.h"

#include <algorithm>
#include <cmath>

namespace snell::render {

namespace {

// A 64-bit finalizer (xor-shift-multiply rounds): every input bit affects every output bit, so
// neighbouring lattice points get unrelated jitter.
std::uint64_t Mix(std::uint64_t v) {
    v ^= v >> 30;
    v *= 0xbf58476d1ce4e5b9ull;
    v ^= v >> 27;
    v *= 0x94d049bb133111ebull;
    v ^= v >> 31;
    return v;
}

}  // namespace

std::uint64_t SampleHash(std::int64_t x, std::int64_t y, std::uint64_t stream) {
    std::uint64_t h = Mix(static_cast<std::uint64_t>(x) + 0x9e3779b97f4a7c15ull);
    h = Mix(h ^ (static_cast<std::uint64_t>(y) + 0x632be59bd9b4e019ull));
    return Mix(h ^ (stream * 0xd1b54a32d192ed03ull + 0x8cb92ba72f3d8dd7ull));
}

glm::dvec2 Jitter2d(std::int64_t x, std::int64_t y, std::uint64_t stream) {
    std::uint64_t h = SampleHash(x, y, stream);
    // Two independent values from one hash: the second is a further mix of the first.
    return {HashToUnit(h) - 0.5, HashToUnit(Mix(h + 0x5851f42d4c957f2dull)) - 0.5};
}

glm::dvec2 StratifiedOffset(int px, int py, int i, int j, int k, double jitter) {
    // Stream k keeps the grids of different rates independent (spp 4 is not a subset of 16).
    glm::dvec2 r = Jitter2d(static_cast<std::int64_t>(px) * k + i,
                            static_cast<std::int64_t>(py) * k + j, 0x5157ull + k);
    double inv = 1.0 / k;
    return {(i + 0.5 + jitter * r.x) * inv - 0.5, (j + 0.5 + jitter * r.y) * inv - 0.5};
}

AaGamma::AaGamma(double gamma) : inverse(gamma > 0 ? static_cast<float>(1.0 / gamma) : 1.0f) {}

glm::vec3 AaGamma::Encode(const glm::vec3& linear) const {
    auto one = [this](float c) { return c > 0.0f ? std::pow(c, inverse) : 0.0f; };
    return {one(linear.x), one(linear.y), one(linear.z)};
}

int StratifiedGridSize(int samplesPerPixel) {
    int k = static_cast<int>(std::lround(std::sqrt(std::max(1, samplesPerPixel))));
    return std::max(1, k);
}

}  // namespace snell::render
