#include "render/texture/checker.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace snell::render {

namespace {

/// q on the cell starting at integer k: +1 for even k, -1 for odd. fmod is exact, and beyond
/// 2^53 every double is even, which is as good an answer as any.
double CellSign(double k) { return std::fmod(std::abs(k), 2.0) == 0.0 ? 1.0 : -1.0; }

/// q's second antiderivative minus its linear trend x/2: periodic with period 2, |P| <= 1/8.
/// On one period, the antiderivative of q is y on [0,1) and 2 - y on [1,2); integrating once
/// more gives y^2/2 and 2y - y^2/2 - 1.
double PeriodicSecondAntiderivative(double x) {
    double y = x - 2.0 * std::floor(x * 0.5);
    if (y < 0.0) y = 0.0;  // floor rounding for huge |x|
    double t = y < 1.0 ? 0.5 * y * y : 2.0 * y - 0.5 * y * y - 1.0;
    return t - 0.5 * y;
}

/// CDF of the unit tent on [-1, 1] at u.
double TentCdf(double u) {
    u = std::clamp(u, -1.0, 1.0);
    return u <= 0.0 ? 0.5 * (1.0 + u) * (1.0 + u) : 1.0 - 0.5 * (1.0 - u) * (1.0 - u);
}

}  // namespace

double CheckerPoint(const glm::dvec3& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return 0.5;
    double q = CellSign(std::floor(p.x + kCheckerOffset)) *
               CellSign(std::floor(p.y + kCheckerOffset)) *
               CellSign(std::floor(p.z + kCheckerOffset));
    return q > 0.0 ? 0.0 : 1.0;
}

double SquareWaveBoxMean(double c, double h) {
    if (!std::isfinite(c)) return 0.0;
    if (!(h > 0.0)) return CellSign(std::floor(c));
    if (h > kCheckerWideLimit || !std::isfinite(h)) return 0.0;
    double a = c - h, b = c + h;
    double ka = std::floor(a), kb = std::floor(b);
    if (ka == kb) return CellSign(ka);
    double len = b - a;
    if (!(len > 0.0)) return CellSign(std::floor(c));
    double sa = CellSign(ka);
    // Whole cells between the two partial ones alternate in sign: they cancel in pairs and
    // an odd count leaves the first of them, the cell after ka.
    double whole = kb - ka - 1.0;
    double wholeSum = std::fmod(whole, 2.0) == 1.0 ? -sa : 0.0;
    double sum = sa * ((ka + 1.0) - a) + CellSign(kb) * (b - kb) + wholeSum;
    return std::clamp(sum / len, -1.0, 1.0);
}

double SquareWaveTentMean(double c, double h) {
    if (!std::isfinite(c)) return 0.0;
    if (!(h > 0.0)) return CellSign(std::floor(c));
    if (h > kCheckerWideLimit || !std::isfinite(h)) return 0.0;
    double lo = c - h, hi = c + h;
    double klo = std::floor(lo), khi = std::floor(hi);
    if (klo == khi) return CellSign(klo);
    if (h < 1.0) {
        // At most two boundaries inside (c - h, c + h): sum the cells with the tent's CDF.
        double sum = 0.0, prevCdf = 0.0, sign = CellSign(klo);
        int guard = 0;  // 2h < 2 crosses at most two boundaries; the guard is for rounding
        for (double k = klo + 1.0; k <= khi && guard < 3; k += 1.0, ++guard) {
            double cdf = TentCdf((k - c) / h);
            sum += sign * (cdf - prevCdf);
            prevCdf = cdf;
            sign = -sign;
        }
        sum += sign * (1.0 - prevCdf);
        return std::clamp(sum, -1.0, 1.0);
    }
    // The linear trend of the second antiderivative has zero second difference; subtracting
    // it keeps the terms bounded so the difference does not cancel catastrophically.
    double second = PeriodicSecondAntiderivative(hi) - 2.0 * PeriodicSecondAntiderivative(c) +
                    PeriodicSecondAntiderivative(lo);
    return std::clamp(second / (h * h), -1.0, 1.0);
}

double CheckerFiltered(const glm::dvec3& p, const glm::dvec3& halfWidth, CheckerFilterShape shape) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return 0.5;
    double q = 1.0;
    for (int i = 0; i < 3 && q != 0.0; ++i) {
        double c = p[i] + kCheckerOffset;
        double h = std::isfinite(halfWidth[i]) ? std::max(halfWidth[i], 0.0) : kCheckerWideLimit;
        q *= shape == CheckerFilterShape::Box ? SquareWaveBoxMean(c, h) : SquareWaveTentMean(c, h);
    }
    return std::clamp(0.5 * (1.0 - q), 0.0, 1.0);
}

glm::dvec3 CheckerHalfWidths(const Footprint& footprint, CheckerFilterShape shape) {
    // Variance of the parallelogram along axis i: (dpdx_i^2 + dpdy_i^2) / 12 (plus cube^2/12).
    // A box of half-width h has variance h^2/3, a tent of half-width h has h^2/6.
    double factor = shape == CheckerFilterShape::Box ? 0.25 : 0.5;
    glm::dvec3 h;
    for (int i = 0; i < 3; ++i) {
        double a = footprint.dpdx[i], b = footprint.dpdy[i], c = footprint.cube;
        double big = std::max({std::abs(a), std::abs(b), std::abs(c)});
        if (big == 0.0 || !std::isfinite(big)) {
            h[i] = big == 0.0 ? 0.0 : kCheckerWideLimit;
            continue;
        }
        a /= big, b /= big, c /= big;  // avoid overflow for derivatives near the 1e8 clamp
        h[i] = big * std::sqrt(factor * (a * a + b * b + c * c));
    }
    return h;
}

int CheckerProbeCount(const Footprint& footprint) {
    if (footprint.cube != 0.0) return 1;
    double a = glm::length(footprint.dpdx), b = glm::length(footprint.dpdy);
    double longSide = std::max(a, b), shortSide = std::min(a, b);
    if (!std::isfinite(longSide)) return 1;
    // Below half a cell the footprint meets at most one corner, and a strip two cells wide
    // averages every direction to nearly grey: one box serves both.
    if (longSide <= 0.5 || shortSide >= 2.0) return 1;
    double ratio = longSide / std::max(shortSide, longSide / kMaxCheckerProbes);
    return std::clamp(static_cast<int>(std::ceil(ratio - 1e-9)), 1, kMaxCheckerProbes);
}

double CheckerFootprintMean(const glm::dvec3& p, const Footprint& footprint,
                            const glm::dvec3& halfWidth, CheckerFilterShape shape) {
    int n = shape == CheckerFilterShape::Box ? CheckerProbeCount(footprint) : 1;
    if (n == 1) return CheckerFiltered(p, halfWidth, shape);
    bool xLonger = glm::length(footprint.dpdx) >= glm::length(footprint.dpdy);
    glm::dvec3 longSide = xLonger ? footprint.dpdx : footprint.dpdy;
    Footprint strip = footprint;
    (xLonger ? strip.dpdx : strip.dpdy) = longSide / static_cast<double>(n);
    glm::dvec3 h = CheckerHalfWidths(strip, shape);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        double offset = (i + 0.5) / n - 0.5;
        sum += CheckerFiltered(p + offset * longSide, h, shape);
    }
    return std::clamp(sum / n, 0.0, 1.0);
}

}  // namespace snell::render
