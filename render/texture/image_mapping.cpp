#include "render/texture/image_mapping.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace snell::render {

namespace {

constexpr double kInvTwoPi = 0.5 * std::numbers::inv_pi;

glm::dvec3 LimitGradient(const glm::dvec3& g) {
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i)
        out[i] = std::isnan(g[i]) ? 0.0 : std::clamp(g[i], -kMaxImageGradient, kMaxImageGradient);
    return out;
}

/// Longitude in [0, 1) measured from +x towards +z, and its gradient. False on the y axis.
bool Longitude(const glm::dvec3& p, double* u, glm::dvec3* gradU) {
    double scale = std::max(std::abs(p.x), std::abs(p.z));
    if (scale == 0.0) return false;
    double theta = std::atan2(p.z, p.x);
    if (theta < 0.0) theta += 2.0 * std::numbers::pi;
    *u = theta * kInvTwoPi;
    if (*u >= 1.0) *u = 0.0;
    // d(atan2(z, x)) = (x dz - z dx) / (x^2 + z^2), evaluated on scaled coordinates so that
    // neither tiny nor huge points overflow.
    double xs = p.x / scale, zs = p.z / scale;
    double rho2 = xs * xs + zs * zs;  // in [1, 2]
    *gradU = LimitGradient(glm::dvec3(-zs, 0.0, xs) * (kInvTwoPi / (rho2 * scale)));
    return true;
}

ImageCoords Planar(bool once, const glm::dvec3& p) {
    ImageCoords c;
    c.u = p.x;
    c.v = p.y;
    c.gradU = {1, 0, 0};
    c.gradV = {0, 1, 0};
    c.defined = true;
    c.onMap = !once || (p.x >= 0.0 && p.x <= 1.0 && p.y >= 0.0 && p.y <= 1.0);
    return c;
}

ImageCoords Spherical(const glm::dvec3& p) {
    ImageCoords c;
    double scale = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    if (scale == 0.0) return c;
    glm::dvec3 q = p / scale;
    double r = glm::length(q);
    glm::dvec3 d = q / r;  // direction on the unit sphere
    double rScaled = r * scale;
    c.v = 0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) * std::numbers::inv_pi;
    if (!Longitude(p, &c.u, &c.gradU)) {
        c.u = 0.0;  // a pole: POV-Ray uses u = 0 (and u's gradient is undefined there)
        c.gradU = glm::dvec3(0.0);
    }
    // dv/dp = (e_y - d_y d) / (pi * rho * r), the gradient of asin(y/|p|); the numerator has
    // length rho, so normalising it keeps the expression stable right up to the poles.
    glm::dvec3 num = glm::dvec3(0, 1, 0) - d.y * d;
    double rho = glm::length(num);
    if (rho > 0.0) c.gradV = LimitGradient(num * (std::numbers::inv_pi / (rho * rScaled)));
    c.defined = true;
    c.onMap = true;
    return c;
}

ImageCoords Cylindrical(bool once, const glm::dvec3& p) {
    ImageCoords c;
    c.v = p.y;
    c.gradV = {0, 1, 0};
    if (!Longitude(p, &c.u, &c.gradU)) return c;
    c.defined = true;
    c.onMap = !once || (p.y >= 0.0 && p.y <= 1.0);
    return c;
}

ImageCoords Torus(const glm::dvec3& p) {
    constexpr double kMajor = 1.0;  // POV-Ray reads it from the image's gradient: <1,-1,0>
    ImageCoords c;
    if (!Longitude(p, &c.u, &c.gradU)) return c;
    double rho = std::hypot(p.x, p.z);
    double xr = rho - kMajor;  // signed distance from the core circle, in the tube's plane
    double len = std::hypot(xr, p.y);
    if (len == 0.0 || !std::isfinite(len)) return c;
    double phi = std::atan2(-p.y, -xr);
    if (phi < 0.0) phi += 2.0 * std::numbers::pi;
    c.v = phi * kInvTwoPi;
    if (c.v >= 1.0) c.v = 0.0;
    // d(atan2(-y, -xr)) = (xr dy - y dxr) / len^2, with dxr = (x, 0, z) / rho.
    glm::dvec3 gradRho = glm::dvec3(p.x, 0.0, p.z) / rho;
    c.gradV = LimitGradient((xr * glm::dvec3(0, 1, 0) - p.y * gradRho) * (kInvTwoPi / len) / len);
    c.defined = true;
    c.onMap = true;
    return c;
}

}  // namespace

ImageProjection ProjectionFromMapType(int mapType) {
    switch (mapType) {
        case 1:
            return ImageProjection::Spherical;
        case 2:
            return ImageProjection::Cylindrical;
        case 5:
            return ImageProjection::Torus;
        default:
            return ImageProjection::Planar;
    }
}

ImageWraps WrapsOf(ImageProjection projection, bool once) {
    ImageWrap repeat = once ? ImageWrap::Clear : ImageWrap::Periodic;
    switch (projection) {
        case ImageProjection::Planar:
            return {repeat, repeat};
        case ImageProjection::Spherical:
            return {ImageWrap::Periodic, ImageWrap::Clamp};
        case ImageProjection::Cylindrical:
            return {ImageWrap::Periodic, repeat};
        case ImageProjection::Torus:
            return {ImageWrap::Periodic, ImageWrap::Periodic};
    }
    return {};
}

ImageCoords MapImagePoint(ImageProjection projection, bool once, const glm::dvec3& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return {};
    switch (projection) {
        case ImageProjection::Planar:
            return Planar(once, p);
        case ImageProjection::Spherical:
            return Spherical(p);
        case ImageProjection::Cylindrical:
            return Cylindrical(once, p);
        case ImageProjection::Torus:
            return Torus(p);
    }
    return {};
}

TexCoord2D MapImage(ImageProjection projection, bool once, const glm::dvec3& p,
                    const glm::dvec3& dpdx, const glm::dvec3& dpdy) {
    ImageCoords c = MapImagePoint(projection, once, p);
    TexCoord2D tc;
    tc.s = c.u;
    tc.t = c.v;
    tc.onMap = c.onMap;
    auto dot = [](const glm::dvec3& g, const glm::dvec3& d) {
        double r = glm::dot(g, d);
        return std::isfinite(r) ? r : 0.0;
    };
    tc.dsdx = dot(c.gradU, dpdx);
    tc.dtdx = dot(c.gradV, dpdx);
    tc.dsdy = dot(c.gradU, dpdy);
    tc.dtdy = dot(c.gradV, dpdy);
    return tc;
}

}  // namespace snell::render
