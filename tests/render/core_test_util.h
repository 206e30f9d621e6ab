#pragma once

#include "render/render_scene.h"
#include "render/tracer.h"
#include "scene/scene.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <memory>
#include <random>

/// Helpers for the ray-tracing core's tests: scenes written in C++ (the way the interpreter
/// fills scene::Scene), POV-Ray's look_at camera, random affine maps with fixed seeds.
namespace snell::render::testing {

using glm::dvec3;

/// POV-Ray's camera { location look_at [angle] } with the default right <1.33,0,0>, up y.
inline scene::Camera LookAt(const dvec3& location, const dvec3& at, double angleDegrees = 0,
                            double rightLength = 1.33) {
    scene::Camera c;
    double dirLength = 1.0;
    if (angleDegrees > 0) dirLength = 0.5 * rightLength / std::tan(angleDegrees * M_PI / 360.0);
    dvec3 d = glm::normalize(at - location);
    dvec3 r = glm::normalize(glm::cross(dvec3(0, 1, 0), d));
    dvec3 u = glm::normalize(glm::cross(d, r));
    c.location = location;
    c.direction = d * dirLength;
    c.right = r * rightLength;
    c.up = u;
    return c;
}

inline std::shared_ptr<scene::Texture> SolidTexture(const dvec3& rgb, double filter = 0,
                                                    double transmit = 0) {
    auto t = std::make_shared<scene::Texture>();
    t->pigment.colour.rgb = rgb;
    t->pigment.colour.filter = filter;
    t->pigment.colour.transmit = transmit;
    return t;
}

inline std::shared_ptr<scene::Interior> InteriorWithIor(double ior) {
    auto in = std::make_shared<scene::Interior>();
    in->ior = ior;
    return in;
}

template <typename ShapeT>
scene::Object MakeObject(const ShapeT& shape, std::shared_ptr<const scene::Texture> texture = {}) {
    scene::Object o;
    o.shape = shape;
    o.texture = std::move(texture);
    return o;
}

/// A CSG node of `children` (POV-Ray's union, merge, intersection, difference).
inline scene::Object MakeCsg(scene::CsgOp op, std::vector<scene::Object> children) {
    scene::Csg c;
    c.op = op;
    c.children = std::move(children);
    scene::Object o;
    o.shape = std::move(c);
    return o;
}

/// Builds the core's own scene representation (for tests that query shapes directly).
/// The core tests' options: point-sampled patterns (POV-Ray's behaviour, which these tests
/// were written against); filtering has tests of its own (core_differentials_test).
inline TraceOptions PointSampled() {
    TraceOptions options;
    options.textureFilter = scene::TextureFilter::None;
    return options;
}

inline std::unique_ptr<RenderScene> BuildCore(const scene::Scene& s) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    return BuildRenderScene(s, PointSampled(), diags);
}

inline std::unique_ptr<Tracer> BuildTracer(const scene::Scene& s) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    return Tracer::Build(s, PointSampled(), diags);
}

/// A random rotation (uniform axis and angle), a mildly non-uniform scale and a translation,
/// all times `scale`: the affine maps of the property tests.
inline scene::Transform RandomTransform(std::mt19937_64& rng, double scale,
                                        double anisotropy = 2.0) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    dvec3 axis(u(rng), u(rng), u(rng));
    if (glm::length(axis) < 1e-3) axis = dvec3(0, 1, 0);
    double angle = 180.0 * u(rng);
    std::uniform_real_distribution<double> s(1.0, anisotropy);
    dvec3 scales(s(rng), s(rng), s(rng));
    dvec3 offset(u(rng), u(rng), u(rng));
    return scene::Transform::Translate(offset * scale * 3.0) *
           scene::Transform::RotateAxis(axis, angle) * scene::Transform::Scale(scales * scale);
}

/// A uniformly random unit vector.
inline dvec3 RandomDirection(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    dvec3 d;
    do {
        d = dvec3(n(rng), n(rng), n(rng));
    } while (glm::length(d) < 1e-6);
    return glm::normalize(d);
}

/// Radiance through the image point (u, v) of a tracer, for a one-pixel footprint at W x H.
inline dvec3 TracePixel(const Tracer& t, int x, int y, int width, int height, RayStats& stats) {
    return t.TraceCamera((x + 0.5) / width, (y + 0.5) / height, 1.0 / width, 1.0 / height, stats);
}

}  // namespace snell::render::testing
