#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace snell::scene {

/// An affine transform with its inverse, shared and immutable. The identity costs one null
/// pointer, so the 600k spheres of a sphereflake carry no matrices; the matrices are shared
/// through an intrusive count, so a Transform is one pointer (every scene object holds two).
/// Named by what it maps: `worldFromObject`, so compositions read right to left like the
/// matrices.
class Transform {
public:
    /// The identity.
    Transform() = default;
    Transform(const Transform& other) noexcept;
    Transform(Transform&& other) noexcept : data(other.data) { other.data = nullptr; }
    Transform& operator=(const Transform& other) noexcept;
    Transform& operator=(Transform&& other) noexcept;
    ~Transform() { Release(); }
    /// From a matrix and its inverse (the caller guarantees they match).
    Transform(const glm::dmat4& m, const glm::dmat4& inv);
    /// From an invertible matrix; use Invertible() first for user input.
    explicit Transform(const glm::dmat4& m);

    static Transform Translate(const glm::dvec3& d);
    static Transform Scale(const glm::dvec3& s);
    /// POV-Ray's `rotate <a,b,c>`: degrees about x, then y, then z (left-handed).
    static Transform RotateEuler(const glm::dvec3& degrees);
    /// Rotation by `degrees` about `axis` (POV-Ray's left-handed sense, as vaxis_rotate).
    static Transform RotateAxis(const glm::dvec3& axis, double degrees);

    /// True if `m` is safely invertible: its 3x3 part has a determinant that is not tiny
    /// relative to its entries, and every entry is finite.
    static bool Invertible(const glm::dmat4& m);

    bool IsIdentity() const { return !data; }
    const glm::dmat4& Matrix() const;
    const glm::dmat4& Inverse() const;
    Transform Inverted() const;

    /// (*this) after `inner`: maps through inner first. a * b means "apply b, then a".
    Transform operator*(const Transform& inner) const;

    glm::dvec3 ApplyPoint(const glm::dvec3& p) const;
    glm::dvec3 ApplyVector(const glm::dvec3& v) const;
    /// Normals transform by the inverse transpose.
    glm::dvec3 ApplyNormal(const glm::dvec3& n) const;

    std::string ToString() const;
    bool operator==(const Transform& other) const;

private:
    struct Data {
        glm::dmat4 m;
        glm::dmat4 inv;
        /// Transforms sharing these matrices (atomic: render threads may copy them).
        mutable std::atomic<std::uint32_t> refs{1};
    };
    void Release() noexcept;

    const Data* data = nullptr;
};

}  // namespace snell::scene
