#include "render/shading.h"

namespace snell::render {

double MetallicFresnel(double cosAngle) {
    double x = std::abs(std::acos(std::clamp(cosAngle, -1.0, 1.0))) / (0.5 * kPi);
    double f = 0.014567225 / Sqr(x - 1.12) - 0.011612903;
    return std::clamp(f, 0.0, 1.0);
}

FresnelTerms FresnelPolarized(double cosI, double eta) {
    FresnelTerms t;
    cosI = std::clamp(cosI, 0.0, 1.0);
    if (!(eta > 0) || !std::isfinite(eta)) return t;
    double sin2T = (1.0 - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0) return t;
    double cosT = std::sqrt(1.0 - sin2T);
    double rsDen = cosI + eta * cosT, rpDen = eta * cosI + cosT;
    if (rsDen == 0 || rpDen == 0) return t;
    double rs = (cosI - eta * cosT) / rsDen;  // perpendicular (s)
    double rp = (eta * cosI - cosT) / rpDen;  // parallel (p)
    t.rs = rs * rs;
    t.rp = rp * rp;
    t.tir = false;
    return t;
}

double FresnelReflectance(scene::FresnelMode mode, double cosI, double eta) {
    cosI = std::clamp(cosI, 0.0, 1.0);
    if (!(eta > 0) || !std::isfinite(eta)) return 1.0;
    switch (mode) {
        case scene::FresnelMode::Exact: {
            // POV-Ray: g = sqrt(eta^2 + c^2 - 1); R = 1/2 (g-c)^2/(g+c)^2 (1 + ((c(g+c)-1) /
            // (c(g-c)+1))^2). g <= 0 is total internal reflection.
            double sqx = eta * eta + cosI * cosI - 1.0;
            if (!(sqx > 0)) return 1.0;
            double g = std::sqrt(sqx);
            double gpc = g + cosI, gmc = g - cosI;
            if (gpc == 0) return 1.0;
            double denom = cosI * gmc + 1.0;
            double f = 0.5 * Sqr(gmc) / Sqr(gpc);
            if (denom != 0) f *= 1.0 + Sqr(cosI * gpc - 1.0) / Sqr(denom);
            return std::clamp(f, 0.0, 1.0);
        }
        case scene::FresnelMode::Polarized: {
            FresnelTerms t = FresnelPolarized(cosI, eta);
            return std::clamp(0.5 * (t.rs + t.rp), 0.0, 1.0);
        }
        case scene::FresnelMode::S:
            return std::clamp(FresnelPolarized(cosI, eta).rs, 0.0, 1.0);
        case scene::FresnelMode::P:
            return std::clamp(FresnelPolarized(cosI, eta).rp, 0.0, 1.0);
        case scene::FresnelMode::SchlickNaive: {
            double r0 = Sqr((eta - 1.0) / (eta + 1.0));
            double m = 1.0 - cosI;
            return std::clamp(r0 + (1.0 - r0) * m * m * m * m * m, 0.0, 1.0);
        }
        case scene::FresnelMode::Schlick: {
            double r0 = Sqr((eta - 1.0) / (eta + 1.0));
            double c = cosI;
            if (eta < 1.0) {
                // Leaving the denser medium: Schlick uses the transmitted angle.
                double sin2T = (1.0 - cosI * cosI) / (eta * eta);
                if (sin2T >= 1.0) return 1.0;
                c = std::sqrt(1.0 - sin2T);
            }
            double m = 1.0 - c;
            return std::clamp(r0 + (1.0 - r0) * m * m * m * m * m, 0.0, 1.0);
        }
    }
    return 1.0;
}

double DiffuseIntensity(double diffuse, double brilliance, double cosLight) {
    double c = std::abs(cosLight);
    double i = brilliance != 1.0 ? std::pow(c, brilliance) : c;
    return i * diffuse;
}

double PhongIntensity(double phong, double size, const dvec3& d, const dvec3& n, const dvec3& l) {
    dvec3 r = d - 2.0 * glm::dot(d, n) * n;
    double c = glm::dot(r, l);
    if (!(c > 0)) return 0.0;
    // POV-Ray skips tiny cosines for sharp highlights (pow would underflow anyway).
    if (size >= 60 && c <= 0.0008) return 0.0;
    return phong * std::pow(c, size);
}

double SpecularIntensity(double specular, double exponent, const dvec3& d, const dvec3& n,
                         const dvec3& l) {
    dvec3 h = 0.5 * (-d + l);
    double len = glm::length(h);
    if (!(len > 0)) return 0.0;
    double c = glm::dot(h, n) / len;
    if (!(c > 0)) return 0.0;
    return specular * std::pow(c, exponent);
}

}  // namespace snell::render
