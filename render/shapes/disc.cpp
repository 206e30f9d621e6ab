#include "render/shapes/disc.h"

namespace snell::render {

bool Disc::OnAnnulus(const Ray& r, double t) const {
    double x = r.o.x + t * r.d.x, y = r.o.y + t * r.d.y;
    double rho2 = x * x + y * y;
    return rho2 >= hole2 && rho2 <= radius2;
}

Bounds3 Disc::ObjectBounds() const {
    // The surface is flat; a little thickness keeps the box non-degenerate for the SAH.
    return Bounds3(dvec3(-radius, -radius, 0), dvec3(radius, radius, 0)).Padded(Gamma(2));
}

bool Disc::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    if (r.d.z == 0) return false;
    double tHit = -r.o.z / r.d.z;
    if (!(tHit > 0 && tHit < tMax) || !OnAnnulus(r, tHit)) return false;
    *t = tHit;
    *part = 0;
    return true;
}

void Disc::ObjectSpans(const Ray& r, SpanList* out) const {
    Boundary lo{-kInfinity, this, 0, false, false}, hi{kInfinity, this, 0, false, false};
    if (r.d.z == 0) {
        if (r.o.z < 0) out->push_back(Span{lo, hi});
        return;
    }
    double tHit = -r.o.z / r.d.z;
    Boundary face{tHit, this, 0, false, OnAnnulus(r, tHit)};
    if (r.d.z > 0)
        out->push_back(Span{lo, face});
    else
        out->push_back(Span{face, hi});
}

void Disc::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                          LocalGeometry* g) const {
    dvec3 p = r(t);
    p.z = 0;
    g->p = p;
    g->n = dvec3(0, 0, 1);
    g->pErr = dvec3(Gamma(5) * (std::abs(r.o.x) + std::abs(t * r.d.x)),
                    Gamma(5) * (std::abs(r.o.y) + std::abs(t * r.d.y)), 0.0);
    if (derivatives) {
        g->dpdu = dvec3(1, 0, 0);
        g->dpdv = dvec3(0, 1, 0);
    }
}

}  // namespace snell::render
