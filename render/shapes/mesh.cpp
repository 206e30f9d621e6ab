#include "render/shapes/mesh.h"

#include "render/shapes/prism.h"
#include "render/slab_test.h"

#include <algorithm>
#include <cmath>

namespace snell::render {

namespace {

float Down(double v) {
    float f = static_cast<float>(v);
    return static_cast<double>(f) > v ? std::nextafter(f, -INFINITY) : f;
}
float Up(double v) {
    float f = static_cast<float>(v);
    return static_cast<double>(f) < v ? std::nextafter(f, INFINITY) : f;
}

constexpr std::size_t kLeafSize = 4;

}  // namespace

TriangleMesh::TriangleMesh(std::vector<dvec3> vertices,
                           std::vector<std::array<std::uint32_t, 3>> faces,
                           std::vector<dvec3> normals,
                           std::vector<std::array<std::uint32_t, 3>> normalIndices,
                           dvec3 insideVector)
    : vertices(std::move(vertices)),
      faces(std::move(faces)),
      normals(std::move(normals)),
      normalIndices(std::move(normalIndices)),
      insideVector(insideVector) {
    // POV-Ray interpolates unit normals.
    for (dvec3& n : this->normals) {
        double len = glm::length(n);
        if (len > 0) n /= len;
    }
    std::vector<std::uint32_t> order(this->faces.size());
    std::vector<Bounds3> boxes(this->faces.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = static_cast<std::uint32_t>(i);
        for (std::uint32_t v : this->faces[i]) boxes[i].Extend(this->vertices[v]);
        bounds.Extend(boxes[i]);
    }
    nodes.reserve(2 * order.size() / kLeafSize + 1);
    if (!order.empty()) Build(order, boxes, 0, order.size());
    // Faces in leaf order: leaves address contiguous ranges.
    std::vector<std::array<std::uint32_t, 3>> sorted(order.size()), sortedNormals;
    // (kNoNormal in a face's normal indices: that face is flat.)
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = this->faces[order[i]];
    this->faces.swap(sorted);
    if (!this->normalIndices.empty()) {
        sortedNormals.resize(order.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            sortedNormals[i] = this->normalIndices[order[i]];
        this->normalIndices.swap(sortedNormals);
    }
}

std::uint32_t TriangleMesh::Build(std::vector<std::uint32_t>& order, std::vector<Bounds3>& boxes,
                                  std::size_t begin, std::size_t end) {
    Bounds3 b, centroids;
    for (std::size_t i = begin; i < end; ++i) {
        b.Extend(boxes[order[i]]);
        centroids.Extend(boxes[order[i]].Centroid());
    }
    auto index = static_cast<std::uint32_t>(nodes.size());
    nodes.emplace_back();
    Node& n = nodes.back();
    for (int k = 0; k < 3; ++k) {
        n.lo[k] = Down(b.min[k]);
        n.hi[k] = Up(b.max[k]);
    }
    if (end - begin <= kLeafSize) {
        n.offset = static_cast<std::uint32_t>(begin);
        n.count = static_cast<std::uint16_t>(end - begin);
        return index;
    }
    // Median split on the widest axis of the centroids: O(n log n), and good enough for the
    // dense, evenly sized triangles of meshes.
    int axis = centroids.MaxExtentAxis();
    std::size_t mid = (begin + end) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](std::uint32_t a, std::uint32_t c) {
                         return boxes[a].Centroid()[axis] < boxes[c].Centroid()[axis];
                     });
    nodes[index].axis = static_cast<std::uint8_t>(axis);
    nodes[index].count = 0;
    Build(order, boxes, begin, mid);
    std::uint32_t second = Build(order, boxes, mid, end);
    nodes[index].offset = second;
    return index;
}

template <class Visit>
void TriangleMesh::Traverse(const Ray& r, double tMax, Visit&& visit) const {
    if (nodes.empty()) return;
    SlabTest slabs(r);
    std::uint32_t stack[64];
    int top = 0;
    std::uint32_t current = 0;
    for (;;) {
        const Node& n = nodes[current];
        Bounds3 box(dvec3(n.lo[0], n.lo[1], n.lo[2]), dvec3(n.hi[0], n.hi[1], n.hi[2]));
        if (slabs.Hits(box, tMax)) {
            if (n.count > 0) {
                for (std::uint32_t i = 0; i < n.count; ++i)
                    if (!visit(n.offset + i, &tMax)) return;
            } else if (slabs.Negative(n.axis)) {
                if (top < 64) stack[top++] = current + 1;
                current = n.offset;
                continue;
            } else {
                if (top < 64) stack[top++] = n.offset;
                current = current + 1;
                continue;
            }
        }
        if (top == 0) return;
        current = stack[--top];
    }
}

bool TriangleMesh::HitTriangle(const Ray& r, std::uint32_t face, double tMax, double* t,
                               double* bary) const {
    const auto& f = faces[face];
    dvec3 p0 = vertices[f[0]] - r.o, p1 = vertices[f[1]] - r.o, p2 = vertices[f[2]] - r.o;
    // Permute so that z is the largest direction component, then shear the ray onto +z.
    dvec3 ad = Abs(r.d);
    int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    dvec3 d(r.d[kx], r.d[ky], r.d[kz]);
    p0 = dvec3(p0[kx], p0[ky], p0[kz]);
    p1 = dvec3(p1[kx], p1[ky], p1[kz]);
    p2 = dvec3(p2[kx], p2[ky], p2[kz]);
    if (d.z == 0) return false;
    double sx = -d.x / d.z, sy = -d.y / d.z, sz = 1 / d.z;
    p0.x += sx * p0.z;
    p0.y += sy * p0.z;
    p1.x += sx * p1.z;
    p1.y += sy * p1.z;
    p2.x += sx * p2.z;
    p2.y += sy * p2.z;
    // Edge functions; each is exact in sign for the shared edge of two triangles (the same
    // products of the same sheared vertices), so no ray slips between them.
    double e0 = DifferenceOfProducts(p1.x, p2.y, p1.y, p2.x);
    double e1 = DifferenceOfProducts(p2.x, p0.y, p2.y, p0.x);
    double e2 = DifferenceOfProducts(p0.x, p1.y, p0.y, p1.x);
    if ((e0 < 0 || e1 < 0 || e2 < 0) && (e0 > 0 || e1 > 0 || e2 > 0)) return false;
    double det = e0 + e1 + e2;
    if (det == 0) return false;
    p0.z *= sz;
    p1.z *= sz;
    p2.z *= sz;
    double tScaled = e0 * p0.z + e1 * p1.z + e2 * p2.z;
    if (det < 0 && (tScaled >= 0 || tScaled < tMax * det)) return false;
    if (det > 0 && (tScaled <= 0 || tScaled > tMax * det)) return false;
    double invDet = 1 / det;
    double tt = tScaled * invDet;
    // pbrt-v4's conservative bound: t must exceed the rounding error of its computation.
    double maxZt = MaxComponent(Abs(dvec3(p0.z, p1.z, p2.z)));
    double deltaZ = Gamma(3) * maxZt;
    double maxXt = MaxComponent(Abs(dvec3(p0.x, p1.x, p2.x)));
    double maxYt = MaxComponent(Abs(dvec3(p0.y, p1.y, p2.y)));
    double deltaX = Gamma(5) * (maxXt + maxZt), deltaY = Gamma(5) * (maxYt + maxZt);
    double deltaE = 2 * (Gamma(2) * maxXt * maxYt + deltaY * maxXt + deltaX * maxYt);
    double maxE = MaxComponent(Abs(dvec3(e0, e1, e2)));
    double deltaT =
        3 * (Gamma(3) * maxE * maxZt + deltaE * maxZt + deltaZ * maxE) * std::abs(invDet);
    if (tt <= deltaT) return false;
    *t = tt;
    bary[0] = e0 * invDet;
    bary[1] = e1 * invDet;
    bary[2] = e2 * invDet;
    return true;
}

bool TriangleMesh::Intersect(const Ray& r, double tMax, double* t, std::uint32_t* face,
                             double* b1, double* b2) const {
    bool found = false;
    Traverse(r, tMax, [&](std::uint32_t f, double* limit) {
        double tt, b[3];
        if (HitTriangle(r, f, *limit, &tt, b)) {
            *limit = tt;
            *t = tt;
            *face = f;
            *b1 = b[1];
            *b2 = b[2];
            found = true;
        }
        return true;
    });
    return found;
}

int TriangleMesh::AllCrossings(const Ray& r, double* t, std::uint32_t* face, int max) const {
    // Both directions along the line: the ray and its reverse from the same origin.
    int n = 0;
    for (double sign : {1.0, -1.0}) {
        Ray half(r.o, sign * r.d);
        Traverse(half, kInfinity, [&](std::uint32_t f, double*) {
            double tt, b[3];
            if (HitTriangle(half, f, kInfinity, &tt, b) && n < max) {
                t[n] = sign * tt;
                face[n] = f;
                ++n;
            }
            return n < max;
        });
    }
    return n;
}

bool TriangleMesh::Inside(const dvec3& p) const {
    if (!Solid() || !bounds.Contains(p)) return false;
    // POV-Ray: an odd number of crossings of the ray from p along inside_vector.
    int crossings = 0;
    Ray ray(p, insideVector);
    Traverse(ray, kInfinity, [&](std::uint32_t f, double*) {
        double tt, b[3];
        if (HitTriangle(ray, f, kInfinity, &tt, b)) ++crossings;
        return true;
    });
    return crossings % 2 == 1;
}

void TriangleMesh::Geometry(const Ray& r, double t, std::uint32_t face, LocalGeometry* g) const {
    const auto& f = faces[face];
    const dvec3 &p0 = vertices[f[0]], &p1 = vertices[f[1]], &p2 = vertices[f[2]];
    // The barycentrics again (the hit was found for this face at this t).
    double tt, b[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    HitTriangle(r, face, kInfinity, &tt, b);
    g->p = b[0] * p0 + b[1] * p1 + b[2] * p2;
    g->pErr = Gamma(7) * (Abs(b[0] * p0) + Abs(b[1] * p1) + Abs(b[2] * p2));
    dvec3 ng = glm::cross(p1 - p0, p2 - p0);
    g->n = ng;
    if (!normalIndices.empty() && normalIndices[face][0] != kNoNormal) {
        const auto& ni = normalIndices[face];
        dvec3 ns = b[0] * normals[ni[0]] + b[1] * normals[ni[1]] + b[2] * normals[ni[2]];
        // Interpolated normals shade; keep them on the geometric normal's side.
        if (glm::dot(ns, ng) < 0) ns = -ns;
        if (glm::length(ns) > 0) g->n = ns * (glm::length(ng) / glm::length(ns));
    }
    g->dpdu = p1 - p0;
    g->dpdv = p2 - p0;
    g->dndu = g->dndv = dvec3(0.0);
}

std::size_t TriangleMesh::MemoryBytes() const {
    return sizeof(*this) + vertices.capacity() * sizeof(dvec3) +
           faces.capacity() * sizeof(faces[0]) + normals.capacity() * sizeof(dvec3) +
           normalIndices.capacity() * sizeof(normalIndices[0]) + nodes.capacity() * sizeof(Node);
}

// ------------------------------------------------------------------------------ instance

bool MeshShape::ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const {
    double b1, b2;
    return mesh->Intersect(r, tMax, t, part, &b1, &b2);
}

void MeshShape::ObjectSpans(const Ray& r, SpanList* out) const {
    if (!mesh->Solid()) return;  // a surface has no inside (POV-Ray's mesh without inside_vector)
    constexpr int kMax = 256;
    double t[kMax];
    std::uint32_t face[kMax];
    int n = mesh->AllCrossings(r, t, face, kMax);
    SortCrossings(t, face, n);
    SpansFromCrossings(r, t, face, n, this, [&](const dvec3& p) { return mesh->Inside(p); },
                       [](std::uint32_t) { return true; }, out);
}

void MeshShape::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool, LocalGeometry* g)
    const {
    mesh->Geometry(r, t, part, g);
}

}  // namespace snell::render
