#pragma once

#include "render/shape.h"

#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace snell::render {

/// The triangles of a mesh in its own coordinates with a bounding volume hierarchy over them,
/// built once and shared by every instance (`object { MyMesh }` costs one Shape and an affine
/// map, no copy of the triangles).
class TriangleMesh {
  public:
    /// A face's normal index that marks it flat in a mesh that mixes flat and smooth faces.
    static constexpr std::uint32_t kNoNormal = 0xffffffffu;

    /// `normals`/`normalIndices` may be empty (flat triangles); `insideVector` zero: the mesh
    /// is a surface, not a solid.
    TriangleMesh(std::vector<dvec3> vertices, std::vector<std::array<std::uint32_t, 3>> faces,
                 std::vector<dvec3> normals,
                 std::vector<std::array<std::uint32_t, 3>> normalIndices, dvec3 insideVector);

    Bounds3 Bounds() const { return bounds; }
    /// Closest hit with t in (0, tMax): the triangle and its barycentric coordinates.
    bool Intersect(const Ray& r, double tMax, double* t, std::uint32_t* face, double* b1,
                   double* b2) const;
    /// Number of crossings of the whole line with the surface (for spans and Inside()),
    /// each t written to `t` up to `max`.
    int AllCrossings(const Ray& r, double* t, std::uint32_t* face, int max) const;
    /// POV-Ray's inside test: an odd number of crossings along inside_vector from p.
    bool Inside(const dvec3& p) const;
    bool Solid() const { return insideVector != dvec3(0.0); }
    void Geometry(const Ray& r, double t, std::uint32_t face, LocalGeometry* g) const;
    std::size_t MemoryBytes() const;
    std::size_t TriangleCount() const { return faces.size(); }

  private:
    struct Node {
        float lo[3], hi[3];   ///< rounded outwards
        std::uint32_t offset;  ///< first face (leaf) or second child (interior)
        std::uint16_t count;   ///< faces in a leaf; 0 for interior nodes
        std::uint8_t axis;
    };
    /// Watertight ray-triangle test (Woop, Benthin and Wald 2013) with pbrt-v4's conservative
    /// bound on t near 0. Barycentrics of vertices 0, 1, 2 in b.
    bool HitTriangle(const Ray& r, std::uint32_t face, double tMax, double* t, double* b) const;
    std::uint32_t Build(std::vector<std::uint32_t>& order, std::vector<Bounds3>& boxes,
                        std::size_t begin, std::size_t end);
    template <class Visit>
    void Traverse(const Ray& r, double tMax, Visit&& visit) const;

    std::vector<dvec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> faces;
    std::vector<dvec3> normals;
    std::vector<std::array<std::uint32_t, 3>> normalIndices;
    dvec3 insideVector;
    std::vector<Node> nodes;
    Bounds3 bounds;
};

/// One instance of a shared TriangleMesh. A mesh without inside_vector is a surface: no
/// solid in CSG, never inside (as POV-Ray).
class MeshShape final : public Shape {
  public:
    explicit MeshShape(const TriangleMesh* mesh) : mesh(mesh) {}

  protected:
    Bounds3 ObjectBounds() const override { return mesh->Bounds(); }
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override { return mesh->Inside(p); }
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    const TriangleMesh* mesh;
};

}  // namespace snell::render
