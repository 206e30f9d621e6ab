#include "render/bvh.h"

#include "render/slab_test.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <limits>

namespace snell::render {

namespace {

constexpr int kBuckets = 12;
constexpr std::size_t kMaxLeaf = 4;
constexpr int kMaxDepth = 60;
// Cost of visiting a node relative to testing one primitive (spheres and boxes are cheap to
// test): larger values make fuller leaves and half as many nodes for the sphereflake.
constexpr double kTraversalCost = 4.0;

/// A bound in single precision for the SAH's estimates (clamped: finite doubles beyond the
/// float range would not convert).
glm::vec3 SingleBound(const dvec3& p) {
    constexpr double kMax = std::numeric_limits<float>::max();
    return glm::vec3(glm::clamp(p, dvec3(-kMax), dvec3(kMax)));
}

}  // namespace

void Bvh::Build(std::vector<const Primitive*> prims) {
    nodes.clear();
    ordered.clear();
    if (prims.empty()) return;
    std::vector<Item> items(prims.size());
    for (std::size_t i = 0; i < prims.size(); ++i) {
        Bounds3 b = prims[i]->Bounds();
        items[i] = Item{SingleBound(b.min), SingleBound(b.max), prims[i]};
    }
    std::vector<const Primitive*>().swap(prims);
    // The worst case (one primitive per leaf): pages of the reservation that stay unused are
    // never touched, so they cost no memory, and no reallocation copies the nodes at the peak.
    nodes.reserve(2 * items.size() - 1);
    ordered.reserve(items.size());
    BuildRange(items, 0, items.size(), 0);
}

std::uint32_t Bvh::BuildRange(std::vector<Item>& items, std::size_t begin, std::size_t end,
                              int depth) {
    std::uint32_t nodeIndex = static_cast<std::uint32_t>(nodes.size());
    nodes.emplace_back();
    Bounds3 bounds, centroids;
    for (std::size_t i = begin; i < end; ++i) {
        Bounds3 b = items[i].Box();
        bounds.Extend(b);
        centroids.Extend(b.Centroid());
    }
    std::size_t count = end - begin;
    auto makeLeaf = [&]() {
        Node& node = nodes[nodeIndex];
        // Exact bounds from the primitives (the items' are rounded to single precision).
        node.bounds = Bounds3();
        node.offset = static_cast<std::uint32_t>(ordered.size());
        node.count = static_cast<std::uint16_t>(count);
        for (std::size_t i = begin; i < end; ++i) {
            ordered.push_back(items[i].prim);
            node.bounds.Extend(items[i].prim->Bounds());
        }
        return nodeIndex;
    };
    if (count <= 1) return makeLeaf();

    int axis = centroids.MaxExtentAxis();
    double cmin = centroids.min[axis], cmax = centroids.max[axis];
    std::size_t mid = begin + count / 2;
    if (!(cmax > cmin)) {
        // All centroids coincide: no split helps, but leaves must stay small.
        if (count <= kMaxLeaf) return makeLeaf();
    } else if (depth >= kMaxDepth) {
        std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                         [axis](const Item& a, const Item& b) {
                             return a.Box().Centroid()[axis] < b.Box().Centroid()[axis];
                         });
    } else {
        struct Bucket {
            std::size_t count = 0;
            Bounds3 bounds;
        };
        std::array<Bucket, kBuckets> buckets;
        double scale = kBuckets / (cmax - cmin);
        auto bucketOf = [&](const Item& it) {
            int b = static_cast<int>((it.Box().Centroid()[axis] - cmin) * scale);
            return std::clamp(b, 0, kBuckets - 1);
        };
        for (std::size_t i = begin; i < end; ++i) {
            Bucket& b = buckets[bucketOf(items[i])];
            ++b.count;
            b.bounds.Extend(items[i].Box());
        }
        // Sweep from both sides to get the SAH cost of each of the kBuckets-1 splits.
        std::array<double, kBuckets - 1> costs{};
        Bounds3 below;
        std::size_t countBelow = 0;
        for (int i = 0; i < kBuckets - 1; ++i) {
            below.Extend(buckets[i].bounds);
            countBelow += buckets[i].count;
            costs[i] = countBelow * below.HalfArea();
        }
        Bounds3 above;
        std::size_t countAbove = 0;
        for (int i = kBuckets - 1; i >= 1; --i) {
            above.Extend(buckets[i].bounds);
            countAbove += buckets[i].count;
            costs[i - 1] += countAbove * above.HalfArea();
        }
        int best = 0;
        for (int i = 1; i < kBuckets - 1; ++i)
            if (costs[i] < costs[best]) best = i;
        double area = bounds.HalfArea();
        double leafCost = static_cast<double>(count);
        double splitCost = kTraversalCost + (area > 0 ? costs[best] / area : 0.0);
        if (count <= kMaxLeaf && leafCost <= splitCost) return makeLeaf();
        auto it = std::partition(items.begin() + begin, items.begin() + end,
                                 [&](const Item& item) { return bucketOf(item) <= best; });
        mid = static_cast<std::size_t>(it - items.begin());
        if (mid == begin || mid == end) mid = begin + count / 2;
    }
    if (mid == begin || mid == end) {
        mid = begin + count / 2;
        std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                         [axis](const Item& a, const Item& b) {
                             return a.Box().Centroid()[axis] < b.Box().Centroid()[axis];
                         });
    }
    BuildRange(items, begin, mid, depth + 1);
    std::uint32_t second = BuildRange(items, mid, end, depth + 1);
    Node& node = nodes[nodeIndex];
    node.bounds = Union(nodes[nodeIndex + 1].bounds, nodes[second].bounds);
    node.offset = second;
    node.count = 0;
    node.axis = static_cast<std::uint8_t>(axis);
    return nodeIndex;
}

std::size_t Bvh::MemoryBytes() const {
    // size, not capacity: the unused part of the nodes' reservation is never touched.
    return nodes.size() * sizeof(Node) + ordered.capacity() * sizeof(const Primitive*);
}

ClosestHitSearch::ClosestHitSearch(const Ray& ray, Hit* best, bool shadowQuery)
    : ray(ray), best(best), shadowQuery(shadowQuery), tMax(best->t) {
    double dirScale = MaxAbsComponent(ray.d);
    originScale = dirScale > 0 ? MaxAbsComponent(ray.o) / dirScale : 0.0;
}

bool ClosestHitSearch::Entering(const Hit& h) const {
    SurfaceInteraction si = h.shape->Interact(ray, h, false);
    return glm::dot(si.n, ray.d) < 0;
}

void ClosestHitSearch::ResolveTie(const Hit& trial) {
    if (!bestEnteringKnown) {
        bestEntering = Entering(*best);
        bestEnteringKnown = true;
    }
    bool entering = Entering(trial);
    if ((entering && !bestEntering) || (entering == bestEntering && trial.t < best->t)) {
        *best = trial;
        bestEntering = entering;
    }
}

void Bvh::Intersect(const Ray& ray, ClosestHitSearch& search, RayStats& stats) const {
    if (nodes.empty()) return;
    SlabTest slabs(ray);
    std::uint32_t stack[128];  // depth <= kMaxDepth + log2(n) (median splits)
    int top = 0;
    std::uint32_t current = 0;
    while (true) {
        const Node& node = nodes[current];
        ++stats.bvhNodeVisits;
        if (slabs.Hits(node.bounds, search.Limit())) {
            if (node.count > 0) {
                for (std::uint32_t i = 0; i < node.count; ++i) {
                    ++stats.intersectionTests;
                    search.Consider(ordered[node.offset + i]);
                }
                if (top == 0) break;
                current = stack[--top];
            } else if (slabs.Negative(node.axis)) {
                stack[top++] = current + 1;
                current = node.offset;
            } else {
                stack[top++] = node.offset;
                current = current + 1;
            }
        } else {
            if (top == 0) break;
            current = stack[--top];
        }
    }
}

const Primitive* Bvh::IntersectP(const Ray& ray, RayStats& stats) const {
    if (nodes.empty()) return nullptr;
    SlabTest slabs(ray);
    std::uint32_t stack[128];  // depth <= kMaxDepth + log2(n) (median splits)
    int top = 0;
    std::uint32_t current = 0;
    while (true) {
        const Node& node = nodes[current];
        ++stats.bvhNodeVisits;
        if (slabs.Hits(node.bounds, ray.tMax)) {
            if (node.count > 0) {
                for (std::uint32_t i = 0; i < node.count; ++i) {
                    ++stats.intersectionTests;
                    const Primitive* p = ordered[node.offset + i];
                    if (p->IntersectP(ray)) return p;
                }
                if (top == 0) break;
                current = stack[--top];
            } else if (slabs.Negative(node.axis)) {
                stack[top++] = current + 1;
                current = node.offset;
            } else {
                stack[top++] = node.offset;
                current = current + 1;
            }
        } else {
            if (top == 0) break;
            current = stack[--top];
        }
    }
    return nullptr;
}

// ------------------------------------------------------------------------------- aggregate

void Aggregate::Build(std::vector<const Primitive*> prims, std::size_t bvhThreshold) {
    unbounded.clear();
    bounded.clear();
    // Bounded primitives stay in prims, in order; unbounded ones move to their short list.
    std::size_t kept = 0;
    for (const Primitive* p : prims) {
        Bounds3 b = p->Bounds();
        if (b.IsEmpty()) continue;  // an empty CSG intersection: nothing to hit
        if (b.IsFinite())
            prims[kept++] = p;
        else
            unbounded.push_back(p);
    }
    prims.resize(kept);
    boundedCount = kept;
    useBvh = kept > bvhThreshold;
    if (useBvh) {
        bvh.Build(std::move(prims));
    } else {
        prims.shrink_to_fit();
        bounded = std::move(prims);
    }
}

std::vector<const Primitive*> Aggregate::All() const {
    std::vector<const Primitive*> all = useBvh ? bvh.Primitives() : bounded;
    all.insert(all.end(), unbounded.begin(), unbounded.end());
    return all;
}

std::size_t Aggregate::MemoryBytes() const {
    return bvh.MemoryBytes() + (bounded.capacity() + unbounded.capacity()) * sizeof(void*);
}

bool Aggregate::Intersect(const Ray& ray, Hit* hit, bool shadowQuery, RayStats& stats) const {
    ClosestHitSearch search(ray, hit, shadowQuery);
    if (useBvh) {
        bvh.Intersect(ray, search, stats);
    } else {
        for (const Primitive* p : bounded) {
            ++stats.intersectionTests;
            search.Consider(p);
        }
    }
    for (const Primitive* p : unbounded) {
        ++stats.intersectionTests;
        search.Consider(p);
    }
    return search.Found();
}

const Primitive* Aggregate::IntersectP(const Ray& ray, RayStats& stats) const {
    for (const Primitive* p : unbounded) {
        ++stats.intersectionTests;
        if (p->IntersectP(ray)) return p;
    }
    if (useBvh) return bvh.IntersectP(ray, stats);
    for (const Primitive* p : bounded) {
        ++stats.intersectionTests;
        if (p->IntersectP(ray)) return p;
    }
    return nullptr;
}

}  // namespace snell::render
