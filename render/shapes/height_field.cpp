#include "render/shapes/height_field.h"

#include "render/shapes/prism.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace snell::render {

namespace {

/// Parts of span boundaries that are not triangles: the sides of the square's prism and the
/// two ends of the line.
constexpr std::uint32_t kSide = 0xfffffffeu;

std::vector<double> Heights(const std::vector<std::uint16_t>& values) {
    std::vector<double> h(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) h[k] = values[k] / 65536.0;
    return h;
}

/// The grid as triangles: vertex (i, j) at index j * width + i, the faces wound so that their
/// normals point up, cells wholly below the water level left out; with `smooth`, one normal per
/// vertex from the central differences of the heights (one-sided at the border).
TriangleMesh GridMesh(int width, int depth, const std::vector<double>& h, bool smooth,
                      double waterLevel) {
    auto at = [&](int i, int j) { return h[static_cast<std::size_t>(j) * width + i]; };
    auto xOf = [&](int i) { return static_cast<double>(i) / (width - 1); };
    auto zOf = [&](int j) { return static_cast<double>(j) / (depth - 1); };
    std::vector<dvec3> vertices;
    vertices.reserve(h.size());
    for (int j = 0; j < depth; ++j)
        for (int i = 0; i < width; ++i) vertices.emplace_back(xOf(i), at(i, j), zOf(j));
    std::vector<std::array<std::uint32_t, 3>> faces, normalIndices;
    auto index = [&](int i, int j) { return static_cast<std::uint32_t>(j * width + i); };
    for (int j = 0; j + 1 < depth; ++j) {
        for (int i = 0; i + 1 < width; ++i) {
            double top = std::max({at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)});
            if (top < waterLevel) continue;
            faces.push_back({index(i, j), index(i, j + 1), index(i + 1, j)});
            faces.push_back({index(i + 1, j), index(i, j + 1), index(i + 1, j + 1)});
        }
    }
    std::vector<dvec3> normals;
    if (smooth) {
        normals.reserve(h.size());
        for (int j = 0; j < depth; ++j) {
            for (int i = 0; i < width; ++i) {
                int i0 = std::max(i - 1, 0), i1 = std::min(i + 1, width - 1);
                int j0 = std::max(j - 1, 0), j1 = std::min(j + 1, depth - 1);
                double gx = (at(i1, j) - at(i0, j)) / (xOf(i1) - xOf(i0));
                double gz = (at(i, j1) - at(i, j0)) / (zOf(j1) - zOf(j0));
                normals.emplace_back(-gx, 1.0, -gz);
            }
        }
        normalIndices = faces;
    }
    return TriangleMesh(std::move(vertices), std::move(faces), std::move(normals),
                        std::move(normalIndices), dvec3(0.0));
}

}  // namespace

HeightField::HeightField(int width, int depth, const std::vector<std::uint16_t>& values,
                         bool smooth, double waterLevel)
    : width(width),
      depth(depth),
      heights(Heights(values)),
      waterLevel(waterLevel),
      mesh(GridMesh(width, depth, heights, smooth, waterLevel)) {}

double HeightField::SurfaceHeight(double x, double z) const {
    double fx = std::clamp(x, 0.0, 1.0) * (width - 1), fz = std::clamp(z, 0.0, 1.0) * (depth - 1);
    int i = std::min(static_cast<int>(fx), width - 2), j = std::min(static_cast<int>(fz), depth - 2);
    double u = fx - i, v = fz - j;
    double h00 = Y(i, j), h10 = Y(i + 1, j), h01 = Y(i, j + 1), h11 = Y(i + 1, j + 1);
    if (u + v <= 1) return h00 + (h10 - h00) * u + (h01 - h00) * v;
    return h11 + (h01 - h11) * (1 - u) + (h10 - h11) * (1 - v);
}

Bounds3 HeightField::ObjectBounds() const {
    // POV-Ray's box: the square from the water level to the highest point (the solid below
    // it is cut there, in CSG as in POV-Ray).
    double top = *std::max_element(heights.begin(), heights.end());
    return Bounds3(dvec3(0, std::min(waterLevel, top), 0), dvec3(1, top, 1)).Padded(Gamma(2));
}

bool HeightField::ObjectIntersect(const Ray& r, double tMax, double* t,
                                  std::uint32_t* part) const {
    double b1, b2;
    if (!mesh.Intersect(r, tMax, t, part, &b1, &b2)) return false;
    if (waterLevel <= 0 || AboveWater(r, *t)) return true;
    // The nearest hit is under water (a cell that crosses the water level): the first one
    // above it along the ray, if any.
    constexpr int kMax = 256;
    double ts[kMax];
    std::uint32_t faces[kMax];
    int n = mesh.AllCrossings(r, ts, faces, kMax);
    bool found = false;
    for (int k = 0; k < n; ++k) {
        if (!(ts[k] > 0) || ts[k] >= tMax || !AboveWater(r, ts[k])) continue;
        if (found && ts[k] >= *t) continue;
        *t = ts[k];
        *part = faces[k];
        found = true;
    }
    return found;
}

void HeightField::ObjectSpans(const Ray& r, SpanList* out) const {
    constexpr int kMax = 256;
    double t[kMax + 4];
    std::uint32_t part[kMax + 4];
    int n = mesh.AllCrossings(r, t, part, kMax);
    // Where the line enters and leaves the square's prism (its sides are no surfaces).
    double lo = -kInfinity, hi = kInfinity;
    for (int axis : {0, 2}) {
        if (r.d[axis] == 0) {
            if (r.o[axis] < 0 || r.o[axis] > 1) return;
            continue;
        }
        double a = (0 - r.o[axis]) / r.d[axis], b = (1 - r.o[axis]) / r.d[axis];
        if (a > b) std::swap(a, b);
        lo = std::max(lo, a);
        hi = std::min(hi, b);
    }
    if (!(lo <= hi)) return;
    for (double end : {lo, hi, -kInfinity, kInfinity}) {
        t[n] = end;
        part[n++] = kSide;
    }
    SortCrossings(t, part, n);
    auto surface = [&](int k) { return part[k] != kSide && AboveWater(r, t[k]); };
    for (int k = 0; k + 1 < n; ++k) {
        double a = t[k], b = t[k + 1];
        if (!(b > a)) continue;
        double probe = std::isinf(a) ? (std::isinf(b) ? 0.0 : b - std::max(1.0, std::abs(b)))
                       : std::isinf(b) ? a + std::max(1.0, std::abs(a))
                                       : 0.5 * (a + b);
        if (!ObjectInside(r(probe))) continue;
        Boundary in{a, this, part[k], false, surface(k)};
        Boundary o{b, this, part[k + 1], false, surface(k + 1)};
        AppendSpan(out, in, o);
    }
}

bool HeightField::ObjectInside(const dvec3& p) const {
    if (!(p.x >= 0 && p.x <= 1 && p.z >= 0 && p.z <= 1)) return false;
    return p.y < SurfaceHeight(p.x, p.z);
}

void HeightField::ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool,
                                 LocalGeometry* g) const {
    mesh.Geometry(r, t, part, g);
}

}  // namespace snell::render
