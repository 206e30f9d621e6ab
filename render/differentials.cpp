#include "render/differentials.h"

namespace snell::render {

namespace {

bool Usable(const dvec3& v) { return IsFinite(v) && glm::length(v) <= kMaxDifferential; }

/// du/dx, dv/dx of a tangent-plane offset `dp`: the least-squares solution of
/// dp = dpdu du + dpdv dv (exact for dp in the tangent plane). Zero for a degenerate
/// parametrisation (a pole), which makes the normal derivative zero there.
void SurfaceOffsets(const SurfaceInteraction& si, const dvec3& dp, double* du, double* dv) {
    double a11 = glm::dot(si.dpdu, si.dpdu), a12 = glm::dot(si.dpdu, si.dpdv),
           a22 = glm::dot(si.dpdv, si.dpdv);
    double b1 = glm::dot(si.dpdu, dp), b2 = glm::dot(si.dpdv, dp);
    double det = a11 * a22 - a12 * a12;
    // Relative test: the columns may be long or short, but must not be (nearly) parallel.
    if (!(std::abs(det) > 1e-12 * a11 * a22) || !std::isfinite(det)) {
        *du = *dv = 0.0;
        return;
    }
    *du = (a22 * b1 - a12 * b2) / det;
    *dv = (a11 * b2 - a12 * b1) / det;
    if (!std::isfinite(*du) || !std::isfinite(*dv)) *du = *dv = 0.0;
}

/// dN/dx and dN/dy of the unit normal `n` (which may face against si.n).
void NormalDerivatives(const SurfaceInteraction& si, const dvec3& n, dvec3* dndx, dvec3* dndy) {
    *dndx = *dndy = dvec3(0.0);
    if (!si.hasDerivatives) return;
    double sign = glm::dot(n, si.n) < 0 ? -1.0 : 1.0;
    double du, dv;
    SurfaceOffsets(si, si.dpdx, &du, &dv);
    *dndx = sign * (si.dndu * du + si.dndv * dv);
    SurfaceOffsets(si, si.dpdy, &du, &dv);
    *dndy = sign * (si.dndu * du + si.dndv * dv);
}

/// Sets out's neighbour rays from the origin and direction changes, or drops them.
void SetOrDrop(const dvec3& dodx, const dvec3& dody, const dvec3& dddx, const dvec3& dddy,
               RayDifferential* out) {
    out->hasDifferentials = false;
    if (!Usable(dodx) || !Usable(dody) || !Usable(dddx) || !Usable(dddy)) return;
    out->rxOrigin = out->o + dodx;
    out->ryOrigin = out->o + dody;
    out->rxDirection = out->d + dddx;
    out->ryDirection = out->d + dddy;
    out->hasDifferentials = true;
}

}  // namespace

bool TransferDifferentials(const RayDifferential& ray, SurfaceInteraction* si) {
    si->dpdx = si->dpdy = dvec3(0.0);
    if (!ray.hasDifferentials) return false;
    // Each neighbour meets the tangent plane dot(n, x - p) = 0 at t = dot(n, p - o) / dot(n, d):
    // the finite form of dP/dx + dt/dx D with dt/dx = -dot(dP/dx + t dD/dx, N) / dot(D, N).
    auto onPlane = [&](const dvec3& o, const dvec3& d, dvec3* dp) {
        double dn = glm::dot(si->n, d);
        double len = glm::length(d);
        // A neighbour (nearly) parallel to the plane: the footprint is unbounded (grazing).
        if (!(std::abs(dn) > 1e-9 * len)) return false;
        double t = glm::dot(si->n, si->p - o) / dn;
        *dp = o + t * d - si->p;
        return std::isfinite(t) && Usable(*dp);
    };
    dvec3 dx, dy;
    if (!onPlane(ray.rxOrigin, ray.rxDirection, &dx) ||
        !onPlane(ray.ryOrigin, ray.ryDirection, &dy))
        return false;
    si->dpdx = dx;
    si->dpdy = dy;
    return true;
}

void ReflectDifferentials(const RayDifferential& in, const SurfaceInteraction& si,
                          const dvec3& n, RayDifferential* out) {
    out->hasDifferentials = false;
    if (!in.hasDifferentials) return;
    dvec3 dndx, dndy;
    NormalDerivatives(si, n, &dndx, &dndy);
    const dvec3& d = in.d;
    double dn = glm::dot(d, n);
    // R = D - 2 (D.N) N, so dR = dD - 2 [(D.N) dN + (dD.N + D.dN) N].
    auto turn = [&](const dvec3& dd, const dvec3& dN) {
        return dd - 2.0 * (dn * dN + (glm::dot(dd, n) + glm::dot(d, dN)) * n);
    };
    dvec3 dddx = in.rxDirection - d, dddy = in.ryDirection - d;
    SetOrDrop(si.dpdx, si.dpdy, turn(dddx, dndx), turn(dddy, dndy), out);
}

void RefractDifferentials(const RayDifferential& in, const SurfaceInteraction& si,
                          const dvec3& n, double eta, RayDifferential* out) {
    out->hasDifferentials = false;
    if (!in.hasDifferentials) return;
    dvec3 dndx, dndy;
    NormalDerivatives(si, n, &dndx, &dndy);
    const dvec3& d = in.d;
    double cosI = -glm::dot(d, n);
    double k = 1.0 - eta * eta * (1.0 - cosI * cosI);
    double cosT = k > 0 ? std::sqrt(k) : 0.0;
    // Near the critical angle dT/dx grows like 1/cosT: no usable footprint there.
    if (!(cosT > 1e-6)) return;
    double mu = eta * cosI - cosT;
    // T = eta D + mu N with mu = eta cosI - cosT; d(cosI) = -(dD.N + D.dN) and
    // d(mu) = (eta - eta^2 cosI / cosT) d(cosI).
    auto bend = [&](const dvec3& dd, const dvec3& dN) {
        double dCos = -(glm::dot(dd, n) + glm::dot(d, dN));
        double dMu = (eta - eta * eta * cosI / cosT) * dCos;
        return eta * dd + mu * dN + dMu * n;
    };
    dvec3 dddx = in.rxDirection - d, dddy = in.ryDirection - d;
    SetOrDrop(si.dpdx, si.dpdy, bend(dddx, dndx), bend(dddy, dndy), out);
}

void ContinueDifferentials(const RayDifferential& in, const SurfaceInteraction& si,
                           RayDifferential* out) {
    out->hasDifferentials = false;
    if (!in.hasDifferentials) return;
    SetOrDrop(si.dpdx, si.dpdy, in.rxDirection - in.d, in.ryDirection - in.d, out);
}

}  // namespace snell::render
