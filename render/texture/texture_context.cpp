#include "render/texture/texture_context.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace snell::render {

namespace {

bool IsFinite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double SanitizeWidth(double w) {
    if (!std::isfinite(w) || w <= 0.0) return 0.0;
    return std::min(w, kMaxDerivative);
}

std::string Vec(const glm::dvec3& v) {
    std::ostringstream out;
    out.precision(17);
    out << "<" << v.x << ", " << v.y << ", " << v.z << ">";
    return out.str();
}

}  // namespace

glm::dvec3 SanitizeDerivative(const glm::dvec3& v) {
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i)
        out[i] = std::isfinite(v[i]) ? std::clamp(v[i], -kMaxDerivative, kMaxDerivative) : 0.0;
    return out;
}

bool TangentFrame(const glm::dvec3& n, glm::dvec3* t1, glm::dvec3* t2) {
    if (!IsFinite(n)) return false;
    // Scale by the largest component first so tiny or huge normals neither underflow nor
    // overflow when squared.
    double big = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
    if (big == 0.0) return false;
    glm::dvec3 u = glm::normalize(n / big);
    // The axis least aligned with u keeps the cross product well conditioned.
    glm::dvec3 a = std::abs(u.x) < 0.5   ? glm::dvec3(1, 0, 0)
                   : std::abs(u.y) < 0.5 ? glm::dvec3(0, 1, 0)
                                         : glm::dvec3(0, 0, 1);
    *t1 = glm::normalize(glm::cross(u, a));
    *t2 = glm::cross(u, *t1);
    return true;
}

namespace {

/// FromWorld for the map p -> linear * p + offset, normals by `normalMatrix`.
TextureContext MapFromWorld(const glm::dmat3& linear, const glm::dvec3& offset,
                            const glm::dmat3& normalMatrix, const glm::dvec3& p,
                            const glm::dvec3& dpdx, const glm::dvec3& dpdy, const glm::dvec3& n,
                            scene::TextureFilter filter, double distanceWidth) {
    TextureContext ctx;
    ctx.filter = filter;
    ctx.p = linear * p + offset;
    ctx.n = IsFinite(n) ? normalMatrix * n : glm::dvec3(0.0);
    if (!IsFinite(ctx.n)) ctx.n = glm::dvec3(0.0);
    if (filter == scene::TextureFilter::Distance) {
        double w = SanitizeWidth(distanceWidth);
        glm::dvec3 t1, t2;
        if (w > 0.0 && TangentFrame(n, &t1, &t2)) {
            ctx.dpdx = SanitizeDerivative(linear * (w * t1));
            ctx.dpdy = SanitizeDerivative(linear * (w * t2));
        } else if (w > 0.0) {
            // No tangent plane: an isotropic cube, scaled by the transform's mean stretch.
            double det = std::abs(glm::determinant(linear));
            ctx.distanceWidth = SanitizeWidth(w * std::cbrt(det));
        }
    } else {
        ctx.dpdx = SanitizeDerivative(linear * SanitizeDerivative(dpdx));
        ctx.dpdy = SanitizeDerivative(linear * SanitizeDerivative(dpdy));
    }
    return ctx;
}

}  // namespace

TextureContext TextureContext::FromWorld(const scene::Transform& worldFromPigment,
                                         const glm::dvec3& p, const glm::dvec3& dpdx,
                                         const glm::dvec3& dpdy, const glm::dvec3& n,
                                         scene::TextureFilter filter, double distanceWidth) {
    if (worldFromPigment.IsIdentity())
        return MapFromWorld(glm::dmat3(1.0), glm::dvec3(0.0), glm::dmat3(1.0), p, dpdx, dpdy, n,
                            filter, distanceWidth);
    const glm::dmat4& inv = worldFromPigment.Inverse();
    // Normals map by the inverse transpose of pigmentFromWorld: the transpose of
    // worldFromPigment, which the Transform already has.
    return MapFromWorld(glm::dmat3(inv), glm::dvec3(inv[3]),
                        glm::transpose(glm::dmat3(worldFromPigment.Matrix())), p, dpdx, dpdy, n,
                        filter, distanceWidth);
}

TextureContext TextureContext::FromWorld(const glm::dmat4& pigmentFromWorld, const glm::dvec3& p,
                                         const glm::dvec3& dpdx, const glm::dvec3& dpdy,
                                         const glm::dvec3& n, scene::TextureFilter filter,
                                         double distanceWidth) {
    glm::dmat3 linear(pigmentFromWorld);
    return MapFromWorld(linear, glm::dvec3(pigmentFromWorld[3]),
                        glm::transpose(glm::inverse(linear)), p, dpdx, dpdy, n, filter,
                        distanceWidth);
}

std::string TextureContext::ToString() const {
    std::ostringstream out;
    out.precision(17);
    out << "TextureContext{p " << Vec(p) << " dpdx " << Vec(dpdx) << " dpdy " << Vec(dpdy) << " n "
        << Vec(n) << " filter " << scene::TextureFilterName(filter) << " distanceWidth "
        << distanceWidth << "}";
    return out.str();
}

bool Footprint::IsPoint() const {
    return dpdx == glm::dvec3(0.0) && dpdy == glm::dvec3(0.0) && cube == 0.0;
}

Footprint FootprintOf(const TextureContext& ctx) {
    Footprint fp;
    if (ctx.filter == scene::TextureFilter::None) return fp;
    fp.dpdx = SanitizeDerivative(ctx.dpdx);
    fp.dpdy = SanitizeDerivative(ctx.dpdy);
    if (ctx.filter != scene::TextureFilter::Distance || !fp.IsPoint()) return fp;
    double w = SanitizeWidth(ctx.distanceWidth);
    if (w == 0.0) return fp;
    glm::dvec3 t1, t2;
    if (TangentFrame(ctx.n, &t1, &t2)) {
        fp.dpdx = w * t1;
        fp.dpdy = w * t2;
    } else {
        fp.cube = w;
    }
    return fp;
}

}  // namespace snell::render
