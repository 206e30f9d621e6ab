#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

/// Floating-point helpers of the ray-tracing core: error bounds (pbrt-v4's gamma), ULP steps,
/// Kahan's difference of products, and a double-precision bounding box.
namespace snell::render {

using glm::dvec3;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr double kMachineEpsilon = std::numeric_limits<double>::epsilon() * 0.5;
inline constexpr double kPi = 3.14159265358979323846;

/// Bound on the relative error of n successive roundings: n u / (1 - n u) (Higham).
constexpr double Gamma(int n) { return (n * kMachineEpsilon) / (1 - n * kMachineEpsilon); }

/// The next representable double above v (v itself for +inf).
inline double NextUp(double v) {
    if (std::isinf(v) && v > 0) return v;
    if (v == -0.0) v = 0.0;
    auto bits = std::bit_cast<std::uint64_t>(v);
    bits = v >= 0 ? bits + 1 : bits - 1;
    return std::bit_cast<double>(bits);
}

/// The next representable double below v (v itself for -inf).
inline double NextDown(double v) {
    if (std::isinf(v) && v < 0) return v;
    if (v == 0.0) v = -0.0;
    auto bits = std::bit_cast<std::uint64_t>(v);
    bits = v > 0 ? bits - 1 : bits + 1;
    return std::bit_cast<double>(bits);
}

/// a*b - c*d with one rounding's worth of error (Kahan's algorithm with FMA).
inline double DifferenceOfProducts(double a, double b, double c, double d) {
    double cd = c * d;
    double err = std::fma(-c, d, cd);
    double dop = std::fma(a, b, -cd);
    return dop + err;
}

inline double Sqr(double x) { return x * x; }
inline double SafeSqrt(double x) { return std::sqrt(std::max(0.0, x)); }
inline dvec3 Abs(const dvec3& v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }
inline double MaxComponent(const dvec3& v) { return std::max({v.x, v.y, v.z}); }
inline double MaxAbsComponent(const dvec3& v) { return MaxComponent(Abs(v)); }
inline bool IsFinite(const dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

/// An axis-aligned box in double precision; empty when min > max on some axis. Infinite
/// extents are allowed (half-spaces of axis-aligned planes).
struct Bounds3 {
    dvec3 min{kInfinity};
    dvec3 max{-kInfinity};

    Bounds3() = default;
    Bounds3(const dvec3& a, const dvec3& b) : min(glm::min(a, b)), max(glm::max(a, b)) {}

    /// Everything: the bounds of an unbounded object.
    static Bounds3 Infinite() {
        Bounds3 b;
        b.min = dvec3(-kInfinity);
        b.max = dvec3(kInfinity);
        return b;
    }

    bool IsEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    bool IsFinite() const { return render::IsFinite(min) && render::IsFinite(max); }
    dvec3 Diagonal() const { return max - min; }
    dvec3 Centroid() const { return 0.5 * (min + max); }
    /// Half the surface area (the SAH only compares ratios).
    double HalfArea() const {
        if (IsEmpty()) return 0.0;
        dvec3 d = Diagonal();
        return d.x * d.y + d.y * d.z + d.z * d.x;
    }
    int MaxExtentAxis() const {
        dvec3 d = Diagonal();
        return d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
    }
    bool Contains(const dvec3& p) const {
        return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y && p.z >= min.z &&
               p.z <= max.z;
    }
    void Extend(const dvec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void Extend(const Bounds3& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    /// Grows the box outwards by a relative and absolute margin (conservative rounding).
    Bounds3 Padded(double relative) const {
        Bounds3 b = *this;
        dvec3 pad = relative * (Abs(min) + Abs(max));
        b.min -= pad;
        b.max += pad;
        return b;
    }
};

inline Bounds3 Union(const Bounds3& a, const Bounds3& b) {
    Bounds3 r = a;
    r.Extend(b);
    return r;
}

inline Bounds3 Intersection(const Bounds3& a, const Bounds3& b) {
    Bounds3 r;
    r.min = glm::max(a.min, b.min);
    r.max = glm::min(a.max, b.max);
    return r;
}

}  // namespace snell::render
