#include "function/interval.h"

#include <numbers>

namespace snell::fn {

using interval_detail::Out2;

Interval PowInt(const Interval& a, int n) {
    if (n == 0) return {1.0, 1.0};
    if (n < 0) return Interval(1.0) / PowInt(a, -n);
    if (n == 1) return a;
    if (n == 2) return Sqr(a);
    // Monotone on each side of 0: odd powers everywhere, even powers of |a|.
    auto p = [n](double v) { return std::pow(v, n); };
    if (n % 2 == 1) return Out2(p(a.lo), p(a.hi));
    Interval m = Abs(a);
    Interval r = Out2(p(m.lo), p(m.hi));
    r.lo = std::max(r.lo, 0.0);
    return r;
}

Interval Pow(const Interval& a, const Interval& b) {
    if (b.IsPoint() && b.lo == std::round(b.lo) && std::abs(b.lo) < 1024)
        return PowInt(a, static_cast<int>(b.lo));
    if (a.lo < 0) {
        // Negative bases are only defined for integral exponents: point values decide.
        return Interval::Entire();
    }
    if (a.hi == 0) return {0.0, 0.0};
    // a^b = exp(b log a), monotone in each argument on a > 0: the extremes are at corners.
    double c[4] = {std::pow(a.lo, b.lo), std::pow(a.lo, b.hi), std::pow(a.hi, b.lo),
                   std::pow(a.hi, b.hi)};
    double lo = std::min({c[0], c[1], c[2], c[3]}), hi = std::max({c[0], c[1], c[2], c[3]});
    Interval r = Out2(lo, hi);
    r.lo = std::max(r.lo, 0.0);
    return r;
}

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// Whether phase + 2 pi k lies in [lo, hi] for some integer k, erring towards yes (the
/// interval then only gets wider, never wrong).
bool HitsPhase(double lo, double hi, double phase) {
    double slack = 1e-12 * (std::abs(lo) + std::abs(hi) + 1.0);
    double k = std::ceil((lo - slack - phase) / kTwoPi);
    return phase + kTwoPi * k <= hi + slack;
}

Interval ClampUnit(Interval r) { return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)}; }

}  // namespace

Interval Sin(const Interval& a) {
    if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.Width() >= kTwoPi) return {-1.0, 1.0};
    double s0 = std::sin(a.lo), s1 = std::sin(a.hi);
    Interval r = Out2(std::min(s0, s1), std::max(s0, s1));
    if (HitsPhase(a.lo, a.hi, std::numbers::pi / 2)) r.hi = 1.0;
    if (HitsPhase(a.lo, a.hi, -std::numbers::pi / 2)) r.lo = -1.0;
    return ClampUnit(r);
}

Interval Cos(const Interval& a) {
    if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.Width() >= kTwoPi) return {-1.0, 1.0};
    double c0 = std::cos(a.lo), c1 = std::cos(a.hi);
    Interval r = Out2(std::min(c0, c1), std::max(c0, c1));
    if (HitsPhase(a.lo, a.hi, 0.0)) r.hi = 1.0;
    if (HitsPhase(a.lo, a.hi, std::numbers::pi)) r.lo = -1.0;
    return ClampUnit(r);
}

Interval Tan(const Interval& a) {
    if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.Width() >= std::numbers::pi ||
        HitsPhase(a.lo, a.hi, std::numbers::pi / 2) || HitsPhase(a.lo, a.hi, -std::numbers::pi / 2))
        return Interval::Entire();
    return Out2(std::tan(a.lo), std::tan(a.hi));
}

Interval Atan2(const Interval& y, const Interval& x) {
    // Across the negative x axis the angle jumps from pi to -pi: the whole range.
    if (x.lo <= 0 && y.lo <= 0 && y.hi >= 0) return {-std::numbers::pi, std::numbers::pi};
    double c[4] = {std::atan2(y.lo, x.lo), std::atan2(y.lo, x.hi), std::atan2(y.hi, x.lo),
                   std::atan2(y.hi, x.hi)};
    // Away from the cut atan2 is monotone in each argument on the box: corners bound it.
    return Out2(std::min({c[0], c[1], c[2], c[3]}), std::max({c[0], c[1], c[2], c[3]}));
}

Interval Asin(const Interval& a) {
    if (a.hi < -1 || a.lo > 1) return Interval::Entire();
    return Out2(std::asin(std::max(a.lo, -1.0)), std::asin(std::min(a.hi, 1.0)));
}

Interval Acos(const Interval& a) {
    if (a.hi < -1 || a.lo > 1) return Interval::Entire();
    return Out2(std::acos(std::min(a.hi, 1.0)), std::acos(std::max(a.lo, -1.0)));
}

Interval Floor(const Interval& a) { return {std::floor(a.lo), std::floor(a.hi)}; }

Interval Mod(const Interval& a, const Interval& b) {
    if (a.IsPoint() && b.IsPoint()) {
        double m = std::fmod(a.lo, b.lo);
        return std::isnan(m) ? Interval::Entire() : Interval(m);
    }
    if (b.lo <= 0 && b.hi >= 0) return Interval::Entire();
    double m = std::max(std::abs(b.lo), std::abs(b.hi));
    // One period: fmod is a - b trunc(a / b), continuous where the quotient keeps its integer.
    if (b.IsPoint()) {
        double q0 = std::trunc(a.lo / b.lo), q1 = std::trunc(a.hi / b.lo);
        if (q0 == q1 && (a.lo >= 0 || a.hi <= 0))
            return interval_detail::Out(std::fmod(a.lo, b.lo), std::fmod(a.hi, b.lo));
    }
    if (a.lo >= 0) return {0.0, m};
    if (a.hi <= 0) return {-m, 0.0};
    return {-m, m};
}

}  // namespace snell::fn
