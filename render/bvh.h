#pragma once

#include "render/shape.h"
#include "render/tracer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace snell::render {

/// The closest hit over several primitives. Two primitives hit within the rounding of t
/// (coincident surfaces of different objects: a box standing on the floor, a pane in a wall)
/// are a tie, resolved in favour of the surface the ray enters: the ray meets the next
/// medium, not the gap of rounding size between the two, so the floor under a glass box is
/// seen through it without speckles.
class ClosestHitSearch {
  public:
    /// Searches (0, best->t); *best is updated in place.
    ClosestHitSearch(const Ray& ray, Hit* best, bool shadowQuery);
    /// Upper bound of t worth testing (the best t plus the tie tolerance).
    double Limit() const { return found ? std::min(tMax, best->t + Tolerance(best->t)) : tMax; }
    /// Tests one primitive; true if it was hit within the limit. Inline, with ties handled
    /// out of line: the traversal calls it for every primitive of every leaf it reaches.
    bool Consider(const Primitive* p) {
        Hit trial;
        trial.t = Limit();
        if (!p->Intersect(ray, &trial, shadowQuery)) return false;
        if (!found || trial.t < best->t - Tolerance(best->t)) {
            *best = trial;
            found = true;
            bestEnteringKnown = false;
        } else {
            ResolveTie(trial);
        }
        return true;
    }
    bool Found() const { return found; }

  private:
    double Tolerance(double t) const { return 256 * kMachineEpsilon * (originScale + std::abs(t)); }
    /// A hit within the tie tolerance of the best one: prefer the surface being entered,
    /// else the nearer one.
    void ResolveTie(const Hit& trial);
    bool Entering(const Hit& h) const;

    const Ray& ray;
    Hit* best;
    bool shadowQuery;
    double tMax;
    double originScale;
    bool found = false;
    bool bestEnteringKnown = false;
    bool bestEntering = false;
};

/// A bounding volume hierarchy over bounded primitives: binned SAH build (pbrt-v4's
/// BVHAggregate with 12 buckets), flattened depth-first into 48+8-byte nodes, traversed
/// front to back with a fixed stack.
class Bvh {
  public:
    /// Builds over `prims` (all with finite bounds). Leaves hold at most 4 primitives.
    /// Node bounds are exact; the SAH decisions use single-precision copies of the primitive
    /// bounds, so the build's scratch memory is 32 bytes per primitive (a 600k-sphere scene
    /// peaks while building).
    void Build(std::vector<const Primitive*> prims);
    void Intersect(const Ray& ray, ClosestHitSearch& search, RayStats& stats) const;
    /// A primitive with a shadow-casting hit on (0, ray.tMax), or null.
    const Primitive* IntersectP(const Ray& ray, RayStats& stats) const;

    std::size_t NodeCount() const { return nodes.size(); }
    std::size_t MemoryBytes() const;
    Bounds3 RootBounds() const { return nodes.empty() ? Bounds3() : nodes[0].bounds; }
    /// The primitives in the order of the leaves.
    const std::vector<const Primitive*>& Primitives() const { return ordered; }

  private:
    struct Node {
        Bounds3 bounds;
        std::uint32_t offset = 0;  ///< first primitive (leaf) or second child (interior)
        std::uint16_t count = 0;   ///< primitives in a leaf; 0 for interior nodes
        std::uint8_t axis = 0;     ///< split axis of an interior node
    };
    struct Item {
        glm::vec3 lo, hi;
        const Primitive* prim;
        Bounds3 Box() const { return Bounds3(dvec3(lo), dvec3(hi)); }
    };
    std::uint32_t BuildRange(std::vector<Item>& items, std::size_t begin, std::size_t end,
                             int depth);

    std::vector<Node> nodes;
    std::vector<const Primitive*> ordered;
};

/// The scene's top-level primitives: a BVH over bounded ones (or a plain list when there are
/// too few to pay for one) and a short list of unbounded ones (planes, inverse shapes).
class Aggregate {
  public:
    /// Sorts `prims` into bounded and unbounded; builds a BVH if more than `bvhThreshold`
    /// are bounded. Taken by value: callers move their list in, so it is not held twice.
    void Build(std::vector<const Primitive*> prims, std::size_t bvhThreshold = 2);
    bool Intersect(const Ray& ray, Hit* hit, bool shadowQuery, RayStats& stats) const;
    /// A primitive with a shadow-casting hit on (0, ray.tMax), or null.
    const Primitive* IntersectP(const Ray& ray, RayStats& stats) const;

    bool HasBvh() const { return useBvh; }
    const Bvh& GetBvh() const { return bvh; }
    std::size_t BoundedCount() const { return boundedCount; }
    std::size_t UnboundedCount() const { return unbounded.size(); }
    /// A fresh list of all primitives (BVH order, then the unbounded ones), for tests and
    /// whole-scene queries; the aggregate itself keeps no second list.
    std::vector<const Primitive*> All() const;
    std::size_t MemoryBytes() const;

  private:
    Bvh bvh;
    bool useBvh = false;
    std::size_t boundedCount = 0;
    std::vector<const Primitive*> bounded;  ///< only when no BVH was built
    std::vector<const Primitive*> unbounded;
};

}  // namespace snell::render
