#pragma once

#include "function/program.h"

#include "render/shape.h"
#include "scene/scene.h"

#include <memory>

namespace snell::render {

/// POV-Ray's isosurface: the solid g(p) = f(p) - threshold < 0 inside a box or sphere
/// container (whose surface shows where it cuts the solid, unless `open`).
///
/// Certified method (snell's default): along the ray, g over a segment [a, b] is enclosed by
/// evaluating the function in interval arithmetic on the box the segment sweeps. A segment
/// whose enclosure excludes 0 holds no surface and is skipped; otherwise it is halved, front
/// half first, down to `accuracy`; the first segment with a sign change of g at its ends is
/// refined (Illinois regula falsi) to a few ULPs. Every crossing of the surface by a stretch
/// of the ray longer than `accuracy` is found, whatever the function's gradient: no
/// max_gradient is needed. Functions without an interval extension get the whole line as
/// their enclosure, which reduces the method to sampling at `accuracy`.
///
/// Pov method (`--isosurface-method pov`): POV-Ray's bisection with the user's Lipschitz bound
/// max_gradient: a segment is skipped when |g(a)| + |g(b)| > max_gradient * length, which is
/// only right when the bound holds (too small a max_gradient leaves holes).
/// The interval [t0, t1] of the line of `r` inside the box [lo, hi] (slab test, the far end
/// padded by rounding); false if the line misses it.
bool ClipLineToBox(const Ray& r, const dvec3& lo, const dvec3& hi, double* t0, double* t1);

/// The isosurface of a superellipsoid { <e, n> }: minus functions.inc's f_superellipsoid
/// (internal 68) in a box just larger than [-1, 1]^3.
scene::Isosurface SuperellipsoidSurface(const scene::Superellipsoid& s);

class Isosurface final : public Shape {
  public:
    Isosurface(const scene::Isosurface& s, scene::IsosurfaceMethod method);

    /// The crossings of the line with the surface within the container, sorted (t of `r`);
    /// at most `max`; the first ones from `from` on.
    int Crossings(const Ray& r, double from, double to, double* t, int max) const;

  protected:
    Bounds3 ObjectBounds() const override;
    bool ObjectIntersect(const Ray& r, double tMax, double* t, std::uint32_t* part) const override;
    void ObjectSpans(const Ray& r, SpanList* out) const override;
    bool ObjectInside(const dvec3& p) const override;
    void ObjectGeometry(const Ray& r, double t, std::uint32_t part, bool derivatives,
                        LocalGeometry* g) const override;

  private:
    double G(const dvec3& p) const { return fn->Eval3(p.x, p.y, p.z) - threshold; }
    /// The container's interval of the line (false: it misses).
    bool Clip(const Ray& r, double* t0, double* t1) const;
    bool InContainer(const dvec3& p) const;
    double Refine(const Ray& r, double a, double b, double ga, double gb) const;
    /// A stretch [a, b] of the ray with g at its ends.
    struct Segment {
        double a, b, ga, gb;
    };
    /// Whether the segment may hold a crossing: the interval enclosure of g contains 0
    /// (certified) or POV-Ray's max_gradient test fails to exclude one (pov).
    bool MayCross(const Ray& r, const Segment& s, double dl) const;

    std::shared_ptr<const fn::Program> fn;
    double threshold, accuracy, maxGradient;
    bool sphere, open;
    dvec3 lo, hi, center;
    double radius;
    scene::IsosurfaceMethod method;
};

}  // namespace snell::render
