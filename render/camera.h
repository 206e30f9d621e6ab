#pragma once

#include "render/ray.h"
#include "scene/scene.h"

namespace snell::render {

/// POV-Ray's perspective camera after the interpreter folded look_at, angle, sky and
/// handedness into location/direction/right/up: the ray through image point (u, v) (u right,
/// v down, in [0,1]) has direction direction + (u - 0.5) right + (0.5 - v) up, normalised.
class PerspectiveCamera {
  public:
    explicit PerspectiveCamera(const scene::Camera& camera) : camera(camera) {}

    /// The ray through (u, v); with `differentials` the neighbouring rays at (u + du, v) and
    /// (u, v + dv) ride along (the lecture's dD/dx of the perspective camera). Returns false
    /// for a degenerate camera (zero direction).
    bool GenerateRay(double u, double v, double du, double dv, bool differentials,
                     RayDifferential* ray) const;

  private:
    bool Orthographic(double u, double v, double du, double dv, bool differentials,
                      RayDifferential* ray) const;
    dvec3 Origin(double u, double v) const {
        return camera.location + (u - 0.5) * camera.right + (0.5 - v) * camera.up;
    }
    dvec3 Direction(double u, double v) const {
        return camera.direction + (u - 0.5) * camera.right + (0.5 - v) * camera.up;
    }
    scene::Camera camera;
};

}  // namespace snell::render
