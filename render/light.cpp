#include "render/render_scene.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace snell::render {

namespace {

/// 0 below `low`, 1 from `high` on, the smooth cubic 3t^2 - 2t^3 between (POV-Ray's spotlight
/// edge, measured).
double SmoothStep(double low, double high, double x) {
    if (x < low) return 0.0;
    if (x >= high) return 1.0;
    double t = (x - low) / (high - low);
    return t * t * (3.0 - 2.0 * t);
}

}  // namespace

RenderLight RenderLight::From(const scene::Light& l) {
    RenderLight r;
    r.position = l.position;
    r.colour = l.colour;
    r.shadowless = l.shadowless;
    r.spot = l.spotlight;
    r.parallel = l.parallel;
    dvec3 axis = l.pointAt - l.position;
    double len = glm::length(axis);
    r.axis = len > 0 ? axis / len : dvec3(0, 0, 1);
    r.cosRadius = std::cos(glm::radians(l.radius));
    // A falloff inside the radius is the radius (a hard edge there, measured).
    r.cosFalloff = std::cos(glm::radians(std::max(l.falloff, l.radius)));
    r.tightness = l.tightness;
    if (l.fadeDistance > 0 && l.fadePower > 0) {
        r.fadeDistance = l.fadeDistance;
        r.fadePower = l.fadePower;
    }
    return r;
}

double RenderLight::Attenuation(const dvec3& toLight, double dist) const {
    double a = 1.0;
    if (spot) {
        double c = -glm::dot(toLight, axis);
        if (!(c > 0)) return 0.0;
        if (tightness > 0) a = std::pow(c, tightness);
        a *= SmoothStep(cosFalloff, cosRadius, c);
    }
    if (fadePower > 0 && !parallel) a *= 2.0 / (1.0 + std::pow(dist / fadeDistance, fadePower));
    return a;
}

}  // namespace snell::render
