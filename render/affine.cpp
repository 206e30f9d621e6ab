#include "render/affine.h"

namespace snell::render {

namespace {

void Store(const glm::dmat4& src, double (&dst)[3][4]) {
    // glm is column-major: src[col][row].
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) dst[r][c] = src[c][r];
}

dvec3 Apply(const double (&a)[3][4], const dvec3& p, double w) {
    return {a[0][0] * p.x + a[0][1] * p.y + a[0][2] * p.z + w * a[0][3],
            a[1][0] * p.x + a[1][1] * p.y + a[1][2] * p.z + w * a[1][3],
            a[2][0] * p.x + a[2][1] * p.y + a[2][2] * p.z + w * a[2][3]};
}

}  // namespace

Affine::Affine() {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) m[r][c] = inv[r][c] = (r == c) ? 1.0 : 0.0;
}

Affine::Affine(const glm::dmat4& matrix, const glm::dmat4& inverse) {
    Store(matrix, m);
    Store(inverse, inv);
}

dvec3 Affine::Point(const dvec3& p) const { return Apply(m, p, 1.0); }
dvec3 Affine::Vector(const dvec3& v) const { return Apply(m, v, 0.0); }
dvec3 Affine::InversePoint(const dvec3& p) const { return Apply(inv, p, 1.0); }
dvec3 Affine::InverseVector(const dvec3& v) const { return Apply(inv, v, 0.0); }

dvec3 Affine::Normal(const dvec3& n) const {
    // (A^-1)^T n: column i of inv dotted with n.
    return {inv[0][0] * n.x + inv[1][0] * n.y + inv[2][0] * n.z,
            inv[0][1] * n.x + inv[1][1] * n.y + inv[2][1] * n.z,
            inv[0][2] * n.x + inv[1][2] * n.y + inv[2][2] * n.z};
}

dvec3 Affine::PointError(const dvec3& p, const dvec3& pErr) const {
    // Forward rounding of A p + b with p known to pErr (pbrt-v4's Point3fi transform).
    dvec3 forward, image = Point(p);
    for (int r = 0; r < 3; ++r) {
        double absP = std::abs(m[r][0] * p.x) + std::abs(m[r][1] * p.y) + std::abs(m[r][2] * p.z) +
                      std::abs(m[r][3]);
        double absE =
            std::abs(m[r][0]) * pErr.x + std::abs(m[r][1]) * pErr.y + std::abs(m[r][2]) * pErr.z;
        forward[r] = (Gamma(3) + 1) * absE + Gamma(3) * absP;
    }
    // A ray spawned near the image is mapped back into object space before it is
    // intersected; that rounding (in object units) is carried back to the world with |A|, so
    // the offset along the normal also covers it. Without it, a face at an exact object-space
    // coordinate (a cap, a box face) can be re-hit under a skewed, non-uniform map.
    dvec3 back;
    for (int r = 0; r < 3; ++r) {
        back[r] = Gamma(3) *
                  (std::abs(inv[r][0]) * (std::abs(image.x) + forward.x) +
                   std::abs(inv[r][1]) * (std::abs(image.y) + forward.y) +
                   std::abs(inv[r][2]) * (std::abs(image.z) + forward.z) + std::abs(inv[r][3]));
    }
    dvec3 err;
    for (int r = 0; r < 3; ++r) {
        err[r] =
            forward[r] + (1 + Gamma(2)) * (std::abs(m[r][0]) * back.x + std::abs(m[r][1]) * back.y +
                                           std::abs(m[r][2]) * back.z);
    }
    return err;
}

Bounds3 Affine::MapBounds(const Bounds3& b) const {
    if (b.IsEmpty()) return b;
    if (!b.IsFinite()) {
        // An unbounded axis stays unbounded unless the map is axis-aligned.
        if (!IsAxisAligned()) return Bounds3::Infinite();
    }
    Bounds3 r;
    for (int i = 0; i < 8; ++i) {
        dvec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                (i & 4) ? b.max.z : b.min.z);
        dvec3 mapped;
        for (int row = 0; row < 3; ++row) {
            // Skip 0 * inf terms, which are NaN, for axis-aligned maps of half-spaces.
            double s = m[row][3];
            for (int k = 0; k < 3; ++k)
                if (m[row][k] != 0) s += m[row][k] * c[k];
            mapped[row] = s;
        }
        r.Extend(mapped);
    }
    return r.Padded(Gamma(4));
}

bool Affine::IsSimilarity(double* scale) const {
    // Columns of A must be orthogonal with equal lengths.
    dvec3 c0(m[0][0], m[1][0], m[2][0]), c1(m[0][1], m[1][1], m[2][1]),
        c2(m[0][2], m[1][2], m[2][2]);
    double l0 = glm::dot(c0, c0), l1 = glm::dot(c1, c1), l2 = glm::dot(c2, c2);
    double tol = 1e-12 * std::max({l0, l1, l2});
    if (std::abs(l0 - l1) > tol || std::abs(l0 - l2) > tol) return false;
    if (std::abs(glm::dot(c0, c1)) > tol || std::abs(glm::dot(c0, c2)) > tol ||
        std::abs(glm::dot(c1, c2)) > tol)
        return false;
    *scale = std::sqrt(l0);
    return *scale > 0;
}

bool Affine::IsAxisAligned() const {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (r != c && m[r][c] != 0) return false;
    return m[0][0] != 0 && m[1][1] != 0 && m[2][2] != 0;
}

}  // namespace snell::render
