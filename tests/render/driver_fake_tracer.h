#pragma once

#include "render/render_driver.h"
#include "render/tracer.h"

#include <atomic>
#include <cstring>
#include <functional>
#include <utility>

/// A Tracer with a radiance function chosen by the test, so the driver is tested without the
/// ray-tracing core: it counts camera rays and records the footprint it was given.
namespace snell::render::testing {

class FakeTracer : public Tracer {
  public:
    using Radiance = std::function<glm::dvec3(double u, double v)>;

    explicit FakeTracer(Radiance f) : radiance(std::move(f)) {}

    using Tracer::TraceCamera;  // the AOV overload keeps the base's default (no AOVs)

    glm::dvec3 TraceCamera(double u, double v, double du, double dv,
                           RayStats& stats) const override {
        ++stats.cameraRays;
        stats.footprintSum += du + dv;
        calls.fetch_add(1, std::memory_order_relaxed);
        if (onCall) onCall(calls.load(std::memory_order_relaxed));
        return radiance(u, v);
    }
    const FeatureReport& Features() const override { return features; }
    double BuildSeconds() const override { return 0.0; }
    std::size_t MemoryBytes() const override { return sizeof(*this); }

    /// Called after every sample with the number of samples so far (e.g. to cancel).
    std::function<void(long)> onCall;
    mutable std::atomic<long> calls{0};

  private:
    Radiance radiance;
    FeatureReport features;
};

/// True if the two images have the same size and the same bits.
inline bool BitwiseEqual(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(glm::vec3)) == 0;
}

}  // namespace snell::render::testing
