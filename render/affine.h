#pragma once

#include "render/math.h"
#include "render/ray.h"

#include <glm/mat4x4.hpp>

namespace snell::render {

/// An affine map y = A x + b with its inverse, stored as two 3x4 blocks. Mapping a point
/// carries its absolute error bound along (pbrt-v4's Transform on Point3fi), including the
/// rounding of mapping a spawned ray back, so offsets stay safe under non-uniform scales.
class Affine {
  public:
    /// The identity.
    Affine();
    /// From a 4x4 matrix and its inverse (bottom rows ignored: affine only).
    Affine(const glm::dmat4& m, const glm::dmat4& inv);

    dvec3 Point(const dvec3& p) const;
    dvec3 Vector(const dvec3& v) const;
    /// Normals map by the inverse transpose (not normalised).
    dvec3 Normal(const dvec3& n) const;
    dvec3 InversePoint(const dvec3& p) const;
    dvec3 InverseVector(const dvec3& v) const;

    /// Absolute error bound of Point(p) given the error bound `pErr` of p.
    dvec3 PointError(const dvec3& p, const dvec3& pErr) const;
    /// The world ray in object space; t parameters are preserved (directions not normalised).
    Ray InverseRay(const Ray& r) const {
        return Ray(InversePoint(r.o), InverseVector(r.d), r.tMax);
    }
    /// A conservative world box around the image of an object-space box.
    Bounds3 MapBounds(const Bounds3& b) const;

    /// True if A = s R with R orthogonal (|s| is returned in *scale).
    bool IsSimilarity(double* scale) const;
    /// True if A is diagonal (axis-aligned scale, possibly negative).
    bool IsAxisAligned() const;
    dvec3 Translation() const { return {m[0][3], m[1][3], m[2][3]}; }
    double Linear(int row, int col) const { return m[row][col]; }

  private:
    double m[3][4];
    double inv[3][4];
};

}  // namespace snell::render
