#pragma once

#include "render/math.h"

#include <glm/vec3.hpp>

#include <cstdint>

namespace snell::render {

/// A ray o + t d for t in (0, tMax). Directions of rays the integrator shoots are unit length
/// (POV-Ray's shading formulas assume it); shapes accept any non-zero direction because rays
/// mapped into object space are scaled by the object's transform.
struct Ray {
    dvec3 o{0.0};
    dvec3 d{0, 0, 1};
    double tMax = kInfinity;
    /// Which objects cannot see this ray (Shape::kHiddenFrom* bits: camera, reflection rays).
    std::uint8_t hidden = 0;

    Ray() = default;
    Ray(const dvec3& origin, const dvec3& direction, double tMax = kInfinity)
        : o(origin), d(direction), tMax(tMax) {}

    dvec3 operator()(double t) const { return o + t * d; }
};

/// A ray with the two neighbouring rays of the image footprint (Igehy 1999, pbrt's
/// RayDifferential). The integrator fills the offsets only for scenes with filtered textures
/// (FeatureReport::differentials); otherwise hasDifferentials stays false and nothing is paid.
struct RayDifferential : Ray {
    bool hasDifferentials = false;
    dvec3 rxOrigin{0.0}, ryOrigin{0.0};
    dvec3 rxDirection{0.0}, ryDirection{0.0};
    /// TextureFilter::Distance only (else zero): the path length from the camera to this
    /// ray's origin, and the camera's spread angle per sample (radians).
    double distance = 0.0;
    double spread = 0.0;

    RayDifferential() = default;
    explicit RayDifferential(const Ray& ray) : Ray(ray) {}
    RayDifferential(const dvec3& origin, const dvec3& direction, double tMax = kInfinity)
        : Ray(origin, direction, tMax) {}

    /// Scales the footprint to the sample spacing (1 / sqrt(spp) as pbrt does).
    void ScaleDifferentials(double s) {
        rxOrigin = o + (rxOrigin - o) * s;
        ryOrigin = o + (ryOrigin - o) * s;
        rxDirection = d + (rxDirection - d) * s;
        ryDirection = d + (ryDirection - d) * s;
    }
};

}  // namespace snell::render
