// The watertight ray-triangle test against CGAL's exact kernel: rays aimed exactly at the
// vertices and shared edges of a closed mesh (and at random points of it) must hit where the
// exact predicates say the ray meets the surface, at the exact first distance, at every scale
// from 1e-6 to 1e6. A crack between adjacent triangles would show as a miss.

#include "tests/render/core_test_util.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace snell::render {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using testing::RandomDirection;

/// A closed, lumpy sphere: an octahedron subdivided `levels` times, vertices pushed out to
/// radius 1 +- 0.2 (so neighbouring triangles are not coplanar), then scaled.
std::shared_ptr<scene::MeshData> LumpySphere(int levels, double scale) {
    auto d = std::make_shared<scene::MeshData>();
    std::vector<dvec3> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<std::array<std::uint32_t, 3>> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                                   {0, 5, 2}, {2, 5, 1}, {1, 5, 3}, {3, 5, 0}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
        auto middle = [&](std::uint32_t a, std::uint32_t b) {
            auto key = std::minmax(a, b);
            auto it = mid.find(key);
            if (it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[a] + v[b]));
            return mid[key] = static_cast<std::uint32_t>(v.size() - 1);
        };
        std::vector<std::array<std::uint32_t, 3>> next;
        for (const auto& t : f) {
            std::uint32_t ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
            next.push_back({t[0], ab, ca});
            next.push_back({ab, t[1], bc});
            next.push_back({ca, bc, t[2]});
            next.push_back({ab, bc, ca});
        }
        f.swap(next);
    }
    for (dvec3& p : v) p *= scale * (1 + 0.2 * std::sin(7 * p.x + 3 * p.y) * std::cos(5 * p.z));
    d->vertices = v;
    d->faces = f;
    d->insideVector = {0.3, 0.5, 0.7};
    return d;
}

K::Point_3 P(const dvec3& p) { return K::Point_3(p.x, p.y, p.z); }

/// The exact first t > 0 at which the ray meets the mesh (t along the double direction d),
/// or none.
std::optional<double> ExactFirstHit(const scene::MeshData& m, const dvec3& o, const dvec3& d) {
    K::Ray_3 ray(P(o), K::Vector_3(d.x, d.y, d.z));
    std::optional<K::FT> best;
    K::FT dd = K::Vector_3(d.x, d.y, d.z).squared_length();
    for (const auto& f : m.faces) {
        K::Triangle_3 tri(P(m.vertices[f[0]]), P(m.vertices[f[1]]), P(m.vertices[f[2]]));
        if (!CGAL::do_intersect(ray, tri)) continue;
        auto x = CGAL::intersection(ray, tri);
        if (!x) continue;
        K::Point_3 hit;
        if (const K::Point_3* p = boost::get<K::Point_3>(&*x))
            hit = *p;
        else if (const K::Segment_3* s = boost::get<K::Segment_3>(&*x))
            hit = s->source();  // a ray in the triangle's plane: its first point
        else
            continue;
        // t = (hit - o) . d / |d|^2, exactly.
        K::FT t = (hit - P(o)) * K::Vector_3(d.x, d.y, d.z) / dd;
        if (t > 0 && (!best || t < *best)) best = t;
    }
    if (!best) return std::nullopt;
    // The exact value (to_double of a lazy number may round its interval, not the value).
    return CGAL::to_double(CGAL::exact(*best));
}

TEST(MeshOracle, RaysAtSharedEdgesAndVerticesHitAtTheExactDistance) {
    for (double scale : {1e-6, 1.0, 1e6}) {
        auto mesh = LumpySphere(2, scale);  // 128 triangles
        scene::Scene sc;
        sc.objects.push_back(testing::MakeObject(scene::Mesh{mesh}));
        auto built = testing::BuildCore(sc);
        const Primitive* prim = built->aggregate.All().at(0);
        std::mt19937_64 rng(2024);
        int misses = 0, wrongT = 0, aimed = 0;
        double worst = 0;  // the largest error of t relative to the ray's length
        // Aims at `target`, a point of the faces `around` (a vertex's fan, an edge's two faces,
        // one face) from a side that all of them face: the ray crosses the surface there, no
        // tangent touch. Occluded targets are skipped (what is in front may be grazed).
        auto check = [&](const dvec3& target, const std::vector<std::uint32_t>& around) {
            dvec3 d;
            for (int attempt = 0;; ++attempt) {
                if (attempt == 50) return;
                d = -RandomDirection(rng);
                bool front = true;
                for (std::uint32_t f : around) {
                    const auto& t = mesh->faces[f];
                    dvec3 n = glm::normalize(glm::cross(mesh->vertices[t[1]] - mesh->vertices[t[0]],
                                                        mesh->vertices[t[2]] - mesh->vertices[t[0]]));
                    front = front && glm::dot(n, d) < -0.2;
                }
                if (front) break;
            }
            dvec3 origin = target - d * (4 * scale);
            std::optional<double> exact = ExactFirstHit(*mesh, origin, d);
            double tTarget = glm::length(target - origin);
            if (!exact || std::abs(*exact - tTarget) > 1e-9 * scale) return;
            ++aimed;
            Hit hit;
            Ray ray(origin, d);
            if (!prim->Intersect(ray, &hit, false)) {
                ++misses;
                return;
            }
            worst = std::max(worst, std::abs(hit.t - *exact) / (4 * scale));
            if (std::abs(hit.t - *exact) > 1e-12 * 4 * scale) {
                ++wrongT;
                if (wrongT < 4)
                    ADD_FAILURE() << "t " << hit.t << " exact " << *exact << " target " << tTarget
                                  << " faces " << around.size() << " part " << hit.part;
            }
        };
        std::vector<std::vector<std::uint32_t>> fan(mesh->vertices.size());
        for (std::uint32_t f = 0; f < mesh->faces.size(); ++f)
            for (std::uint32_t v : mesh->faces[f]) fan[v].push_back(f);
        for (std::size_t i = 0; i < mesh->vertices.size(); ++i)
            for (int k = 0; k < 3; ++k) check(mesh->vertices[i], fan[i]);  // exactly a vertex
        std::uniform_real_distribution<double> uni(0, 1);
        for (std::uint32_t f = 0; f < mesh->faces.size(); ++f) {
            const auto& t = mesh->faces[f];
            for (int e = 0; e < 3; ++e) {
                std::uint32_t a = t[e], b = t[(e + 1) % 3];
                std::vector<std::uint32_t> both;
                for (std::uint32_t g : fan[a])
                    if (std::find(fan[b].begin(), fan[b].end(), g) != fan[b].end()) both.push_back(g);
                const dvec3 &pa = mesh->vertices[a], &pb = mesh->vertices[b];
                for (double u : {0.5, 0.25, 1.0 / 3}) check(pa + u * (pb - pa), both);  // an edge
            }
            double u = uni(rng), w = uni(rng) * (1 - u);
            const dvec3 &a = mesh->vertices[t[0]], &b = mesh->vertices[t[1]],
                        &c = mesh->vertices[t[2]];
            check(a + u * (b - a) + w * (c - a), {f});  // inside a face
        }
        EXPECT_GT(aimed, 800) << "scale " << scale;
        EXPECT_EQ(misses, 0) << "scale " << scale;
        EXPECT_EQ(wrongT, 0) << "scale " << scale << ", worst relative error of t " << worst;
    }
}

}  // namespace
}  // namespace snell::render
