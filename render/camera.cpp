#include "render/camera.h"

namespace snell::render {

bool PerspectiveCamera::GenerateRay(double u, double v, double du, double dv, bool differentials,
                                    RayDifferential* ray) const {
    if (camera.orthographic) return Orthographic(u, v, du, dv, differentials, ray);
    dvec3 d = Direction(u, v);
    double len = glm::length(d);
    if (!(len > 0) || !std::isfinite(len)) return false;
    *ray = RayDifferential(camera.location, d / len);
    if (differentials) {
        dvec3 dx = Direction(u + du, v), dy = Direction(u, v + dv);
        double lx = glm::length(dx), ly = glm::length(dy);
        if (lx > 0 && ly > 0 && std::isfinite(lx) && std::isfinite(ly)) {
            ray->hasDifferentials = true;
            ray->rxOrigin = ray->ryOrigin = camera.location;
            ray->rxDirection = dx / lx;
            ray->ryDirection = dy / ly;
        }
    }
    return true;
}

bool PerspectiveCamera::Orthographic(double u, double v, double du, double dv, bool differentials,
                                     RayDifferential* ray) const {
    double len = glm::length(camera.direction);
    if (!(len > 0) || !std::isfinite(len)) return false;
    dvec3 d = camera.direction / len;
    *ray = RayDifferential(Origin(u, v), d);
    if (differentials) {
        ray->hasDifferentials = true;
        ray->rxOrigin = Origin(u + du, v);
        ray->ryOrigin = Origin(u, v + dv);
        ray->rxDirection = ray->ryDirection = d;
    }
    return true;
}

}  // namespace snell::render
