#include "render/aov.h"

#include "render/image_io.h"
#include "render/material.h"
#include "render/render_driver.h"
#include "render/texture/texture_context.h"

#include <algorithm>
#include <cmath>

namespace snell::render {

namespace {

/// Keeps a width finite and non-negative: the guards upstream should already ensure it.
double SafeWidth(double w) { return std::isfinite(w) && w > 0 ? w : 0.0; }

}  // namespace

double PatternFootprint(const Material& material, scene::TextureFilter filter,
                        const SurfaceInteraction& si, double distanceWidth) {
    if (filter == scene::TextureFilter::None) filter = scene::TextureFilter::Differentials;
    TextureContext ctx = TextureContext::FromWorld(material.worldFromPigmentTransform, si.p,
                                                   si.dpdx, si.dpdy, si.n, filter, distanceWidth);
    Footprint fp = FootprintOf(ctx);
    if (fp.cube > 0) return SafeWidth(fp.cube);
    return SafeWidth(std::max(glm::length(fp.dpdx), glm::length(fp.dpdy)));
}

void RecordHitFootprint(const SurfaceInteraction& si, SampleAovs* aovs) {
    if (aovs->footprintFromHit || aovs->footprintFromLookup) return;
    aovs->footprintFromHit = true;
    aovs->footprint = SafeWidth(std::max(glm::length(si.dpdx), glm::length(si.dpdy)));
}

void RecordLookupFootprint(const Material& material, scene::TextureFilter filter,
                           const SurfaceInteraction& si, double distanceWidth, SampleAovs* aovs) {
    if (aovs->footprintFromLookup) return;
    aovs->footprintFromLookup = true;
    aovs->footprint = PatternFootprint(material, filter, si, distanceWidth);
}

AovAccumulator::AovAccumulator(const AovSet& set, int width, int height)
    : set(set), width(width), height(height) {
    std::size_t n = set.Any() ? static_cast<std::size_t>(width) * height : 0;
    count.assign(n, 0);
    if (set.footprint) footprintSum.assign(n, 0.0);
}

void AovAccumulator::Add(int x, int y, const SampleAovs& sample) {
    if (!set.Any()) return;
    std::size_t i = static_cast<std::size_t>(y) * width + x;
    ++count[i];
    if (set.footprint) footprintSum[i] += sample.footprint;
}

AovImages AovAccumulator::Resolve() const {
    AovImages out;
    out.width = width;
    out.height = height;
    if (set.footprint) {
        out.footprint.resize(footprintSum.size());
        for (std::size_t i = 0; i < footprintSum.size(); ++i)
            out.footprint[i] = count[i] > 0 ? static_cast<float>(footprintSum[i] / count[i]) : 0.f;
    }
    return out;
}

namespace {

/// A blue-green-yellow ramp (sRGB-encoded stops, roughly viridis) at t in [0, 1].
dvec3 Ramp(double t) {
    static const dvec3 kStops[] = {{0.267, 0.005, 0.329},
                                   {0.231, 0.322, 0.545},
                                   {0.129, 0.569, 0.549},
                                   {0.369, 0.788, 0.384},
                                   {0.993, 0.906, 0.144}};
    constexpr int kLast = 4;
    double x = std::clamp(t, 0.0, 1.0) * kLast;
    int i = std::min(static_cast<int>(x), kLast - 1);
    double f = x - i;
    return kStops[i] + (kStops[i + 1] - kStops[i]) * f;
}

}  // namespace

Image FootprintFalseColour(const AovImages& aovs, double* lo, double* hi) {
    Image img;
    img.width = aovs.width;
    img.height = aovs.height;
    img.pixels.assign(aovs.footprint.size(), glm::vec3(0.0f));
    std::vector<float> positive;
    for (float w : aovs.footprint)
        if (w > 0 && std::isfinite(w)) positive.push_back(w);
    *lo = *hi = 0.0;
    if (positive.empty()) return img;
    // Percentiles, so a few huge footprints at silhouettes do not squeeze the scale.
    std::sort(positive.begin(), positive.end());
    auto at = [&](double q) {
        return static_cast<double>(positive[static_cast<std::size_t>(q * (positive.size() - 1))]);
    };
    *lo = at(0.01);
    *hi = at(0.99);
    double logLo = std::log(*lo), span = std::log(*hi) - logLo;
    for (std::size_t i = 0; i < aovs.footprint.size(); ++i) {
        float w = aovs.footprint[i];
        if (!(w > 0) || !std::isfinite(w)) continue;
        double t = span > 0 ? (std::log(static_cast<double>(w)) - logLo) / span : 0.5;
        dvec3 c = Ramp(t);
        img.pixels[i] =
            glm::vec3(static_cast<float>(DecodeSrgb(c.x)), static_cast<float>(DecodeSrgb(c.y)),
                      static_cast<float>(DecodeSrgb(c.z)));
    }
    return img;
}

Image FootprintImage(const AovImages& aovs) {
    Image img;
    img.width = aovs.width;
    img.height = aovs.height;
    img.pixels.resize(aovs.footprint.size());
    for (std::size_t i = 0; i < aovs.footprint.size(); ++i)
        img.pixels[i] = glm::vec3(aovs.footprint[i]);
    return img;
}

}  // namespace snell::render
