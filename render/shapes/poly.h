#pragma once

#include "render/shape.h"

#include <vector>

namespace snell::render {

/// POV-Ray's poly, cubic, quartic and quadric: the solid P(x, y, z) < 0 of a polynomial of
/// order 1..15. Along a ray the polynomial becomes one in the ray parameter, set up around the
/// point of the line closest to the origin along the unit direction (small, well-scaled
/// coefficients); its real roots are isolated by the recursive derivative splitting of
/// render/polynomial.h (every root whose sign change survives rounding) and refined by
/// safeguarded Newton. Hit points carry P's rounding error divided by |grad P| as their error
/// bound, so spawned rays leave the surface cleanly.
class Poly final : public Shape {
  public:
    struct Term {
        int i, j, k;  ///< powers of x, y, z
        double c;
    };
    /// `coefficients` in POV-Ray's term order for `order` (x^N first, the constant last).
    Poly(int order, const std::vector<double>& coefficients);

    /// The real roots of the line with the surface (t of `r`), sorted; at most order.
    int Roots(const Ray& r, double* t) const;
    double Value(const dvec3& p) const;
    dvec3 Gradient(const dvec3& p) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    /// sum |c| |x|^i |y|^j |z|^k: scales P's rounding error at p.
    double Magnitude(const dvec3& p) const;
    int order;
    std::vector<Term> terms;  ///< non-zero terms only
};

/// The (i, j, k) powers of POV-Ray's poly term number `index` of order `order`: for i from
/// order down to 0, j from order - i down to 0, k from order - i - j down to 0.
void PolyTermPowers(int order, int index, int* i, int* j, int* k);
/// (order + 1)(order + 2)(order + 3) / 6.
int PolyTermCount(int order);

}  // namespace snell::render
