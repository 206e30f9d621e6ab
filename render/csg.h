#pragma once

#include "render/shape.h"

#include <vector>

namespace snell::render {

/// How a CSG node combines its children's solids. POV-Ray's union keeps inner surfaces and is
/// flattened into the aggregate; inside another CSG node (or with `inverse`) it behaves as a
/// merge, since only its solid matters there.
enum class CsgKind { Merge, Intersection, Difference };

/// A CSG node: classifies intervals along the ray (regularised set operations on the
/// children's spans) instead of testing hit points with Inside() as POV-Ray does, so
/// coincident faces of members leave neither seams nor speckles.
class CsgNode final : public Primitive {
  public:
    CsgNode(CsgKind kind, std::vector<const Primitive*> children, bool inverse);

    Bounds3 Bounds() const override { return bounds; }
    bool Intersect(const Ray& ray, Hit* hit, bool shadowQuery) const override;
    bool IntersectP(const Ray& ray) const override;
    void Spans(const Ray& ray, double tMax, SpanList* out) const override;
    bool Inside(const dvec3& p) const override;

    std::size_t ChildCount() const { return children.size(); }

  private:
    /// The first surface boundary with t in (0, tMax), skipping no_shadow leaves for shadows.
    bool FirstSurface(const Ray& ray, double tMax, bool shadowQuery, Boundary* found) const;

    CsgKind kind;
    bool inverse;
    std::vector<const Primitive*> children;
    std::vector<Bounds3> childBounds;
    std::vector<bool> childBounded;
    Bounds3 bounds;
    bool bounded = false;  ///< finite bounds, worth a slab test before the span algebra
};

}  // namespace snell::render
