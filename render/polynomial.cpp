#include "render/polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace snell::render {

double EvaluatePolynomial(const double* c, int degree, double x) {
    double v = c[degree];
    for (int i = degree - 1; i >= 0; --i) v = std::fma(v, x, c[i]);
    return v;
}

namespace {

/// A root of a polynomial that is monotone on [a, b] with a sign change there.
double RefineRoot(const double* c, int degree, double a, double b, double fa) {
    double dc[kMaxPolynomialDegree];
    for (int i = 1; i <= degree; ++i) dc[i - 1] = i * c[i];
    double x = 0.5 * (a + b);
    for (int iter = 0; iter < 100; ++iter) {
        double fx = EvaluatePolynomial(c, degree, x);
        if (fx == 0) return x;
        // Keep the bracket: the sign change lies between a and b.
        if ((fx < 0) == (fa < 0)) {
            a = x;
            fa = fx;
        } else {
            b = x;
        }
        double dfx = EvaluatePolynomial(dc, degree - 1, x);
        double next = dfx != 0 ? x - fx / dfx : 0.5 * (a + b);
        // Newton only while it stays inside the bracket; bisect otherwise.
        if (!(next > a && next < b)) next = 0.5 * (a + b);
        if (next == x || b - a <= 2 * std::numeric_limits<double>::epsilon() * std::abs(x)) {
            return next;
        }
        x = next;
    }
    return x;
}

}  // namespace

int RealRoots(const double* c, int degree, double lo, double hi, double* roots, double* brackets) {
    // Leading zero coefficients lower the degree.
    while (degree > 0 && c[degree] == 0) --degree;
    if (degree <= 0 || !(lo <= hi)) return 0;
    if (degree == 1) {
        double x = -c[0] / c[1];
        if (!(x >= lo && x <= hi)) return 0;
        roots[0] = x;
        if (brackets) brackets[0] = brackets[1] = x;
        return 1;
    }
    // Critical points split [lo, hi] into monotone pieces.
    double dc[kMaxPolynomialDegree];
    for (int i = 1; i <= degree; ++i) dc[i - 1] = i * c[i];
    double crit[kMaxPolynomialDegree];
    int nCrit = RealRoots(dc, degree - 1, lo, hi, crit);
    double cuts[kMaxPolynomialDegree + 2];
    int nCuts = 0;
    cuts[nCuts++] = lo;
    for (int i = 0; i < nCrit; ++i)
        if (crit[i] > cuts[nCuts - 1] && crit[i] < hi) cuts[nCuts++] = crit[i];
    cuts[nCuts++] = hi;
    int n = 0;
    double fa = EvaluatePolynomial(c, degree, cuts[0]);
    if (fa == 0) {
        roots[n] = cuts[0];
        if (brackets) brackets[2 * n] = brackets[2 * n + 1] = cuts[0];
        ++n;
    }
    for (int i = 0; i + 1 < nCuts && n < degree; ++i) {
        double a = cuts[i], b = cuts[i + 1];
        double fb = EvaluatePolynomial(c, degree, b);
        if (fb == 0) {
            roots[n] = b;
            if (brackets) {
                brackets[2 * n] = a;
                brackets[2 * n + 1] = b;
            }
            ++n;
        } else if (fa != 0 && (fa < 0) != (fb < 0)) {
            roots[n] = RefineRoot(c, degree, a, b, fa);
            if (brackets) {
                brackets[2 * n] = a;
                brackets[2 * n + 1] = b;
            }
            ++n;
        }
        fa = fb;
    }
    return n;
}

int SignChangeRoots(const double* c, int degree, double lo, double hi, double fLo, double fHi,
                    double* roots) {
    while (degree > 0 && c[degree] == 0) --degree;
    if (!(lo <= hi)) return 0;
    double cuts[8], values[8];
    int n = 0;
    cuts[n] = lo;
    values[n++] = fLo;
    if (degree >= 2) {
        double dc[8], crit[8];
        for (int i = 1; i <= degree; ++i) dc[i - 1] = i * c[i];
        int nc = RealRoots(dc, degree - 1, lo, hi, crit);
        for (int i = 0; i < nc; ++i) {
            if (crit[i] <= cuts[n - 1] || crit[i] >= hi) continue;
            cuts[n] = crit[i];
            values[n++] = EvaluatePolynomial(c, degree, crit[i]);
        }
    }
    cuts[n] = hi;
    values[n++] = fHi;
    int count = 0;
    for (int i = 0; i + 1 < n; ++i) {
        bool negLo = values[i] < 0, negHi = values[i + 1] < 0;
        if (negLo == negHi) continue;
        roots[count++] = degree >= 1 ? RefineRoot(c, degree, cuts[i], cuts[i + 1],
                                                  negLo ? -1.0 : 1.0)
                                     : cuts[i];
    }
    return count;
}

}  // namespace snell::render
