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

const char* FilterName(scene::TextureFilter f) {
    switch (f) {
        case scene::TextureFilter::Default:
            return "default";
        case scene::TextureFilter::None:
            return "none";
        case scene::TextureFilter::Distance:
            return "distance";
        case scene::TextureFilter::Differentials:
            return "differentials";
    }
    return "?";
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

TextureContext TextureContext::FromWorld(const scene::Transform& worldFromPigment,
                                         const glm::dvec3& p, const glm::dvec3& dpdx,
                                         const glm::dvec3& dpdy, const glm::dvec3& n,
                                         scene::TextureFilter filter, double distanceWidth) {
    TextureContext ctx;
    ctx.filter = filter;
    glm::dmat3 pigmentFromWorld(1.0);
    glm::dmat3 normalMatrix(1.0);
    glm::dvec3 offset(0.0);
    if (!worldFromPigment.IsIdentity()) {
        const glm::dmat4& inv = worldFromPigment.Inverse();
        pigmentFromWorld = glm::dmat3(inv);
        offset = glm::dvec3(inv[3]);
        // Normals map by the inverse transpose of pigmentFromWorld, which is the transpose
        // of worldFromPigment.
        normalMatrix = glm::transpose(glm::dmat3(worldFromPigment.Matrix()));
    }
    ctx.p = pigmentFromWorld * p + offset;
    ctx.n = IsFinite(n) ? normalMatrix * n : glm::dvec3(0.0);
    if (filter == scene::TextureFilter::Distance) {
        double w = SanitizeWidth(distanceWidth);
        glm::dvec3 t1, t2;
        if (w > 0.0 && TangentFrame(n, &t1, &t2)) {
            ctx.dpdx = SanitizeDerivative(pigmentFromWorld * (w * t1));
            ctx.dpdy = SanitizeDerivative(pigmentFromWorld * (w * t2));
        } else if (w > 0.0) {
            // No tangent plane: an isotropic cube, scaled by the transform's mean stretch.
            double det = std::abs(glm::determinant(pigmentFromWorld));
            ctx.distanceWidth = SanitizeWidth(w * std::cbrt(det));
        }
    } else {
        ctx.dpdx = SanitizeDerivative(pigmentFromWorld * SanitizeDerivative(dpdx));
        ctx.dpdy = SanitizeDerivative(pigmentFromWorld * SanitizeDerivative(dpdy));
    }
    return ctx;
}

std::string TextureContext::ToString() const {
    std::ostringstream out;
    out.precision(17);
    out << "TextureContext{p " << Vec(p) << " dpdx " << Vec(dpdx) << " dpdy " << Vec(dpdy) << " n "
        << Vec(n) << " filter " << FilterName(filter) << " distanceWidth " << distanceWidth << "}";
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
