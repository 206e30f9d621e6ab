// Ray differentials along whole specular paths, each checked against finite differences of
// actually traced neighbouring rays: two refractions through the magnifier lens (a CSG
// intersection of two spheres), reflection and refraction off transformed shapes (non-uniform
// scale, rotation, shear: normals and their derivatives by the inverse transpose), concave
// faces of CSG differences (the inner child's surface, flipped), reflection off every
// primitive (curved ones through their dN/dx, flat faces with dN/dx exactly zero), and the
// guards at silhouettes, grazing incidence and the critical angle.
//
// Error bound, for every test here: relative error < 1e-3 (kBound) between a propagated
// differential and the difference of the neighbour's traced quantity and the main ray's, with
// neighbours kStep = 1e-6 away in the image plane. The differentials are first order, so that
// difference deviates from the linear term by O(kStep) times the path's curvature terms: the
// largest errors observed are 4e-6 (cylinder) to 7e-4 (two refractions through the sheared
// ellipsoid), 7e-5 through the magnifier, 3e-10 on flat faces (rounding). Each check is run
// again with 10 times the step and must show the error growing with it (truncation, not a
// wrong derivative, which would give an error of order 1 that does not shrink). The tests
// print the largest errors they saw.

#include "tests/render/core_test_util.h"

#include "render/differentials.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace snell::render {
namespace {

using testing::BuildCore;
using testing::MakeCsg;
using testing::MakeObject;

constexpr double kBound = 1e-3;
/// The neighbours' offset in the image plane, and ten times it for the first-order check.
constexpr double kStep = 1e-6;
constexpr double kCoarseStep = 1e-5;

/// What a path does at a hit: mirror reflection (also the integrator's total internal
/// reflection), refraction, or straight on through an ior-1 interface.
enum class Event { Reflect, Refract, Continue };

dvec3 Mirror(const dvec3& d, const dvec3& n) { return d - 2.0 * glm::dot(d, n) * n; }

double RelativeError(const dvec3& got, const dvec3& want) {
    double len = glm::length(want);
    return len > 0 ? glm::length(got - want) / len : glm::length(got);
}

/// One traced specular path: the ray before each hit and the hit it made.
struct Path {
    std::vector<RayDifferential> rays;
    std::vector<SurfaceInteraction> hits;
    std::vector<std::uint32_t> parts;
    bool complete = false;
};

/// Traces `ray` through the scene, turning at each hit by the next event (refraction with
/// `ior` inside the solid, 1 outside) and transferring, reflecting and refracting its
/// differentials the way the integrator does; stops at the hit after the last event.
Path TracePath(const RenderScene& scene, RayDifferential ray, const std::vector<Event>& events,
               double ior) {
    Path path;
    for (std::size_t i = 0; i <= events.size(); ++i) {
        Hit hit;
        RayStats stats;
        if (!scene.aggregate.Intersect(ray, &hit, false, stats)) {
            // The last ray may leave the scene; its differentials are still checked.
            if (i == events.size()) {
                path.rays.push_back(ray);
                path.complete = true;
            }
            return path;
        }
        SurfaceInteraction si = hit.shape->Interact(ray, hit, true);
        if (ray.hasDifferentials && !TransferDifferentials(ray, &si)) return path;
        path.rays.push_back(ray);
        path.hits.push_back(si);
        path.parts.push_back(hit.part);
        if (i == events.size()) break;
        bool entering = glm::dot(ray.d, si.n) < 0;
        dvec3 n = entering ? si.n : -si.n;
        RayDifferential next;
        if (events[i] == Event::Reflect) {
            dvec3 dir = glm::normalize(Mirror(ray.d, n));
            next = RayDifferential(OffsetRayOrigin(si.p, si.pErr, si.n, dir), dir);
            if (ray.hasDifferentials) ReflectDifferentials(ray, si, n, &next);
        } else if (events[i] == Event::Continue) {
            next = RayDifferential(OffsetRayOrigin(si.p, si.pErr, si.n, ray.d), ray.d);
            if (ray.hasDifferentials) ContinueDifferentials(ray, si, &next);
        } else {
            double eta = entering ? 1.0 / ior : ior;
            double cosI = -glm::dot(ray.d, n);
            double k = 1.0 + eta * eta * (cosI * cosI - 1.0);
            if (k < 0) return path;  // total internal reflection: not this path
            dvec3 dir = glm::normalize(eta * ray.d + (eta * cosI - std::sqrt(k)) * n);
            next = RayDifferential(OffsetRayOrigin(si.p, si.pErr, si.n, dir), dir);
            if (ray.hasDifferentials) RefractDifferentials(ray, si, n, eta, &next);
        }
        if (ray.hasDifferentials && !next.hasDifferentials) return path;
        ray = next;
    }
    path.complete = true;
    return path;
}

bool SameSurfaces(const Path& a, const Path& b) {
    if (!a.complete || !b.complete || a.hits.size() != b.hits.size() ||
        a.rays.size() != b.rays.size())
        return false;
    for (std::size_t i = 0; i < a.hits.size(); ++i)
        if (a.hits[i].shape != b.hits[i].shape || a.parts[i] != b.parts[i]) return false;
    return true;
}

/// Largest relative errors seen over all checked paths.
struct Errors {
    double position = 0.0;
    double direction = 0.0;
    int checked = 0;
};

/// The camera of these tests: rays from `origin` towards `at` with image-plane offsets (u, v)
/// along two unit vectors orthogonal to the view direction.
struct Eye {
    dvec3 origin, forward, right, up;
    Eye(const dvec3& o, const dvec3& at) : origin(o) {
        forward = glm::normalize(at - o);
        dvec3 helper = std::abs(forward.y) < 0.9 ? dvec3(0, 1, 0) : dvec3(1, 0, 0);
        right = glm::normalize(glm::cross(helper, forward));
        up = glm::cross(forward, right);
    }
    dvec3 Dir(double u, double v) const { return glm::normalize(forward + u * right + v * up); }
};

/// For every (u, v) of an n x n grid over [-extent, extent]^2 whose main ray and both
/// neighbours follow the same surfaces through `events`, compares each hit's transferred
/// dP/dx, dP/dy and each spawned ray's dO and dD with the neighbours' traced values.
/// Neighbours are `step` away; with `expect`, every comparison is asserted against kBound.
Errors PathErrors(const RenderScene& scene, const Eye& eye, double extent, int n,
                  const std::vector<Event>& events, double ior, double step, bool expect) {
    Errors e;
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            double u = extent * (2.0 * i / (n - 1) - 1.0), v = extent * (2.0 * j / (n - 1) - 1.0);
            RayDifferential ray(eye.origin, eye.Dir(u, v));
            ray.hasDifferentials = true;
            ray.rxOrigin = ray.ryOrigin = eye.origin;
            ray.rxDirection = eye.Dir(u + step, v);
            ray.ryDirection = eye.Dir(u, v + step);
            Path main = TracePath(scene, ray, events, ior);
            Path px = TracePath(scene, RayDifferential(eye.origin, ray.rxDirection), events, ior);
            Path py = TracePath(scene, RayDifferential(eye.origin, ray.ryDirection), events, ior);
            // Neighbours across an edge (lens rim, box edge, silhouette) see other surfaces.
            if (!SameSurfaces(main, px) || !SameSurfaces(main, py)) continue;
            for (std::size_t k = 0; k < main.rays.size(); ++k) {
                if (k < main.hits.size()) {
                    const SurfaceInteraction& si = main.hits[k];
                    double ex = RelativeError(si.dpdx, px.hits[k].p - si.p);
                    double ey = RelativeError(si.dpdy, py.hits[k].p - si.p);
                    e.position = std::max({e.position, ex, ey});
                    if (expect) {
                        EXPECT_LT(ex, kBound) << "hit " << k << " at u " << u << " v " << v;
                        EXPECT_LT(ey, kBound) << "hit " << k << " at u " << u << " v " << v;
                    }
                }
                if (k == 0) continue;  // the camera ray's differentials are given
                const RayDifferential& r = main.rays[k];
                double dx = RelativeError(r.rxDirection - r.d, px.rays[k].d - r.d);
                double dy = RelativeError(r.ryDirection - r.d, py.rays[k].d - r.d);
                double ox = RelativeError(r.rxOrigin - r.o, px.rays[k].o - r.o);
                e.direction = std::max({e.direction, dx, dy});
                e.position = std::max(e.position, ox);
                if (expect) {
                    EXPECT_LT(dx, kBound) << "ray " << k << " at u " << u << " v " << v;
                    EXPECT_LT(dy, kBound) << "ray " << k << " at u " << u << " v " << v;
                    EXPECT_LT(ox, kBound) << "ray " << k << " at u " << u << " v " << v;
                }
            }
            ++e.checked;
        }
    }
    return e;
}

/// PathErrors at kStep, asserted against kBound, and at kCoarseStep: the errors must shrink
/// with the step as the truncation of a first-order method does (a wrong dN/dx or transfer
/// gives an error that stays put). Prints the largest errors; returns those at kStep.
Errors CheckPaths(const char* what, const RenderScene& scene, const Eye& eye, double extent, int n,
                  const std::vector<Event>& events, double ior = 1.5) {
    Errors fine = PathErrors(scene, eye, extent, n, events, ior, kStep, true);
    Errors coarse = PathErrors(scene, eye, extent, n, events, ior, kCoarseStep, false);
    std::printf(
        "  %s: %d paths, max relative error at step %.0e: positions %.2e, directions "
        "%.2e (at %.0e: %.2e, %.2e)\n",
        what, fine.checked, kStep, fine.position, fine.direction, kCoarseStep, coarse.position,
        coarse.direction);
    // Below 1e-8 the differences are rounding, which grows as the step shrinks.
    if (coarse.position > 1e-8) {
        EXPECT_LT(fine.position, 0.2 * coarse.position) << what;
    }
    if (coarse.direction > 1e-8) {
        EXPECT_LT(fine.direction, 0.2 * coarse.direction) << what;
    }
    return fine;
}

std::unique_ptr<RenderScene> Core(std::vector<scene::Object> objects) {
    scene::Scene s;
    s.objects = std::move(objects);
    return BuildCore(s);
}

/// The magnifier: a biconvex lens of two spheres (radius 2, centres 3.4 apart: 0.6
/// thick, focal length 2) centred 1.5 above the floor y = 0.
scene::Object Magnifier() {
    return MakeCsg(scene::CsgOp::Intersection, {MakeObject(scene::Sphere{{0, 3.2, 0}, 2.0}),
                                                MakeObject(scene::Sphere{{0, -0.2, 0}, 2.0})});
}

scene::Object Floor() { return MakeObject(scene::Plane{{0, 1, 0}, 0.0}); }

TEST(CoreDifferentialPaths, TwoRefractionsThroughTheMagnifierLens) {
    auto core = Core({Magnifier(), Floor()});
    ASSERT_TRUE(core);
    Eye eye({0.05, 5.0, 0.1}, {0, 0, 0});
    Errors e = CheckPaths("magnifier, floor after two refractions", *core, eye, 0.15, 7,
                          {Event::Refract, Event::Refract});
    EXPECT_GE(e.checked, 40);
    // The same lens tilted and seen from the side: oblique incidence on both faces.
    scene::Object tilted = Magnifier();
    tilted.parentFromObject = scene::Transform::Translate({0, 1.5, 0}) *
                              scene::Transform::RotateEuler({25, 0, 15}) *
                              scene::Transform::Translate({0, -1.5, 0});
    auto core2 = Core({tilted, Floor()});
    Errors e2 = CheckPaths("tilted magnifier", *core2, Eye({1.0, 4.5, -1.2}, {0, 1.2, 0}), 0.12, 7,
                           {Event::Refract, Event::Refract});
    EXPECT_GE(e2.checked, 20);
}

TEST(CoreDifferentialPaths, InternalReflectionAndStraightTransmission) {
    // Into a glass ball, off its inside wall (the ray the integrator spawns on total internal
    // reflection, with the normal facing inwards), out again, then the floor.
    auto ball = Core({MakeObject(scene::Sphere{{0, 1.2, 0}, 1.0}), Floor()});
    Errors inside = CheckPaths("glass ball, refraction, internal reflection, refraction", *ball,
                               Eye({0.6, 5.0, -3.0}, {0.2, 1.2, 0}), 0.06, 7,
                               {Event::Refract, Event::Reflect, Event::Refract});
    EXPECT_GE(inside.checked, 30);
    // Through an ior-1 ball (no bending: the transmitted differentials only move their origin),
    // then the floor.
    Errors straight =
        CheckPaths("ior-1 ball, straight through", *ball, Eye({0.3, 5.0, -1.0}, {0, 1.2, 0}), 0.08,
                   7, {Event::Continue, Event::Continue});
    EXPECT_GE(straight.checked, 40);
}

TEST(CoreDifferentialPaths, TheMagnifierShrinksTheFootprintOnTheFloor) {
    // What the lens is for: under it the floor footprint is smaller than beside it.
    auto core = Core({Magnifier(), Floor()});
    Eye eye({0.0, 5.0, 0.0}, {0, 0, 0});
    auto footprint = [&](double u, int refractions) {
        RayDifferential ray(eye.origin, eye.Dir(u, 0.0));
        ray.hasDifferentials = true;
        ray.rxOrigin = ray.ryOrigin = eye.origin;
        ray.rxDirection = eye.Dir(u + 1e-3, 0.0);
        ray.ryDirection = eye.Dir(u, 1e-3);
        Path p = TracePath(*core, ray, std::vector<Event>(refractions, Event::Refract), 1.5);
        EXPECT_TRUE(p.complete);
        return p.complete ? glm::length(p.hits.back().dpdx) : 0.0;
    };
    double under = footprint(0.0, 2), beside = footprint(0.5, 0);
    // About half (0.51) for this thick lens seen from 5 above the floor.
    EXPECT_LT(under, 0.6 * beside) << under << " " << beside;
}

/// A sheared, rotated, non-uniformly scaled map (normals need the inverse transpose).
scene::Transform Skewed() {
    glm::dmat4 shear(1.0);
    shear[1][0] = 0.45;  // x += 0.45 y
    shear[2][1] = -0.3;  // y -= 0.3 z
    return scene::Transform::Translate({0.2, 0.1, -0.3}) *
           scene::Transform::RotateEuler({20, -35, 10}) * scene::Transform(shear) *
           scene::Transform::Scale({1.4, 0.6, 0.9});
}

TEST(CoreDifferentialPaths, ThroughTransformedShapes) {
    Eye eye({0.4, 1.5, -6.0}, {0.2, 0.1, -0.3});
    scene::Object sphere = MakeObject(scene::Sphere{{0.1, 0, 0}, 1.0});
    sphere.parentFromObject = Skewed();
    auto core = Core({sphere});
    ASSERT_EQ(core->spheres.size(), 1u);
    ASSERT_TRUE(core->spheres[0].worldFromObject);  // not folded into the parameters
    Errors reflect =
        CheckPaths("sheared sphere, reflection", *core, eye, 0.12, 7, {Event::Reflect});
    EXPECT_GE(reflect.checked, 30);
    // Two refractions through the sheared ellipsoid, then the hit on a wall behind it.
    scene::Object wall = MakeObject(scene::Plane{{0, 0, -1}, -4.0});
    auto glass = Core({sphere, wall});
    Errors refract = CheckPaths("sheared sphere, two refractions", *glass, eye, 0.08, 7,
                                {Event::Refract, Event::Refract});
    EXPECT_GE(refract.checked, 20);

    scene::Object cylinder = MakeObject(scene::Cylinder{{0, -1, 0}, {0, 1, 0.2}, 0.7});
    cylinder.parentFromObject =
        scene::Transform::RotateEuler({10, 30, 50}) * scene::Transform::Scale({2.0, 0.8, 0.5});
    auto cyl = Core({cylinder});
    Errors c = CheckPaths("scaled, rotated cylinder, reflection", *cyl,
                          Eye({0.3, 0.5, -6.0}, {0, 0, 0}), 0.1, 9, {Event::Reflect});
    EXPECT_GE(c.checked, 30);
}

TEST(CoreDifferentialPaths, ThroughCsgFacesAndFlippedInnerSurfaces) {
    // A bowl: a box minus a sphere reaching above its top face. Rays looking into it hit the
    // sphere from inside (the difference's face is the sphere's surface with its normal
    // flipped: a concave mirror, whose dN/dx must flip too).
    scene::Object bowl =
        MakeCsg(scene::CsgOp::Difference, {MakeObject(scene::Box{{-2, -2, -2}, {2, 1, 2}}),
                                           MakeObject(scene::Sphere{{0, 1.2, 0}, 1.5})});
    auto core = Core({bowl});
    Eye eye({0.3, 4.0, -0.8}, {0, 0, 0});
    Errors e = CheckPaths("concave sphere of a difference, reflection", *core, eye, 0.15, 7,
                          {Event::Reflect});
    EXPECT_GE(e.checked, 30);
    // A groove: a transformed box minus a scaled cylinder, seen into the groove.
    scene::Object groove = MakeCsg(scene::CsgOp::Difference,
                                   {MakeObject(scene::Box{{-2, -1, -2}, {2, 1, 2}}),
                                    MakeObject(scene::Cylinder{{0, 1, -3}, {0, 1, 3}, 0.8})});
    groove.parentFromObject =
        scene::Transform::RotateEuler({0, 20, 5}) * scene::Transform::Scale({1.0, 1.5, 1.0});
    auto g = Core({groove});
    Errors eg = CheckPaths("concave cylinder of a transformed difference, reflection", *g,
                           Eye({0.4, 4.0, -0.5}, {0, 1, 0}), 0.1, 7, {Event::Reflect});
    EXPECT_GE(eg.checked, 40);

    // An intersection seen through an inverse child: hits on an inverted sphere's surface.
    scene::Object hollow = MakeObject(scene::Sphere{{0, 0, 0}, 1.0});
    hollow.inverse = true;
    scene::Object shell =
        MakeCsg(scene::CsgOp::Intersection, {MakeObject(scene::Sphere{{0, 0, 0}, 1.2}), hollow});
    shell.parentFromObject = scene::Transform::Scale({1.0, 0.8, 1.3});
    // The eye sits in the hollow, so it sees the inverse sphere's surface all around it:
    // concave towards the eye, with the child's normal and dN/dx flipped twice (inverse).
    auto sh = Core({shell});
    Errors es = CheckPaths("inverse sphere inside an intersection, reflection", *sh,
                           Eye({0.1, 0.05, -0.2}, {0, 0, 1}), 0.3, 7, {Event::Reflect});
    EXPECT_GE(es.checked, 40);
    // The cavity is closed: two reflections off its concave wall, then the third hit.
    Errors twice =
        CheckPaths("inverse sphere, two reflections", *sh, Eye({0.1, 0.05, -0.2}, {0, 0, 1}), 0.3,
                   7, {Event::Reflect, Event::Reflect});
    EXPECT_GE(twice.checked, 40);
}

/// Reflection off one primitive from an eye at `from` looking at `at`.
Errors ReflectOff(const char* what, scene::Object object, const dvec3& from, const dvec3& at,
                  double extent) {
    auto core = Core({std::move(object)});
    EXPECT_TRUE(core);
    return CheckPaths(what, *core, Eye(from, at), extent, 9, {Event::Reflect});
}

TEST(CoreDifferentialPaths, ReflectionOffEveryCurvedPrimitive) {
    Errors sphere = ReflectOff("sphere", MakeObject(scene::Sphere{{0, 0, 0}, 1.0}), {0.3, 0.8, -4},
                               {0, 0, 0}, 0.2);
    EXPECT_GE(sphere.checked, 40);
    Errors cylinder =
        ReflectOff("cylinder", MakeObject(scene::Cylinder{{0, -1, 0}, {0.3, 1, 0}, 0.8}),
                   {0.5, 0.6, -4}, {0, 0, 0}, 0.12);
    EXPECT_GE(cylinder.checked, 40);
    // Sides of a cone that narrows and of one that widens (both signs of the slope in dN/dv).
    for (double capRadius : {0.2, 1.6}) {
        Errors cone = ReflectOff(capRadius < 1 ? "cone, narrowing" : "cone, widening",
                                 MakeObject(scene::Cone{{0, -1, 0}, 1.0, {0, 1, 0.2}, capRadius}),
                                 {0.4, 0.9, -4}, {0, 0, 0}, 0.1);
        EXPECT_GE(cone.checked, 40);
    }
    // A torus seen obliquely: the outer (elliptic) and the inner (hyperbolic) parts.
    scene::Object torus = MakeObject(scene::Torus{1.0, 0.4, false});
    torus.parentFromObject = scene::Transform::RotateEuler({-30, 0, 0});
    Errors outer = ReflectOff("torus, outer part", torus, {0.2, 1.0, -5}, {1.0, 0, 0}, 0.05);
    EXPECT_GE(outer.checked, 40);
    Errors inner = ReflectOff("torus, inner part", torus, {0.2, 1.5, -5}, {-0.55, 0, 0}, 0.03);
    EXPECT_GE(inner.checked, 30);
}

TEST(CoreDifferentialPaths, FlatFacesHaveZeroNormalDerivatives) {
    struct Case {
        const char* name;
        scene::Object object;
        dvec3 from, at;
    };
    scene::Object box = MakeObject(scene::Box{{-1, -1, -1}, {1, 1, 1}});
    box.parentFromObject = Skewed();
    std::vector<Case> cases = {
        {"plane", MakeObject(scene::Plane{{0.2, 1, 0.1}, -0.5}), {0.3, 2, -4}, {0, -0.5, 0}},
        {"box", box, {0.5, 2.5, -5}, {0.2, 0.1, -0.3}},
        {"disc",
         MakeObject(scene::Disc{{0, 0, 0}, {0.3, 1, -0.4}, 2.0, 0.5}),
         {0.2, 3, -3},
         {0.9, 0, 0}},
    };
    for (Case& c : cases) {
        auto core = Core({c.object});
        ASSERT_TRUE(core) << c.name;
        Eye eye(c.from, c.at);
        // The derivatives of the normal are exactly zero on flat faces.
        for (double u : {-0.05, 0.0, 0.04}) {
            RayDifferential ray(eye.origin, eye.Dir(u, 0.02));
            Hit hit;
            RayStats stats;
            ASSERT_TRUE(core->aggregate.Intersect(ray, &hit, false, stats)) << c.name;
            SurfaceInteraction si = hit.shape->Interact(ray, hit, true);
            EXPECT_TRUE(si.hasDerivatives);
            EXPECT_EQ(si.dndu, dvec3(0.0)) << c.name;
            EXPECT_EQ(si.dndv, dvec3(0.0)) << c.name;
            EXPECT_GT(glm::length(glm::cross(si.dpdu, si.dpdv)), 0.0) << c.name;
        }
        Errors e = CheckPaths(c.name, *core, eye, 0.05, 7, {Event::Reflect});
        EXPECT_GE(e.checked, 20) << c.name;
        // A mirror keeps the direction spread: |dD| out equals |dD| in for a flat face.
        RayDifferential ray(eye.origin, eye.Dir(0.01, 0.01));
        ray.hasDifferentials = true;
        ray.rxOrigin = ray.ryOrigin = eye.origin;
        ray.rxDirection = eye.Dir(0.01 + kStep, 0.01);
        ray.ryDirection = eye.Dir(0.01, 0.01 + kStep);
        Path p = TracePath(*core, ray, {Event::Reflect}, 1.5);
        ASSERT_GE(p.rays.size(), 1u) << c.name;
        Path one = TracePath(*core, ray, {}, 1.5);
        ASSERT_TRUE(one.complete);
        const SurfaceInteraction& si = one.hits[0];
        dvec3 n = glm::dot(si.n, ray.d) < 0 ? si.n : -si.n;
        RayDifferential out(si.p, Mirror(ray.d, n));
        ReflectDifferentials(ray, si, n, &out);
        ASSERT_TRUE(out.hasDifferentials) << c.name;
        EXPECT_NEAR(glm::length(out.rxDirection - out.d), glm::length(ray.rxDirection - ray.d),
                    1e-12)
            << c.name;
    }
}

bool AllFinite(const RayDifferential& r) {
    return IsFinite(r.rxOrigin) && IsFinite(r.ryOrigin) && IsFinite(r.rxDirection) &&
           IsFinite(r.ryDirection);
}

/// Transfer, reflection and refraction of `ray` at its hit on the scene: whatever survives
/// the guards is finite and bounded. Counts kept and dropped differentials.
void ExpectFiniteOrDropped(const RenderScene& scene, const RayDifferential& ray, int* kept,
                           int* dropped) {
    Hit hit;
    RayStats stats;
    ASSERT_TRUE(scene.aggregate.Intersect(ray, &hit, false, stats));
    SurfaceInteraction si = hit.shape->Interact(ray, hit, true);
    bool transferred = TransferDifferentials(ray, &si);
    EXPECT_TRUE(IsFinite(si.dpdx) && IsFinite(si.dpdy));
    EXPECT_LE(glm::length(si.dpdx), kMaxDifferential);
    EXPECT_LE(glm::length(si.dpdy), kMaxDifferential);
    if (!transferred) {
        EXPECT_EQ(si.dpdx, dvec3(0.0));
        EXPECT_EQ(si.dpdy, dvec3(0.0));
        ++*dropped;
        return;
    }
    dvec3 n = glm::dot(si.n, ray.d) < 0 ? si.n : -si.n;
    RayDifferential refl(si.p, Mirror(ray.d, n));
    ReflectDifferentials(ray, si, n, &refl);
    RayDifferential refr(si.p, ray.d);
    RefractDifferentials(ray, si, n, 1.0 / 1.5, &refr);
    for (const RayDifferential* r : {&refl, &refr}) {
        if (!r->hasDifferentials) {
            ++*dropped;
            continue;
        }
        ++*kept;
        EXPECT_TRUE(AllFinite(*r));
        EXPECT_LE(glm::length(r->rxDirection - r->d), kMaxDifferential);
        EXPECT_LE(glm::length(r->rxOrigin - r->o), kMaxDifferential);
    }
}

TEST(CoreDifferentialPaths, SilhouettesAndGrazingRaysNeverGiveNanOrInf) {
    // Rays ever closer to tangent to a unit sphere (the silhouette), each with one neighbour
    // tilted by `tilt` out of the hit's tangent plane: the neighbour in the plane (tilt 0)
    // never meets it and one nearly in it meets it absurdly far away, so the guards drop
    // those; the others go on, finite.
    auto core = Core({MakeObject(scene::Sphere{{0, 0, 0}, 1.0})});
    int dropped = 0, kept = 0;
    for (double gap : {1e-2, 1e-4, 1e-8, 1e-12, 1e-16}) {
        dvec3 o(-5, 1.0 - gap, 0.0);
        RayDifferential probe(o, dvec3(1, 0, 0));
        Hit hit;
        RayStats stats;
        ASSERT_TRUE(core->aggregate.Intersect(probe, &hit, false, stats)) << gap;
        dvec3 n = hit.shape->Interact(probe, hit, false).n;
        dvec3 tangent = glm::normalize(probe.d - glm::dot(probe.d, n) * n);
        for (double tilt : {0.0, 1e-12, 1e-8, 1e-4, -1e-4}) {
            RayDifferential ray = probe;
            ray.hasDifferentials = true;
            ray.rxOrigin = ray.ryOrigin = o;
            ray.rxDirection = glm::normalize(tangent - tilt * n);
            ray.ryDirection = glm::normalize(dvec3(1, 0, 1e-3));
            SCOPED_TRACE(::testing::Message() << "gap " << gap << " tilt " << tilt);
            int droppedBefore = dropped;
            ExpectFiniteOrDropped(*core, ray, &kept, &dropped);
            if (tilt == 0.0) {
                EXPECT_GT(dropped, droppedBefore);
            }
        }
    }
    // Head-on, with a neighbour 2e-9 off parallel to the tangent plane: it meets the plane
    // 2e9 away, beyond the 1e8 limit, and is dropped.
    RayDifferential ray(dvec3(0, 5, 0), dvec3(0, -1, 0));
    ray.hasDifferentials = true;
    ray.rxOrigin = ray.ryOrigin = ray.o;
    ray.rxDirection = glm::normalize(dvec3(1, -2e-9, 0));
    ray.ryDirection = glm::normalize(dvec3(0, -1, 1e-3));
    int droppedBefore = dropped;
    ExpectFiniteOrDropped(*core, ray, &kept, &dropped);
    EXPECT_EQ(dropped, droppedBefore + 1);
    EXPECT_GT(kept, 0);

    // Leaving glass near the critical angle: dT/dx grows like 1 / cos(theta_t). The guard keeps
    // the (large, finite) differentials while cos(theta_t) > 1e-6 and drops them beyond.
    SurfaceInteraction si;
    si.p = dvec3(0.0);
    si.n = dvec3(0, 1, 0);
    si.hasDerivatives = true;
    si.dpdu = dvec3(1, 0, 0);
    si.dpdv = dvec3(0, 0, 1);
    double eta = 1.5, sinCrit = 1.0 / eta;
    for (double below : {1e-3, 1e-9, 1e-14, 0.0}) {
        double s = sinCrit - below;
        dvec3 d(s, std::sqrt(1 - s * s), 0.0);  // upwards, leaving through y = 0
        double sinT = eta * s, cosT = std::sqrt(std::max(0.0, 1 - sinT * sinT));
        RayDifferential in(-d, d);
        in.hasDifferentials = true;
        in.rxOrigin = in.ryOrigin = in.o;
        in.rxDirection = glm::normalize(d + dvec3(1e-6, -1e-6, 0));
        in.ryDirection = glm::normalize(d + dvec3(0, 0, 1e-6));
        ASSERT_TRUE(TransferDifferentials(in, &si));
        RayDifferential out(si.p, d);
        RefractDifferentials(in, si, -si.n, eta, &out);
        EXPECT_EQ(out.hasDifferentials, cosT > 1e-6) << below << " cosT " << cosT;
        if (out.hasDifferentials) {
            EXPECT_TRUE(AllFinite(out));
            EXPECT_LE(glm::length(out.rxDirection - out.d), kMaxDifferential);
        }
    }
}

TEST(CoreDifferentialPaths, RenderedSilhouettesOfAFilteredSceneHaveNoNan) {
    // The whole integrator at silhouettes and grazing angles: a mirror sphere and a glass
    // sphere over a filtered checker, at a resolution that puts many pixels on their rims.
    scene::Scene s;
    s.camera = testing::LookAt({0, 1.2, -5}, {0, 0.3, 0});
    s.lights.push_back(scene::Light{});
    s.lights.back().position = dvec3(3, 6, -4);
    auto checker = std::make_shared<scene::Texture>();
    checker->pigment.kind = scene::PigmentKind::Checker;
    checker->pigment.checker[0].rgb = dvec3(1);
    checker->pigment.checker[1].rgb = dvec3(0.1);
    checker->pigment.textureFromPigment = scene::Transform::Scale(dvec3(0.2));
    s.objects.push_back(MakeObject(scene::Plane{{0, 1, 0}, -1.0}, checker));
    auto mirror = testing::SolidTexture(dvec3(0.2));
    auto mirrorTexture = std::make_shared<scene::Texture>(*mirror);
    mirrorTexture->finish.reflection.max = mirrorTexture->finish.reflection.min = dvec3(0.9);
    s.objects.push_back(MakeObject(scene::Sphere{{-0.8, 0, 0}, 1.0}, mirrorTexture));
    scene::Object glass =
        MakeObject(scene::Sphere{{1.0, 0, 0.5}, 1.0}, testing::SolidTexture(dvec3(1), 0, 0.9));
    glass.interior = testing::InteriorWithIor(1.5);
    s.objects.push_back(glass);
    support::SourceManager sources;
    support::Diagnostics diags(sources, nullptr);
    TraceOptions options;
    options.textureFilter = scene::TextureFilter::Differentials;
    options.width = options.height = 96;
    auto tracer = Tracer::Build(s, options, diags);
    ASSERT_TRUE(tracer);
    ASSERT_TRUE(tracer->Features().differentials);
    RayStats stats;
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 96; ++x)
            EXPECT_TRUE(IsFinite(testing::TracePixel(*tracer, x, y, 96, 96, stats)));
    EXPECT_EQ(stats.nanSamples, 0u);
    EXPECT_GT(stats.refractedRays, 0u);
    EXPECT_GT(stats.filteredLookups, 0u);
}

}  // namespace
}  // namespace snell::render
