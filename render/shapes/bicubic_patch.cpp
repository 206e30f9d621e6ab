#include "render/shapes/bicubic_patch.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace snell::render {

namespace {

/// The cubic Bernstein polynomials at t and their derivatives.
void Bernstein(double t, double b[4], double d[4]) {
    double s = 1 - t;
    b[0] = s * s * s;
    b[1] = 3 * t * s * s;
    b[2] = 3 * t * t * s;
    b[3] = t * t * t;
    d[0] = -3 * s * s;
    d[1] = 3 * s * s - 6 * t * s;
    d[2] = 6 * t * s - 3 * t * t;
    d[3] = 3 * t * t;
}

}  // namespace

TriangleMesh BicubicPatchMesh(const scene::BicubicPatch& patch) {
    int nu = 1 << std::clamp(patch.uSteps, 0, 10), nv = 1 << std::clamp(patch.vSteps, 0, 10);
    std::vector<dvec3> vertices, normals;
    vertices.reserve(static_cast<std::size_t>(nu + 1) * (nv + 1));
    normals.reserve(vertices.capacity());
    for (int j = 0; j <= nv; ++j) {
        double bv[4], dv[4];
        Bernstein(static_cast<double>(j) / nv, bv, dv);
        for (int i = 0; i <= nu; ++i) {
            double bu[4], du[4];
            Bernstein(static_cast<double>(i) / nu, bu, du);
            dvec3 p(0.0), pu(0.0), pv(0.0);
            // Points row by row: as POV-Ray, u runs across the rows, v along each row.
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c) {
                    const dvec3& q = patch.points[static_cast<std::size_t>(r * 4 + c)];
                    p += bu[r] * bv[c] * q;
                    pu += du[r] * bv[c] * q;
                    pv += bu[r] * dv[c] * q;
                }
            vertices.push_back(p);
            normals.push_back(glm::cross(pu, pv));
        }
    }
    auto index = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nu + 1) + i); };
    // A collapsed edge has no tangent plane: borrow the normal of the next row or column in.
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i <= nu; ++i) {
            dvec3& n = normals[index(i, j)];
            if (glm::length(n) > 1e-12 * (1 + glm::length(vertices[index(i, j)]))) continue;
            int ii = i == 0 ? 1 : i == nu ? nu - 1 : i, jj = j == 0 ? 1 : j == nv ? nv - 1 : j;
            n = glm::cross(vertices[index(std::min(ii + 1, nu), jj)] - vertices[index(std::max(ii - 1, 0), jj)],
                           vertices[index(ii, std::min(jj + 1, nv))] - vertices[index(ii, std::max(jj - 1, 0))]);
        }
    std::vector<std::array<std::uint32_t, 3>> faces;
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                          d = index(i, j + 1);
            faces.push_back({a, b, c});
            faces.push_back({a, c, d});
        }
    std::vector<std::array<std::uint32_t, 3>> normalIndices = faces;
    return TriangleMesh(std::move(vertices), std::move(faces), std::move(normals),
                        std::move(normalIndices), dvec3(0.0));
}

}  // namespace snell::render
