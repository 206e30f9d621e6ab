#pragma once

#include "render/shape.h"
#include "render/shapes/mesh.h"

#include <cstdint>
#include <vector>

namespace snell::render {

/// POV-Ray's height field: a grid of heights over the unit square (x, z in [0, 1], grid point
/// (i, j) at x = i / (width - 1), z = j / (depth - 1), y = value / 65536), two triangles per
/// cell split along the diagonal from (i + 1, j) to (i, j + 1) as POV-Ray does. The triangles
/// are a TriangleMesh (watertight test, BVH); the solid is what lies below the surface over the
/// square, without a bottom, and its sides are no surfaces (as POV-Ray's). Hits below the water
/// level are not surfaces; cells wholly below it are left out.
class HeightField final : public Shape {
  public:
    /// `values` row by row from j = 0 (z = 0), width * depth of them (width, depth >= 2).
    HeightField(int width, int depth, const std::vector<std::uint16_t>& values, bool smooth,
                double waterLevel);

    /// The height of the surface over (x, z) inside the square (the triangle's plane).
    double SurfaceHeight(double x, double z) const;
    std::size_t MemoryBytes() const {
        return sizeof(*this) + heights.capacity() * sizeof(double) + mesh.MemoryBytes();
    }

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    double Y(int i, int j) const { return heights[static_cast<std::size_t>(j) * width + i]; }
    bool AboveWater(const Ray& r, double t) const { return r(t).y >= waterLevel; }

    int width, depth;
    std::vector<double> heights;
    double waterLevel;
    TriangleMesh mesh;
};

}  // namespace snell::render
