#include "render/shapes/plane.h"

#include "render/shapes/sphere.h"

namespace snell::render {

Bounds3 Plane::ObjectBounds() const {
    // The solid is a half-space; only an axis-aligned one has a (half-infinite) box.
    Bounds3 b = Bounds3::Infinite();
    for (int axis = 0; axis < 3; ++axis) {
        int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        if (normal[a1] != 0 || normal[a2] != 0 || normal[axis] == 0) continue;
        double bound = distance / normal[axis];
        if (normal[axis] > 0)
            b.max[axis] = NextUp(bound);
        else
            b.min[axis] = NextDown(bound);
    }
    return b;
}

bool Plane::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double denom = glm::dot(normal, r.d);
    if (denom == 0) return false;
    double tHit = (distance - glm::dot(normal, r.o)) / denom;
    if (!(tHit > 0 && tHit < tMax)) return false;
    *t = tHit;
    *part = 0;
    return true;
}

void Plane::ObjectSpans(const Ray& r, SpanList* out) const {
    double denom = glm::dot(normal, r.d);
    Boundary lo{-kInfinity, this, 0, false, false}, hi{kInfinity, this, 0, false, false};
    if (denom == 0) {
        if (glm::dot(normal, r.o) < distance) out->push_back(Span{lo, hi});
        return;
    }
    double tHit = (distance - glm::dot(normal, r.o)) / denom;
    Boundary face{tHit, this, 0, false, true};
    if (denom > 0)
        out->push_back(Span{lo, face});  // leaving the half-space
    else
        out->push_back(Span{face, hi});
}

bool Plane::ObjectInside(const dvec3& p) const { return glm::dot(normal, p) < distance; }

void Plane::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                           LocalGeometry* g) const {
    dvec3 p = r(t);
    // Project onto the plane, so the point is as good as the plane equation allows.
    p -= (glm::dot(normal, p) - distance) * normal;
    g->p = p;
    g->n = normal;
    double s = std::abs(distance) + glm::dot(Abs(normal), Abs(p));
    g->pErr = Gamma(6) * (Abs(p) + dvec3(s));
    if (derivatives) OrthonormalBasis(normal, &g->dpdu, &g->dpdv);  // flat: dn = 0
}

}  // namespace snell::render
