#include "scene/transform.h"

#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>

namespace snell::scene {

namespace {
const glm::dmat4 kIdentity(1.0);
}

Transform::Transform(const glm::dmat4& m, const glm::dmat4& inv) {
    if (m != kIdentity) data = new Data{m, inv};
}

Transform::Transform(const Transform& other) noexcept : data(other.data) {
    if (data) data->refs.fetch_add(1, std::memory_order_relaxed);
}

Transform& Transform::operator=(const Transform& other) noexcept {
    // Read before releasing: `other` may be this very transform.
    const Data* incoming = other.data;
    if (incoming) incoming->refs.fetch_add(1, std::memory_order_relaxed);
    Release();
    data = incoming;
    return *this;
}

Transform& Transform::operator=(Transform&& other) noexcept {
    if (this != &other) {
        Release();
        data = other.data;
        other.data = nullptr;
    }
    return *this;
}

void Transform::Release() noexcept {
    // acq_rel: the last owner must see every other owner's reads finished before deleting.
    if (data && data->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) delete data;
    data = nullptr;
}

Transform::Transform(const glm::dmat4& m) : Transform(m, glm::inverse(m)) {}

Transform Transform::Translate(const glm::dvec3& d) {
    return Transform(glm::translate(kIdentity, d), glm::translate(kIdentity, -d));
}

Transform Transform::Scale(const glm::dvec3& s) {
    return Transform(glm::scale(kIdentity, s), glm::scale(kIdentity, 1.0 / s));
}

Transform Transform::RotateAxis(const glm::dvec3& axis, double degrees) {
    double len = glm::length(axis);
    if (len == 0 || degrees == 0) return {};
    // POV-Ray's rotation matrices are numerically the usual right-handed ones (rotate y*90
    // maps +z to +x); its left-handed axes only change how the result looks on screen.
    glm::dmat4 r = glm::rotate(kIdentity, glm::radians(degrees), axis / len);
    // Rotation matrices are orthonormal: the inverse is the transpose (exact, no drift).
    return Transform(r, glm::transpose(r));
}

Transform Transform::RotateEuler(const glm::dvec3& deg) {
    return RotateAxis({0, 0, 1}, deg.z) * RotateAxis({0, 1, 0}, deg.y) *
           RotateAxis({1, 0, 0}, deg.x);
}

bool Transform::Invertible(const glm::dmat4& m) {
    double maxEntry = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(m[c][r])) return false;
            if (r < 3 && c < 3) maxEntry = std::max(maxEntry, std::abs(m[c][r]));
        }
    double det = glm::determinant(glm::dmat3(m));
    if (maxEntry == 0) return false;
    // Relative to the scale of the matrix, so tiny uniform scales (1e-6) stay valid.
    return std::abs(det) > 1e-12 * maxEntry * maxEntry * maxEntry;
}

const glm::dmat4& Transform::Matrix() const { return data ? data->m : kIdentity; }
const glm::dmat4& Transform::Inverse() const { return data ? data->inv : kIdentity; }

Transform Transform::Inverted() const {
    if (!data) return {};
    return Transform(data->inv, data->m);
}

Transform Transform::operator*(const Transform& inner) const {
    if (!data) return inner;
    if (!inner.data) return *this;
    return Transform(data->m * inner.data->m, inner.data->inv * data->inv);
}

glm::dvec3 Transform::ApplyPoint(const glm::dvec3& p) const {
    if (!data) return p;
    return glm::dvec3(data->m * glm::dvec4(p, 1.0));
}

glm::dvec3 Transform::ApplyVector(const glm::dvec3& v) const {
    if (!data) return v;
    return glm::dvec3(data->m * glm::dvec4(v, 0.0));
}

glm::dvec3 Transform::ApplyNormal(const glm::dvec3& n) const {
    if (!data) return n;
    return glm::dvec3(glm::transpose(data->inv) * glm::dvec4(n, 0.0));
}

std::string Transform::ToString() const {
    if (!data) return "identity";
    std::string s = "matrix <";
    char buf[32];
    // POV-Ray's 12-value matrix order: rows of the upper 3x4, column-major source.
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) {
            std::snprintf(buf, sizeof buf, "%.9g", data->m[c][r]);
            if (c || r) s += ", ";
            s += buf;
        }
    return s + ">";
}

bool Transform::operator==(const Transform& other) const { return Matrix() == other.Matrix(); }

}  // namespace snell::scene
