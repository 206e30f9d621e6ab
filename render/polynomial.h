#pragma once

namespace snell::render {

/// The highest degree RealRoots accepts (POV-Ray's poly goes to order 15).
inline constexpr int kMaxPolynomialDegree = 15;

/// All real roots of the polynomial c[0] + c[1] x + ... + c[degree] x^degree in [lo, hi],
/// sorted, by recursive isolation: the roots of the derivative split [lo, hi] into intervals
/// where the polynomial is monotone, and each sign change is then bracketed and refined by
/// safeguarded Newton-bisection in double. Finds every simple root whose sign change survives
/// rounding (unlike closed-form quartic formulas, which lose roots of grazing rays). Degree
/// at most kMaxPolynomialDegree; returns the number of roots written to `roots` (at most
/// `degree`). Each root's bracket is written to brackets[2i], brackets[2i+1] when `brackets` is not null.
int RealRoots(const double* c, int degree, double lo, double hi, double* roots,
              double* brackets = nullptr);

/// The roots in [lo, hi] of a polynomial of degree at most 6 whose values at the ends are
/// given as fLo and fHi (computed by the caller from exact data, so that two curves meeting at
/// a point agree on its sign there). The interval is split at the critical points; each
/// monotone part holds a root exactly when the signs at its ends differ (zero counts as
/// positive). Returns the count written to `roots` (at most degree).
int SignChangeRoots(const double* c, int degree, double lo, double hi, double fLo, double fHi,
                    double* roots);

/// Horner evaluation of c[0] + ... + c[degree] x^degree.
double EvaluatePolynomial(const double* c, int degree, double x);

}  // namespace snell::render
