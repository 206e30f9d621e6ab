#include "render/camera.h"

namespace snell::render {

bool PerspectiveCamera::GenerateRay(double u, double v, double du, double dv, bool differentials,
                                    RayDifferential* ray) const {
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

}  // namespace snell::render
