#include "render/shapes/sphere_sweep.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace snell::render {

namespace {

using glm::dvec3;
using glm::dvec4;

/// The curve's sample spheres (centre, radius) in order.
std::vector<dvec4> Samples(const scene::SphereSweep& s) {
    const std::vector<dvec4>& p = s.spheres;
    if (s.spline == scene::SweepSpline::Linear) return p;
    std::vector<dvec4> out;
    for (std::size_t i = 0; i + 3 < p.size(); ++i) {
        for (int k = (i == 0 ? 0 : 1); k <= kSweepSamples; ++k) {
            double t = static_cast<double>(k) / kSweepSamples, t2 = t * t, t3 = t2 * t;
            double w[4];
            if (s.spline == scene::SweepSpline::BSpline) {
                w[0] = (1 - t) * (1 - t) * (1 - t) / 6;
                w[1] = (3 * t3 - 6 * t2 + 4) / 6;
                w[2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6;
                w[3] = t3 / 6;
            } else {  // Catmull-Rom from sphere i + 1 to sphere i + 2
                w[0] = 0.5 * (-t3 + 2 * t2 - t);
                w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
                w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
                w[3] = 0.5 * (t3 - t2);
            }
            out.push_back(w[0] * p[i] + w[1] * p[i + 1] + w[2] * p[i + 2] + w[3] * p[i + 3]);
        }
    }
    return out;
}

scene::Object Piece(decltype(scene::Object::shape) shape) {
    scene::Object o;
    o.shape = std::move(shape);
    return o;
}

}  // namespace

scene::Object SphereSweepSolid(const scene::SphereSweep& sweep) {
    std::vector<dvec4> s = Samples(sweep);
    scene::Csg merge;
    merge.op = scene::CsgOp::Merge;
    std::vector<scene::Object> pieces;
    for (std::size_t i = 0; i < s.size(); ++i) {
        dvec3 c(s[i]);
        double r = s[i].w;
        if (r > 0) pieces.push_back(Piece(scene::Sphere{c, r}));
        if (i + 1 == s.size()) break;
        // The cone tangent to both spheres: its half-angle has sine (r1 - r2) / d, and it
        // touches sphere k in the circle at c_k + a r_k sin, of radius r_k cos.
        dvec3 c2(s[i + 1]);
        double r2 = s[i + 1].w, d = glm::length(c2 - c);
        if (!(d > std::abs(r - r2)) || !(r >= 0 && r2 >= 0) || (r == 0 && r2 == 0)) continue;
        dvec3 a = (c2 - c) / d;
        double sn = (r - r2) / d, cs = std::sqrt(std::max(0.0, 1 - sn * sn));
        scene::Cone cone{c + a * (r * sn), r * cs, c2 + a * (r2 * sn), r2 * cs, false};
        if (glm::length(cone.cap - cone.base) > 0) pieces.push_back(Piece(cone));
    }
    merge.children = std::move(pieces);
    return Piece(std::move(merge));
}

}  // namespace snell::render
