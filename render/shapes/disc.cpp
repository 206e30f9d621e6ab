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
    FlatFaceSpans(r, this, [&](double t) { return OnAnnulus(r, t); }, out);
}

void Disc::ObjectGeometry(const Ray& r, double t, std::uint32_t, bool derivatives,
                          LocalGeometry* g) const {
    FlatFaceGeometry(r, t, derivatives, g);
}

}  // namespace snell::render
