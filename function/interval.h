#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

/// Interval arithmetic for the function VM: every operation returns an interval that contains
/// the exact result for every point of its arguments. Rounding is outward by one ULP per
/// operation (std::nextafter) instead of switching the FPU rounding mode: IEEE +, -, *, /
/// and sqrt are correctly rounded (error <= 1/2 ULP), glibc's exp/log/sin/cos/pow stay within
/// 1 ULP, and widening by one (two for the library functions) ULP bounds both. It costs two
/// nextafter calls per operation but no mode switches, so the double and interval paths of the
/// VM can interleave freely (CGAL's Interval_nt needs the rounding mode set upward around
/// every use, and provides none of the transcendental functions the language has).
///
/// An undefined result (log of a negative number, 0/0) is the whole line [-inf, inf]: the
/// root isolation then keeps subdividing, and the point values decide.
namespace snell::fn {

struct Interval {
    double lo = 0.0, hi = 0.0;

    Interval() = default;
    constexpr Interval(double v) : lo(v), hi(v) {}  // NOLINT: a point is an interval
    constexpr Interval(double lo, double hi) : lo(lo), hi(hi) {}

    static constexpr Interval Entire() {
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
    bool Contains(double v) const { return lo <= v && v <= hi; }
    bool IsPoint() const { return lo == hi; }
    double Mid() const { return 0.5 * (lo + hi); }
    double Width() const { return hi - lo; }
};

namespace interval_detail {
inline double Down(double v) { return std::nextafter(v, -std::numeric_limits<double>::infinity()); }
inline double Up(double v) { return std::nextafter(v, std::numeric_limits<double>::infinity()); }
/// [lo, hi] widened by one ULP each way; NaN anywhere gives the whole line.
inline Interval Out(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) return Interval::Entire();
    return {Down(lo), Up(hi)};
}
/// Widened by two ULPs (library functions: 1 ULP of their own plus rounding of the input).
inline Interval Out2(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) return Interval::Entire();
    return {Down(Down(lo)), Up(Up(hi))};
}
}  // namespace interval_detail

inline Interval Hull(const Interval& a, const Interval& b) {
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

inline Interval operator+(const Interval& a, const Interval& b) {
    return interval_detail::Out(a.lo + b.lo, a.hi + b.hi);
}
inline Interval operator-(const Interval& a, const Interval& b) {
    return interval_detail::Out(a.lo - b.hi, a.hi - b.lo);
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }

inline Interval operator*(const Interval& a, const Interval& b) {
    if (a.IsPoint() && b.IsPoint()) return interval_detail::Out(a.lo * b.lo, a.lo * b.lo);
    double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    // 0 * inf is NaN; the product of a zero bound with anything is 0.
    for (double& v : p)
        if (std::isnan(v)) v = 0.0;
    return interval_detail::Out(std::min({p[0], p[1], p[2], p[3]}),
                                std::max({p[0], p[1], p[2], p[3]}));
}

inline Interval operator/(const Interval& a, const Interval& b) {
    if (b.lo <= 0 && b.hi >= 0) return Interval::Entire();
    double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    for (double& v : p)
        if (std::isnan(v)) return Interval::Entire();
    return interval_detail::Out(std::min({p[0], p[1], p[2], p[3]}),
                                std::max({p[0], p[1], p[2], p[3]}));
}

/// x^2 (tighter than x * x when x straddles 0).
inline Interval Sqr(const Interval& a) {
    double l = std::abs(a.lo), h = std::abs(a.hi);
    if (a.lo <= 0 && a.hi >= 0) return {0.0, interval_detail::Up(std::max(l, h) * std::max(l, h))};
    double m = std::min(l, h), M = std::max(l, h);
    return {std::max(0.0, interval_detail::Down(m * m)), interval_detail::Up(M * M)};
}

inline Interval Abs(const Interval& a) {
    if (a.lo >= 0) return a;
    if (a.hi <= 0) return -a;
    return {0.0, std::max(-a.lo, a.hi)};
}

inline Interval Min(const Interval& a, const Interval& b) {
    return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
}
inline Interval Max(const Interval& a, const Interval& b) {
    return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
}

/// A monotone non-decreasing library function applied to the ends.
template <class F>
Interval Increasing(const Interval& a, F f) {
    return interval_detail::Out2(f(a.lo), f(a.hi));
}

inline Interval Sqrt(const Interval& a) {
    if (a.hi < 0) return Interval::Entire();
    return {a.lo <= 0 ? 0.0 : std::max(0.0, interval_detail::Down(std::sqrt(a.lo))),
            interval_detail::Up(std::sqrt(a.hi))};
}
inline Interval Exp(const Interval& a) {
    Interval r = Increasing(a, [](double v) { return std::exp(v); });
    r.lo = std::max(r.lo, 0.0);
    return r;
}
inline Interval Log(const Interval& a) {
    if (a.lo <= 0) return Interval::Entire();
    return Increasing(a, [](double v) { return std::log(v); });
}

/// a^n for an integer n (even powers are non-negative).
Interval PowInt(const Interval& a, int n);
/// a^b for general intervals: exp(b log a) for a > 0; integral point exponents use PowInt.
Interval Pow(const Interval& a, const Interval& b);
Interval Sin(const Interval& a);
Interval Cos(const Interval& a);
Interval Tan(const Interval& a);
Interval Atan2(const Interval& y, const Interval& x);
/// Functions monotone on their domain, clipped to it (asin/acos on [-1, 1]...).
Interval Asin(const Interval& a);
Interval Acos(const Interval& a);
Interval Floor(const Interval& a);
/// fmod(a, b) as C's (the sign of a); the hull over a period when a spans several.
Interval Mod(const Interval& a, const Interval& b);

}  // namespace snell::fn
