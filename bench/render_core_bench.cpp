// Benchmarks of the ray-tracing core (Google Benchmark): building the BVH of the depth-6
// sphereflake (597,871 spheres, bench/sphereflake.pov rebuilt in C++), and rays per second on
// a Whitted scene (mirror and glass spheres over a checker plane), on CSG solids and on the
// sphereflake.
// Single-threaded: the render driver spreads TraceCamera over threads.
//   build/release/bench/render_core_bench --benchmark_filter=Build

#include "render/tracer.h"
#include "scene/scene.h"
#include "support/diagnostics.h"
#include "support/source.h"

#include <benchmark/benchmark.h>
#include <glm/geometric.hpp>

#include <cmath>
#include <fstream>
#include <memory>
#include <string>

namespace {

using namespace snell;
using glm::dvec3;

scene::Camera LookAt(dvec3 location, dvec3 at, double angleDegrees) {
    scene::Camera c;
    double rightLength = 1.33;
    double dirLength = 0.5 * rightLength / std::tan(angleDegrees * M_PI / 360.0);
    dvec3 d = glm::normalize(at - location);
    dvec3 r = glm::normalize(glm::cross(dvec3(0, 1, 0), d));
    c.location = location;
    c.direction = d * dirLength;
    c.right = r * rightLength;
    c.up = glm::cross(d, r);
    return c;
}

std::shared_ptr<scene::Texture> Solid(dvec3 rgb, double filter = 0) {
    auto t = std::make_shared<scene::Texture>();
    t->pigment.colour.rgb = rgb;
    t->pigment.colour.filter = filter;
    return t;
}

std::shared_ptr<scene::Texture> CheckerFloor() {
    auto t = std::make_shared<scene::Texture>();
    t->pigment.kind = scene::PigmentKind::Checker;
    t->pigment.checker[0].rgb = dvec3(0.75);
    t->pigment.checker[1].rgb = dvec3(0.35);
    t->pigment.textureFromPigment = scene::Transform::Scale(dvec3(0.5));
    t->finish.diffuse = 0.8;
    return t;
}

template <typename S>
scene::Object Object(const S& shape, std::shared_ptr<const scene::Texture> t = {}) {
    scene::Object o;
    o.shape = shape;
    o.texture = std::move(t);
    return o;
}

/// The macro Flake of bench/sphereflake.pov.
void Flake(dvec3 centre, dvec3 dir, double radius, int level, scene::ObjectList* out) {
    out->push_back(Object(scene::Sphere{centre, radius}));
    if (level == 0) return;
    dvec3 helper = std::abs(dir.y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
    dvec3 side = glm::normalize(glm::cross(dir, helper));
    dvec3 front = glm::cross(side, dir);
    double child = radius / 3, reach = radius + child;
    for (int i = 0; i < 9; ++i) {
        double around = i < 6 ? 60.0 * i : 120.0 * (i - 6) + 30;
        double up = i < 6 ? -10.0 : 50.0;
        around *= M_PI / 180;
        up *= M_PI / 180;
        dvec3 d = std::cos(up) * (std::cos(around) * side + std::sin(around) * front) +
                  std::sin(up) * dir;
        Flake(centre + reach * d, d, child, level - 1, out);
    }
}

scene::Scene Sphereflake(int depth) {
    scene::Scene s;
    s.hasCamera = true;
    s.camera = LookAt({2.6, 2.0, -3.6}, {0, 0.15, 0}, 38);
    s.lights.push_back({{-8, 12, -10}, dvec3(1), false});
    s.lights.push_back({{6, 9, -4}, dvec3(0.4), false});
    s.background.rgb = {0.1, 0.12, 0.16};
    s.objects.push_back(Object(scene::Plane{{0, 1, 0}, -1}, CheckerFloor()));
    scene::Csg u;
    u.op = scene::CsgOp::Union;
    Flake({0, 0, 0}, {0, 1, 0}, 0.5, depth, &u.children);
    auto t = Solid({0.8, 0.75, 0.7});
    t->finish.ambient = dvec3(0.05);
    t->finish.specular = 0.5;
    t->finish.roughness = 0.01;
    t->finish.reflection.min = t->finish.reflection.max = dvec3(0.3);
    scene::Object flake;
    flake.shape = std::move(u);
    flake.texture = t;
    s.objects.push_back(std::move(flake));
    return s;
}

/// Mirror and glass spheres over a checker plane (the Whitted demo of the lecture).
scene::Scene Whitted() {
    scene::Scene s;
    s.hasCamera = true;
    s.camera = LookAt({0, 1.5, -5}, {0, 0.8, 0}, 50);
    s.lights.push_back({{-4, 8, -6}, dvec3(1), false});
    s.background.rgb = {0.2, 0.3, 0.6};
    s.objects.push_back(Object(scene::Plane{{0, 1, 0}, 0}, CheckerFloor()));
    auto mirror = Solid(dvec3(0.1));
    mirror->finish.reflection.min = mirror->finish.reflection.max = dvec3(0.8);
    mirror->finish.phong = 0.9;
    s.objects.push_back(Object(scene::Sphere{{-1.2, 1, 0.5}, 1}, mirror));
    auto glass = Solid(dvec3(1), 0.95);
    glass->finish.ambient = dvec3(0);
    glass->finish.diffuse = 0;
    glass->finish.reflection.max = dvec3(1);
    glass->finish.reflection.fresnel = true;
    glass->finish.specular = 0.8;
    glass->finish.roughness = 0.003;
    scene::Object ball = Object(scene::Sphere{{1.1, 0.8, -0.6}, 0.8}, glass);
    auto interior = std::make_shared<scene::Interior>();
    interior->ior = 1.5;
    ball.interior = interior;
    s.objects.push_back(ball);
    return s;
}

/// A CSG node of two members placed by `parentFromObject`.
scene::Object Csg2(scene::CsgOp op, scene::Object a, scene::Object b,
                   std::shared_ptr<const scene::Texture> t, const scene::Transform& placement) {
    scene::Csg c;
    c.op = op;
    c.children.push_back(std::move(a));
    c.children.push_back(std::move(b));
    scene::Object o;
    o.shape = std::move(c);
    o.texture = std::move(t);
    o.parentFromObject = placement;
    return o;
}

/// examples/csg.pov's solids: a glass merge, a rotated cube with a spherical bite (as a
/// difference and as an intersection with an inverse sphere), a rounded cube, and a tile
/// with a hole of the same height (coincident faces), over a checker plane.
scene::Scene CsgScene() {
    scene::Scene s;
    s.hasCamera = true;
    s.camera = LookAt({0, 4.0, -6.2}, {0, 0.5, 0.4}, 54);
    s.lights.push_back({{-4, 9, -5}, dvec3(1), false});
    s.lights.push_back({{5, 6, -6}, dvec3(0.35), false});
    s.background.rgb = {0.65, 0.75, 0.9};
    s.objects.push_back(Object(scene::Plane{{0, 1, 0}, 0}, CheckerFloor()));
    auto glass = Solid(dvec3(0.9, 0.95, 1), 0.95);
    glass->finish.ambient = dvec3(0);
    glass->finish.diffuse = 0;
    glass->finish.reflection.max = dvec3(1);
    glass->finish.reflection.fresnel = true;
    auto solid = Solid({0.9, 0.55, 0.2});
    solid->finish.phong = 0.5;
    solid->finish.phongSize = 60;
    using scene::Transform;
    scene::Object merge =
        Csg2(scene::CsgOp::Merge, Object(scene::Sphere{{-0.35, 0, 0}, 0.6}),
             Object(scene::Sphere{{0.35, 0, 0}, 0.6}), glass, Transform::Translate({0, 0.6, 1.6}));
    auto interior = std::make_shared<scene::Interior>();
    interior->ior = 1.5;
    merge.interior = interior;
    s.objects.push_back(std::move(merge));
    scene::Object cube = Object(scene::Box{dvec3(-0.5), dvec3(0.5)});
    scene::Object ball = Object(scene::Sphere{{0.35, 0.35, -0.35}, 0.55});
    scene::Object inverseBall = ball;
    inverseBall.inverse = true;
    auto placed = [](double x, double z, double degrees) {
        return Transform::Translate({x, 0.5, z}) * Transform::RotateEuler({0, degrees, 0});
    };
    s.objects.push_back(Csg2(scene::CsgOp::Intersection, cube,
                             Object(scene::Sphere{{0, 0, 0}, 0.68}), solid, placed(2.2, 1.6, 30)));
    s.objects.push_back(Csg2(scene::CsgOp::Difference, cube, ball, solid, placed(-2.2, -0.6, 25)));
    s.objects.push_back(
        Csg2(scene::CsgOp::Intersection, cube, inverseBall, solid, placed(0, -0.6, 25)));
    s.objects.push_back(
        Csg2(scene::CsgOp::Difference, Object(scene::Box{{-0.6, 0, -0.6}, {0.6, 0.3, 0.6}}),
             Object(scene::Box{{-0.3, 0, -0.3}, {0.3, 0.3, 0.3}}), solid,
             Transform::Translate({2.2, 0.001, -0.6}) * Transform::RotateEuler({0, 20, 0})));
    return s;
}

std::unique_ptr<render::Tracer> Build(const scene::Scene& s) {
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    return render::Tracer::Build(s, render::TraceOptions{}, diags);
}

/// Resident memory of the process in bytes (Linux), for the memory counters.
double ResidentBytes() {
    std::ifstream statm("/proc/self/statm");
    double pages = 0, resident = 0;
    statm >> pages >> resident;
    return resident * 4096.0;
}

void BM_SphereflakeBuild(benchmark::State& state) {
    const int depth = static_cast<int>(state.range(0));
    scene::Scene s = Sphereflake(depth);
    double rssScene = ResidentBytes();
    std::size_t coreBytes = 0, nodes = 0;
    for (auto _ : state) {
        auto tracer = Build(s);
        coreBytes = tracer->MemoryBytes();
        nodes = tracer->Features().bvhNodes;
        state.counters["rss_with_tracer_MB"] = ResidentBytes() / 1e6;
        benchmark::DoNotOptimize(tracer.get());
    }
    state.counters["spheres"] = static_cast<double>(s.CountObjects() - 2);
    state.counters["core_MB"] = coreBytes / 1e6;
    state.counters["bvh_nodes"] = static_cast<double>(nodes);
    state.counters["rss_scene_MB"] = rssScene / 1e6;
}
BENCHMARK(BM_SphereflakeBuild)->Arg(4)->Arg(6)->Unit(benchmark::kMillisecond)->Iterations(3);

/// Traces a width x height image point by point on one thread; reports rays per second
/// (camera, shadow, reflected, refracted and transmitted rays together).
void TraceImage(benchmark::State& state, const render::Tracer& tracer, int width, int height) {
    render::RayStats total;
    for (auto _ : state) {
        render::RayStats stats;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                glm::dvec3 c = tracer.TraceCamera((x + 0.5) / width, (y + 0.5) / height,
                                                  1.0 / width, 1.0 / height, stats);
                benchmark::DoNotOptimize(c);
            }
        total.Merge(stats);
    }
    double rays = static_cast<double>(total.cameraRays + total.shadowRays + total.reflectedRays +
                                      total.refractedRays + total.transmittedRays);
    state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
    state.counters["camera_rays_per_s"] =
        benchmark::Counter(static_cast<double>(total.cameraRays), benchmark::Counter::kIsRate);
    state.counters["nan"] = static_cast<double>(total.nanSamples);
}

void BM_WhittedRays(benchmark::State& state) {
    auto tracer = Build(Whitted());
    TraceImage(state, *tracer, 320, 240);
}
BENCHMARK(BM_WhittedRays)->Unit(benchmark::kMillisecond);

void BM_CsgRays(benchmark::State& state) {
    auto tracer = Build(CsgScene());
    TraceImage(state, *tracer, 320, 240);
}
BENCHMARK(BM_CsgRays)->Unit(benchmark::kMillisecond);

void BM_SphereflakeRays(benchmark::State& state) {
    auto tracer = Build(Sphereflake(static_cast<int>(state.range(0))));
    TraceImage(state, *tracer, 320, 240);
}
BENCHMARK(BM_SphereflakeRays)->Arg(4)->Arg(6)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
