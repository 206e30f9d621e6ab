// Property tests of every primitive under random affine maps at scales 1e-6..1e6 (fixed
// seeds), after pbrt-v4's shapes_test: spawned rays never re-hit the surface they left,
// Inside() agrees with the parity of Intersect() crossings, hit points lie on the surface
// within their (ULP-sized) error bounds, and normals point out of the solid.

#include "function/program.h"
#include "tests/render/core_test_util.h"

#include "render/shapes/poly.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace snell::render {
namespace {

using testing::MakeObject;
using testing::RandomDirection;
using testing::RandomTransform;

using Sampler = std::function<dvec3(std::mt19937_64&)>;

struct ShapeCase {
    std::string name;
    scene::Object object;
    bool closed;   ///< a closed surface: crossings alternate in/out
    bool convex;   ///< an outgoing ray cannot hit it again
    Sampler near;  ///< object-space points in or near the solid, to aim rays at
};

double Uniform(std::mt19937_64& rng, double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Sampler InBox(dvec3 lo, dvec3 hi) {
    return [=](std::mt19937_64& rng) {
        return dvec3(Uniform(rng, lo.x, hi.x), Uniform(rng, lo.y, hi.y), Uniform(rng, lo.z, hi.z));
    };
}

Sampler NearCircle(double major, double minor) {
    return [=](std::mt19937_64& rng) {
        double a = Uniform(rng, 0, 2 * M_PI);
        dvec3 core(major * std::cos(a), 0, major * std::sin(a));
        return core +
               1.5 * minor * dvec3(Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1));
    };
}

/// A closed octahedron (|x| + |y| + |z| <= 1) as a solid mesh.
std::shared_ptr<scene::MeshData> Octahedron() {
    auto d = std::make_shared<scene::MeshData>();
    d->vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    d->faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                {0, 5, 2}, {2, 5, 1}, {1, 5, 3}, {3, 5, 0}};
    d->insideVector = {0.3, 0.5, 0.7};
    return d;
}

std::vector<ShapeCase> Cases() {
    std::vector<ShapeCase> c;
    Sampler unit = InBox(dvec3(-0.8), dvec3(0.8));
    c.push_back({"sphere", MakeObject(scene::Sphere{{0.1, -0.2, 0.3}, 0.9}), true, true, unit});
    c.push_back({"box", MakeObject(scene::Box{{-1, -0.5, -0.8}, {0.7, 0.6, 1}}), true, true,
                 InBox({-1.1, -0.6, -0.9}, {0.8, 0.7, 1.1})});
    c.push_back({"cylinder", MakeObject(scene::Cylinder{{0, -1, 0}, {0.2, 1, 0.1}, 0.6, false}),
                 true, true, InBox({-0.5, -1.1, -0.5}, {0.6, 1.1, 0.5})});
    c.push_back({"open_cylinder", MakeObject(scene::Cylinder{{0, -1, 0}, {0, 1, 0.3}, 0.6, true}),
                 false, false, InBox({-0.6, -1, -0.6}, {0.6, 1, 0.8})});
    c.push_back({"cone", MakeObject(scene::Cone{{0, -1, 0}, 0.9, {0, 1, 0}, 0.3, false}), true,
                 true, InBox({-0.6, -1.1, -0.6}, {0.6, 1.1, 0.6})});
    c.push_back({"pointed_cone", MakeObject(scene::Cone{{0, -1, 0}, 0.8, {0.1, 1, 0}, 0.0, false}),
                 true, true, InBox({-0.5, -1, -0.5}, {0.5, 0.8, 0.5})});
    c.push_back({"open_cone", MakeObject(scene::Cone{{0, -1, 0}, 0.4, {0, 1, 0}, 0.9, true}), false,
                 false, InBox({-0.7, -1, -0.7}, {0.7, 1, 0.7})});
    c.push_back({"disc", MakeObject(scene::Disc{{0, 0.2, 0}, {0.3, 1, 0.2}, 1.0, 0.3}), false, true,
                 InBox({-0.8, -0.2, -0.8}, {0.8, 0.6, 0.8})});
    c.push_back({"plane", MakeObject(scene::Plane{{0.2, 1, -0.3}, 0.4}), false, true,
                 InBox({-1, -0.5, -1}, {1, 1, 1})});
    c.push_back(
        {"torus", MakeObject(scene::Torus{1.0, 0.3, false}), true, false, NearCircle(1.0, 0.3)});
    c.push_back({"thin_torus", MakeObject(scene::Torus{1.0, 0.01, false}), true, false,
                 NearCircle(1.0, 0.01)});
    scene::Prism holed;
    holed.height1 = -0.5;
    holed.height2 = 0.7;
    holed.points = {{-1, -1},     {1, -1},     {1, 1},     {-1, 1},     {-1, -1},
                    {-0.4, -0.4}, {0.4, -0.4}, {0.4, 0.4}, {-0.4, 0.4}, {-0.4, -0.4}};
    c.push_back({"prism_linear_hole", MakeObject(holed), true, false,
                 InBox({-1.1, -0.6, -1.1}, {1.1, 0.8, 1.1})});
    scene::Prism cubic;
    cubic.spline = scene::PrismSpline::Cubic;
    cubic.height1 = 0;
    cubic.height2 = 0.8;
    cubic.points = {{-1, 0}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}};
    c.push_back({"prism_cubic", MakeObject(cubic), true, false,
                 InBox({-1.1, -0.1, -1.1}, {1.1, 0.9, 1.1})});
    scene::Prism conic = holed;
    conic.conic = true;
    conic.height1 = 0.3;
    conic.height2 = 1.0;
    c.push_back({"prism_conic", MakeObject(conic), true, false,
                 InBox({-1.1, 0.2, -1.1}, {1.1, 1.1, 1.1})});
    scene::Lathe cup;  // a closed linear profile with a hollow
    cup.points = {{0, 0}, {0.8, 0}, {0.9, 1.2}, {0.8, 1.2}, {0.7, 0.15}, {0, 0.15}, {0, 0}};
    c.push_back({"lathe_linear", MakeObject(cup), true, false,
                 InBox({-0.95, -0.05, -0.95}, {0.95, 1.25, 0.95})});
    scene::Lathe vase;  // cubic, from the axis back to the axis
    vase.spline = scene::PrismSpline::Cubic;
    vase.points = {{0, -0.3}, {0, 0}, {0.6, 0.2}, {0.3, 1.0}, {0.5, 1.6}, {0.0, 1.7}, {0, 2}};
    c.push_back({"lathe_cubic", MakeObject(vase), true, false,
                 InBox({-0.7, -0.05, -0.7}, {0.7, 1.75, 0.7})});
    scene::Lathe ring;  // two bezier pieces
    ring.spline = scene::PrismSpline::Bezier;
    ring.points = {{0.6, 0.3}, {1.0, 0.3}, {1.0, 0.9}, {0.6, 0.9},
                   {0.6, 0.9}, {0.45, 0.9}, {0.45, 0.3}, {0.6, 0.3}};
    c.push_back({"lathe_bezier", MakeObject(ring), true, false,
                 InBox({-1.0, 0.25, -1.0}, {1.0, 0.95, 1.0})});
    scene::Sor goblet;
    goblet.points = {{0, 0}, {0.6, 0}, {0.25, 0.3}, {0.15, 0.8}, {0.5, 1.2}, {0.6, 1.3}};
    c.push_back({"sor", MakeObject(goblet), true, false,
                 InBox({-0.6, -0.05, -0.6}, {0.6, 1.25, 0.6})});
    scene::PolygonShape holedSquare;  // a square with a square hole, tilted out of any axis plane
    for (glm::dvec2 q : {glm::dvec2(-1, -1), {1, -1}, {1, 1}, {-1, 1}, {-1, -1}, {-0.3, -0.3},
                         {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}, {-0.3, -0.3}})
        holedSquare.points.push_back(dvec3(q.x, 0.3 * q.x + 0.2 * q.y, q.y));
    c.push_back({"polygon", MakeObject(holedSquare), false, true,
                 InBox({-1, -0.5, -1}, {1, 0.5, 1})});
    c.push_back({"mesh_octahedron", MakeObject(scene::Mesh{Octahedron()}), true, true,
                 InBox({-0.9, -0.9, -0.9}, {0.9, 0.9, 0.9})});
    auto glyph = std::make_shared<scene::TextData>();
    glyph->font = glyph->resolvedPath = "/usr/share/fonts/truetype/povray/timrom.ttf";
    glyph->string = "o";  // one glyph with a hole: quadratic pieces
    glyph->thickness = 0.3;
    c.push_back({"text_glyph", MakeObject(scene::Text{glyph}), true, false,
                 InBox({-0.02, -0.02, -0.05}, {0.5, 0.5, 0.35})});
    // A spindle torus (R << r): the quartic's roots come in close pairs (acne before). Not
    // closed in the parity sense: POV-Ray's quartic also has the inner (lemon) sheet, which
    // Inside() (the distance to the core circle) does not count.
    c.push_back({"spindle_torus", MakeObject(scene::Torus{1e-3, 1.0, false}), false, false,
                 InBox(dvec3(-1.1), dvec3(1.1))});
    // Implicit and algebraic shapes.
    scene::Isosurface ball;
    {
        auto f = std::make_shared<fn::Program>();
        f->params = {"x", "y", "z"};
        f->constants = {0.7, 0.3};
        using fn::Op;
        // x^2 + y^2 + z^2 - 0.7 + 0.3 sin(x)... kept simple: a sphere of radius sqrt(0.7).
        f->code = {{Op::Sqr, 0, 0},    {Op::Sqr, 0, 1},   {Op::Sqr, 0, 2},   {Op::Add, 0, 3, 4},
                   {Op::Add, 0, 6, 5}, {Op::Const, 0, 0}, {Op::Sub, 0, 7, 8}};
        f->result = 9;
        ball.function = f;
    }
    c.push_back({"isosurface", MakeObject(ball), true, true, InBox(dvec3(-0.9), dvec3(0.9))});
    scene::Isosurface cut = ball;  // the container cuts the solid: flat caps
    cut.corner1 = dvec3(-1, -0.5, -1);
    cut.corner2 = dvec3(1, 0.6, 1);
    c.push_back({"isosurface_capped", MakeObject(cut), true, true, InBox(dvec3(-0.9), dvec3(0.9))});
    scene::Poly quartic;  // the torus R = 1, r = 0.35 as a quartic
    quartic.order = 4;
    {
        double R2 = 1.0, k = 1.0 - 0.35 * 0.35;
        std::vector<double> q(35, 0.0);
        auto at = [](int i, int j, int kk) {
            for (int n = 0; n < 35; ++n) {
                int a, b, cc;
                PolyTermPowers(4, n, &a, &b, &cc);
                if (a == i && b == j && cc == kk) return n;
            }
            return 0;
        };
        // (x2 + y2 + z2 + k)^2 - 4 R2 (x2 + z2)
        q[at(4, 0, 0)] = 1, q[at(0, 4, 0)] = 1, q[at(0, 0, 4)] = 1;
        q[at(2, 2, 0)] = 2, q[at(2, 0, 2)] = 2, q[at(0, 2, 2)] = 2;
        q[at(2, 0, 0)] = 2 * k - 4 * R2, q[at(0, 2, 0)] = 2 * k, q[at(0, 0, 2)] = 2 * k - 4 * R2;
        q[at(0, 0, 0)] = k * k;
        quartic.coefficients = q;
    }
    c.push_back({"quartic_torus", MakeObject(quartic), true, false, NearCircle(1.0, 0.35)});
    scene::Poly quadric;  // an ellipsoid x^2 + 2 y^2 + z^2 < 0.8
    quadric.order = 2;
    quadric.coefficients = {1, 0, 0, 0, 2, 0, 0, 1, 0, -0.8};
    c.push_back({"quadric", MakeObject(quadric), true, true, InBox(dvec3(-0.9), dvec3(0.9))});
    c.push_back({"superellipsoid", MakeObject(scene::Superellipsoid{0.4, 0.7}), true, false,
                 InBox(dvec3(-1.05), dvec3(1.05))});
    scene::Blob blob;
    blob.threshold = 0.5;
    blob.components = {{false, {0, 0, 0}, {0, 0, 0}, 1.0, 1.0},
                       {false, {0.8, 0.2, 0}, {0, 0, 0}, 0.7, 1.0},
                       {true, {-0.6, -0.5, 0}, {-0.6, 0.6, 0.2}, 0.5, 1.5}};
    c.push_back({"blob", MakeObject(blob), true, false, InBox(dvec3(-1.1), dvec3(1.4))});
    return c;
}

struct Built {
    std::unique_ptr<RenderScene> scene;
    const Shape* shape = nullptr;
    Bounds3 bounds;
};

Built BuildOne(const scene::Object& object, const scene::Transform& t) {
    scene::Scene s;
    scene::Object o = object;
    o.parentFromObject = t;
    s.objects.push_back(o);
    Built b;
    b.scene = testing::BuildCore(s);
    const auto& all = b.scene->aggregate.All();
    if (all.size() == 1) b.shape = dynamic_cast<const Shape*>(all[0]);
    if (b.shape) b.bounds = b.shape->Bounds();
    return b;
}

/// A world point to aim at, in or near the solid.
dvec3 Target(std::mt19937_64& rng, const ShapeCase& c, const scene::Transform& t) {
    return t.ApplyPoint(c.near(rng));
}

double Extent(const Built& b, double scale) {
    return b.bounds.IsFinite() ? glm::length(b.bounds.Diagonal()) : 4 * scale;
}

/// A direction in the hemisphere around n (sign +1) or opposite it (sign -1).
dvec3 HemisphereDirection(std::mt19937_64& rng, const dvec3& n, double sign) {
    dvec3 w = RandomDirection(rng);
    return glm::dot(w, n) * sign < 0 ? -w : w;
}

class ShapeProperties : public ::testing::TestWithParam<double> {};

TEST_P(ShapeProperties, SpawnedRaysNeverRehitTheirSurface) {
    const double scale = GetParam();
    for (const ShapeCase& c : Cases()) {
        for (double anisotropy : {1.0, 3.0}) {
            std::mt19937_64 rng(4242 + static_cast<int>(anisotropy));
            for (int trial = 0; trial < 6; ++trial) {
                scene::Transform t = RandomTransform(rng, scale, anisotropy);
                Built b = BuildOne(c.object, t);
                ASSERT_NE(b.shape, nullptr) << c.name;
                double extent = Extent(b, scale);
                int spurious = 0, missingExits = 0, hits = 0;
                for (int i = 0; i < 400; ++i) {
                    dvec3 target = Target(rng, c, t);
                    dvec3 origin = target - RandomDirection(rng) * (5 * extent);
                    Ray ray(origin, glm::normalize(target - origin));
                    Hit hit;
                    if (!b.shape->Intersect(ray, &hit, false)) continue;
                    ++hits;
                    SurfaceInteraction si = b.shape->Interact(ray, hit, false);
                    for (double sign : {1.0, -1.0}) {
                        dvec3 w = HemisphereDirection(rng, si.n, sign);
                        Ray spawned(OffsetRayOrigin(si.p, si.pErr, si.n, w), w);
                        Hit again;
                        bool found = b.shape->Intersect(spawned, &again, false);
                        double dist = found ? again.t : kInfinity;
                        if (found && dist < 1e-9 * extent) {
                            ++spurious;
                            ADD_FAILURE()
                                << c.name << " sign " << sign << " dist " << dist << " extent "
                                << extent << " cos " << glm::dot(w, si.n) << " aniso " << anisotropy
                                << " parts " << hit.part << "->" << again.part << " t " << hit.t;
                        }
                        if (sign > 0 && c.convex && found) ++spurious;
                        // An inward ray must find the far side of a closed solid.
                        if (sign < 0 && c.closed && c.convex && !found) ++missingExits;
                    }
                }
                EXPECT_GT(hits, 20) << c.name;
                EXPECT_EQ(spurious, 0) << c.name << " scale " << scale << " trial " << trial;
                EXPECT_EQ(missingExits, 0) << c.name << " scale " << scale << " trial " << trial;
            }
        }
    }
}

TEST_P(ShapeProperties, InsideAgreesWithCrossingParity) {
    const double scale = GetParam();
    for (const ShapeCase& c : Cases()) {
        if (!c.closed) continue;
        std::mt19937_64 rng(31);
        for (int trial = 0; trial < 4; ++trial) {
            scene::Transform t = RandomTransform(rng, scale);
            Built b = BuildOne(c.object, t);
            ASSERT_NE(b.shape, nullptr);
            int disagreements = 0, insideCount = 0;
            for (int i = 0; i < 400; ++i) {
                dvec3 p = Target(rng, c, t);
                Ray ray(p, RandomDirection(rng));
                // Count crossings by walking from hit to hit (each step a spawned ray).
                int crossings = 0;
                for (int step = 0; step < 8; ++step) {
                    Hit hit;
                    if (!b.shape->Intersect(ray, &hit, false)) break;
                    ++crossings;
                    SurfaceInteraction si = b.shape->Interact(ray, hit, false);
                    ray = Ray(OffsetRayOrigin(si.p, si.pErr, si.n, ray.d), ray.d);
                }
                bool inside = b.shape->Inside(p);
                insideCount += inside;
                if (inside != (crossings % 2 == 1)) ++disagreements;
                // The spans of the solid along the line must agree too.
                SpanList spans;
                b.shape->Spans(Ray(p, ray.d), kInfinity, &spans);
                bool inSpan = false;
                for (const Span& s : spans) inSpan = inSpan || (s.in.t < 0 && s.out.t > 0);
                if (inSpan != inside) ++disagreements;
            }
            EXPECT_EQ(disagreements, 0) << c.name << " scale " << scale;
            EXPECT_GT(insideCount, 0) << c.name;
        }
    }
}

TEST_P(ShapeProperties, HitPointsLieOnTheSurfaceWithinTheirErrorBounds) {
    const double scale = GetParam();
    for (const ShapeCase& c : Cases()) {
        if (!c.closed) continue;
        std::mt19937_64 rng(8);
        for (int trial = 0; trial < 4; ++trial) {
            scene::Transform t = RandomTransform(rng, scale);
            Built b = BuildOne(c.object, t);
            ASSERT_NE(b.shape, nullptr);
            double extent = Extent(b, scale);
            int bad = 0, tested = 0;
            for (int i = 0; i < 400; ++i) {
                dvec3 target = Target(rng, c, t);
                dvec3 origin = target - RandomDirection(rng) * (5 * extent);
                Ray ray(origin, glm::normalize(target - origin));
                Hit hit;
                if (!b.shape->Intersect(ray, &hit, false)) continue;
                SurfaceInteraction si = b.shape->Interact(ray, hit, false);
                ++tested;
                // Error bounds are ULP-sized relative to the coordinates involved.
                double magnitude = MaxAbsComponent(si.p) + MaxAbsComponent(origin) + extent;
                if (MaxComponent(si.pErr) > 1e-12 * magnitude) ++bad;
                // Stepping a few error bounds along the outward normal leaves the solid,
                // stepping against it enters: the point is on the surface, n faces out.
                double delta = 4 * glm::dot(Abs(si.n), si.pErr) + 1e-13 * magnitude;
                if (b.shape->Inside(si.p + delta * si.n)) ++bad;
                if (!b.shape->Inside(si.p - delta * si.n)) ++bad;
            }
            EXPECT_GT(tested, 20) << c.name;
            // Edges of boxes, cylinders and cones can put p - delta n outside; allow a few.
            EXPECT_LE(bad, tested / 50) << c.name << " scale " << scale;
        }
    }
}

std::string ScaleName(const ::testing::TestParamInfo<double>& info) {
    static const char* const kNames[] = {"1em6", "1em3", "1", "1e3", "1e6"};
    return std::string("scale_") + kNames[info.index];
}

INSTANTIATE_TEST_SUITE_P(Scales, ShapeProperties, ::testing::Values(1e-6, 1e-3, 1.0, 1e3, 1e6),
                         ScaleName);

TEST(CoreMesh, RaysThroughSharedEdgesAndVerticesNeverPassThrough) {
    // The watertight triangle test: a ray aimed exactly at a vertex or at a point of an edge
    // shared by two triangles, from outside towards the inside, always hits the mesh.
    auto mesh = Octahedron();
    std::vector<dvec3> targets;
    for (const auto& f : mesh->faces)
        for (int k = 0; k < 3; ++k) {
            dvec3 a = mesh->vertices[f[k]], b = mesh->vertices[f[(k + 1) % 3]];
            targets.push_back(a);
            for (double s : {0.5, 0.25, 1.0 / 3.0, 0.8}) targets.push_back(a + s * (b - a));
        }
    std::mt19937_64 rng(77);
    for (double scale : {1e-6, 1.0, 1e6}) {
        for (int trial = 0; trial < 4; ++trial) {
            scene::Transform t = RandomTransform(rng, scale);
            Built b = BuildOne(MakeObject(scene::Mesh{mesh}), t);
            ASSERT_NE(b.shape, nullptr);
            int misses = 0;
            for (const dvec3& target : targets) {
                for (int j = 0; j < 8; ++j) {
                    // From outside, heading inwards through the target (never a silhouette).
                    dvec3 out = glm::normalize(target + 0.3 * RandomDirection(rng));
                    if (glm::dot(out, target) <= 0.2) continue;
                    dvec3 o = t.ApplyPoint(target + 3.0 * out), p = t.ApplyPoint(target);
                    Ray ray(o, glm::normalize(p - o));
                    Hit hit;
                    if (!b.shape->Intersect(ray, &hit, false)) ++misses;
                }
            }
            EXPECT_EQ(misses, 0) << "scale " << scale << " trial " << trial;
        }
    }
}

TEST(CoreMesh, InstancesShareTheirTriangles) {
    scene::Scene s;
    scene::Object o = MakeObject(scene::Mesh{Octahedron()});
    for (int i = 0; i < 100; ++i) {
        o.parentFromObject = scene::Transform::Translate(dvec3(3.0 * i, 0, 0));
        s.objects.push_back(o);
    }
    auto core = testing::BuildCore(s);
    EXPECT_EQ(core->meshes.size(), 1u);
    EXPECT_EQ(core->meshShapes.size(), 100u);
}

TEST(CoreClip, TheSurfaceIsKeptOnlyInsideTheClipAndTheInsideShows) {
    // A unit sphere cut open above y = 0.3: rays from above through the opening meet the
    // inside of the lower half, and no hit lies outside the clip.
    scene::Object sphere = MakeObject(scene::Sphere{{0, 0, 0}, 1.0});
    auto clipping = std::make_shared<scene::Clipping>();
    clipping->clippedBy.push_back(MakeObject(scene::Box{{-2, -2, -2}, {2, 0.3, 2}}));
    sphere.clipping = clipping;
    for (double scale : {1e-6, 1.0, 1e6}) {
        scene::Scene s;
        scene::Object o = sphere;
        o.parentFromObject = scene::Transform::Scale(glm::dvec3(scale));
        s.objects.push_back(o);
        auto core = testing::BuildCore(s);
        auto all = core->aggregate.All();
        ASSERT_EQ(all.size(), 1u);
        std::mt19937_64 rng(5);
        int inside = 0;
        for (int i = 0; i < 300; ++i) {
            double x = Uniform(rng, -1.2, 1.2), z = Uniform(rng, -1.2, 1.2);
            Ray ray(scale * dvec3(x, 5, z), dvec3(0, -1, 0));
            Hit hit;
            bool found = all[0]->Intersect(ray, &hit, false);
            double rr = x * x + z * z;
            if (rr > 1.0001) {
                EXPECT_FALSE(found) << x << " " << z;
                continue;
            }
            if (rr > 0.9 && rr < 0.92) continue;  // near the rim of the opening
            ASSERT_TRUE(found) << x << " " << z;
            SurfaceInteraction si = hit.shape->Interact(ray, hit, false);
            EXPECT_LE(si.p.y, 0.3 * scale * (1 + 1e-12));
            EXPECT_NEAR(glm::length(si.p), scale, 1e-9 * scale);
            if (rr < 0.9) {
                // Through the opening: the lower half, seen from inside (outward normal down).
                EXPECT_LT(si.p.y, 0);
                EXPECT_GT(glm::dot(si.n, ray.d), 0);
                ++inside;
            }
            // A point inside the sphere but above the cut is outside the clipped solid.
            EXPECT_FALSE(all[0]->Inside(scale * dvec3(0, 0.6, 0)));
            EXPECT_TRUE(all[0]->Inside(scale * dvec3(0, -0.5, 0)));
        }
        EXPECT_GT(inside, 50);
    }
}

/// A 9 x 7 height field of hashed heights, as the renderer builds it.
HeightField TestField(double waterLevel) {
    std::vector<std::uint16_t> v;
    for (int k = 0; k < 9 * 7; ++k) v.push_back(static_cast<std::uint16_t>((k * 40503u) % 65536));
    return HeightField(9, 7, v, false, waterLevel);
}

TEST(CoreHeightField, HitsLieOnTheGridTrianglesAndSpansAgreeWithInside) {
    HeightField hf = TestField(0.0);
    std::mt19937_64 rng(77);
    int hits = 0, bad = 0;
    for (int i = 0; i < 2000; ++i) {
        dvec3 target(Uniform(rng, 0, 1), Uniform(rng, 0, 1), Uniform(rng, 0, 1));
        dvec3 origin = target - 3.0 * RandomDirection(rng);
        Ray ray(origin, glm::normalize(target - origin));
        Hit hit;
        if (hf.Intersect(ray, &hit, false)) {
            ++hits;
            SurfaceInteraction si = hf.Interact(ray, hit, false);
            // On the surface over its (x, z), within rounding.
            if (std::abs(si.p.y - hf.SurfaceHeight(si.p.x, si.p.z)) > 1e-9) ++bad;
        }
        SpanList spans;
        hf.Spans(ray, kInfinity, &spans);
        for (int k = 0; k < 8; ++k) {
            double t = Uniform(rng, 0, 6);
            bool inSpan = false;
            for (const Span& s : spans) inSpan = inSpan || (s.in.t < t && s.out.t > t);
            bool inside = hf.Inside(ray(t));
            // Points within rounding of a boundary may go either way.
            bool nearEnd = false;
            for (const Span& s : spans)
                nearEnd = nearEnd || std::abs(s.in.t - t) < 1e-9 || std::abs(s.out.t - t) < 1e-9;
            if (inSpan != inside && !nearEnd) ++bad;
        }
    }
    EXPECT_GT(hits, 500);
    EXPECT_EQ(bad, 0);
}

TEST(CoreHeightField, RaysThroughGridEdgesAndVerticesNeverPassThrough) {
    HeightField hf = TestField(0.0);
    int misses = 0;
    // Straight down through every vertex, every edge midpoint and along the diagonals.
    for (int j = 0; j <= 12; ++j)
        for (int i = 0; i <= 16; ++i) {
            double x = i / 16.0, z = j / 12.0;
            Ray down(dvec3(x, 2, z), dvec3(0, -1, 0));
            Hit hit;
            if (!hf.Intersect(down, &hit, false)) ++misses;
            // From above the square (the field has no side walls to enter through).
            dvec3 back = 2.0 * glm::normalize(dvec3(0.5 - x, 4, 0.5 - z));
            Ray slanted(dvec3(x, 0, z) + back, -glm::normalize(back));
            Hit h2;
            if (!hf.Intersect(slanted, &h2, false)) ++misses;
        }
    EXPECT_EQ(misses, 0);
}

TEST(CoreHeightField, HitsBelowTheWaterLevelAreLeftOut) {
    HeightField hf = TestField(0.5);
    std::mt19937_64 rng(5);
    int hits = 0;
    for (int i = 0; i < 500; ++i) {
        Ray down(dvec3(Uniform(rng, 0, 1), 2, Uniform(rng, 0, 1)), dvec3(0, -1, 0));
        Hit hit;
        if (!hf.Intersect(down, &hit, false)) {
            EXPECT_LT(hf.SurfaceHeight(down.o.x, down.o.z), 0.5 + 1e-12);
            continue;
        }
        ++hits;
        EXPECT_GE(down(hit.t).y, 0.5 - 1e-12);
    }
    EXPECT_GT(hits, 50);
}

// Not among the ShapeProperties cases: its smooth normals are shading normals, and a ray
// spawned just inside their hemisphere may still cross the flat triangle (the shading
// terminator), which that test counts as a spurious hit.
TEST(CoreBicubicPatch, VerticesLieOnTheBezierSurfaceAndNormalsAreUnit) {
    scene::BicubicPatch patch;  // a saddle
    patch.uSteps = 3;
    patch.vSteps = 2;
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k)
            patch.points[static_cast<std::size_t>(r * 4 + k)] =
                dvec3(k - 1.5, 0.4 * (k - 1.5) * (r - 1.5), r - 1.5);
    scene::Object o = MakeObject(patch);
    Built b = BuildOne(o, scene::Transform());
    ASSERT_NE(b.shape, nullptr);
    EXPECT_EQ(b.scene->meshes.front().TriangleCount(), 2u * 8 * 4);
    // The saddle is y = 0.4 x z exactly (bilinear control net): every hit lies on it, and
    // rays straight down through the 9 x 5 grid points never slip between triangles.
    std::mt19937_64 rng(3);
    for (int i = 0; i < 300; ++i) {
        dvec3 p(Uniform(rng, -1.5, 1.5), 0, Uniform(rng, -1.5, 1.5));
        Ray down(dvec3(p.x, 5, p.z), dvec3(0, -1, 0));
        Hit hit;
        ASSERT_TRUE(b.shape->Intersect(down, &hit, false));
        SurfaceInteraction si = b.shape->Interact(down, hit, false);
        // Flat triangles between grid points of a curved surface: close, not exact.
        EXPECT_NEAR(si.p.y, 0.4 * si.p.x * si.p.z, 0.06);
        EXPECT_NEAR(glm::length(si.n), 1.0, 1e-12);
    }
    for (int j = 0; j <= 4; ++j)
        for (int i = 0; i <= 8; ++i) {
            double u = -1.5 + 3.0 * i / 8, w = -1.5 + 3.0 * j / 4;
            Ray down(dvec3(w, 5, u), dvec3(0, -1, 0));
            Hit hit;
            ASSERT_TRUE(b.shape->Intersect(down, &hit, false)) << i << " " << j;
            EXPECT_NEAR(down(hit.t).y, 0.4 * w * u, 1e-12);
        }
}

TEST(CoreSphereSweep, LinearSweepIsTheEnvelopeOfItsSpheresAndSpansAgreeWithInside) {
    scene::SphereSweep sweep;
    sweep.spheres = {{-1, 0, 0, 0.3}, {0, 0.8, 0, 0.5}, {1, 0, 0.3, 0.2}};
    scene::Scene sc;
    sc.objects.push_back(MakeObject(sweep));
    auto built = testing::BuildCore(sc);
    auto all = built->aggregate.All();
    ASSERT_EQ(all.size(), 1u);
    const Primitive* solid = all[0];
    // Inside the envelope: within a sphere of radius r(s) around c(s) for some s on a segment
    // (densely sampled; the sampled spheres lie inside the exact envelope).
    auto nearInside = [&](const dvec3& p, double margin) {
        for (std::size_t k = 0; k + 1 < sweep.spheres.size(); ++k)
            for (int i = 0; i <= 2000; ++i) {
                glm::dvec4 q = glm::mix(sweep.spheres[k], sweep.spheres[k + 1], i / 2000.0);
                if (glm::length(p - dvec3(q)) < q.w + margin) return true;
            }
        return false;
    };
    std::mt19937_64 rng(11);
    int bad = 0, inside = 0, hits = 0;
    for (int i = 0; i < 300; ++i) {
        dvec3 p(Uniform(rng, -1.4, 1.4), Uniform(rng, -0.5, 1.4), Uniform(rng, -0.6, 0.6));
        bool in = solid->Inside(p);
        inside += in;
        if (in != nearInside(p, 0.0) && nearInside(p, 2e-3) == nearInside(p, -2e-3)) ++bad;
        Ray ray(p, RandomDirection(rng));
        SpanList spans;
        solid->Spans(ray, kInfinity, &spans);
        bool inSpan = false;
        for (const Span& sp : spans) inSpan = inSpan || (sp.in.t < 0 && sp.out.t > 0);
        if (inSpan != in) ++bad;
        Ray toward(dvec3(p.x, 3, p.z), dvec3(0, -1, 0));
        Hit hit;
        if (solid->Intersect(toward, &hit, false)) {
            ++hits;
            dvec3 q = toward(hit.t);
            // On the envelope: inside for a hair more, outside for a hair less.
            if (!nearInside(q, 2e-3) || nearInside(q, -2e-3)) ++bad;
        }
    }
    EXPECT_EQ(bad, 0);
    EXPECT_GT(inside, 20);
    EXPECT_GT(hits, 50);
}

TEST(CoreSphereSweep, CurvedSweepsFollowTheirSplines) {
    // A b_spline of collinear, equally spaced spheres of one radius is a straight capsule
    // from the second sphere's centre to the one before the last (the B-spline's ends there:
    // (p0 + 4 p1 + p2) / 6); the Catmull-Rom cubic_spline runs from sphere 1 to sphere n - 2.
    for (auto spline : {scene::SweepSpline::BSpline, scene::SweepSpline::Cubic}) {
        scene::SphereSweep sweep;
        sweep.spline = spline;
        for (int k = 0; k < 5; ++k) sweep.spheres.emplace_back(k, 0, 0, 0.25);
        scene::Scene sc;
        sc.objects.push_back(MakeObject(sweep));
        auto built = testing::BuildCore(sc);
        const Primitive* solid = built->aggregate.All().at(0);
        EXPECT_TRUE(solid->Inside(dvec3(2, 0.2, 0)));
        EXPECT_FALSE(solid->Inside(dvec3(2, 0.3, 0)));
        // Both splines start at x = 1 and end at x = 3 here.
        EXPECT_TRUE(solid->Inside(dvec3(0.8, 0, 0)));
        EXPECT_FALSE(solid->Inside(dvec3(0.7, 0, 0)));
        EXPECT_TRUE(solid->Inside(dvec3(3.2, 0, 0)));
        EXPECT_FALSE(solid->Inside(dvec3(3.3, 0, 0)));
        Hit hit;
        Ray down(dvec3(2.1, 3, 0), dvec3(0, -1, 0));
        ASSERT_TRUE(solid->Intersect(down, &hit, false));
        EXPECT_NEAR(down(hit.t).y, 0.25, 1e-9);
    }
}

TEST(CoreSphere, DistantSphereHitsStayAccurate) {
    // numerics.md: a unit sphere 1e8 away. The naive quadratic loses ~0.87 of the radius;
    // the geometric discriminant keeps the hit on the surface to a few ULPs.
    Sphere s(dvec3(0, 0, 1e8), 1.0);
    for (double y : {0.0, 0.5, 0.9, 0.999}) {
        Ray r(dvec3(0, y, 0), dvec3(0, 0, 1));
        Hit hit;
        ASSERT_TRUE(s.Intersect(r, &hit, false)) << y;
        double expected = 1e8 - std::sqrt(1.0 - y * y);
        EXPECT_NEAR(hit.t, expected, 4 * 1e8 * kMachineEpsilon) << y;
        SurfaceInteraction si = s.Interact(r, hit, false);
        EXPECT_NEAR(glm::length(si.p - dvec3(0, 0, 1e8)), 1.0, 1e-7);
    }
}

TEST(CoreSphere, TangentAndEdgeRays) {
    Sphere s(dvec3(0.0), 1.0);
    Hit hit;
    // Exactly tangent: a single touching hit, no NaN.
    EXPECT_TRUE(s.Intersect(Ray(dvec3(1, 0, -5), dvec3(0, 0, 1)), &hit, false));
    EXPECT_NEAR(hit.t, 5.0, 1e-12);
    Hit miss;
    EXPECT_FALSE(s.Intersect(Ray(dvec3(1 + 1e-12, 0, -5), dvec3(0, 0, 1)), &miss, false));
    // Zero direction: no hit, no NaN.
    Hit none;
    EXPECT_FALSE(s.Intersect(Ray(dvec3(0, 0, -5), dvec3(0.0)), &none, false));
}

TEST(CoreBox, ZeroThicknessBoxAndAxisParallelRays) {
    Box flat(dvec3(-1, 0, -1), dvec3(1, 0, 1));  // a zero-thickness square
    Hit hit;
    ASSERT_TRUE(flat.Intersect(Ray(dvec3(0.3, 2, 0.2), dvec3(0, -1, 0)), &hit, false));
    EXPECT_DOUBLE_EQ(hit.t, 2.0);
    Box unit(dvec3(-1), dvec3(1));
    // Direction components exactly 0 with the origin on a slab plane (0 * inf).
    Hit edge;
    EXPECT_TRUE(unit.Intersect(Ray(dvec3(1, 0.5, -3), dvec3(0, 0, 1)), &edge, false));
    EXPECT_DOUBLE_EQ(edge.t, 2.0);
    Hit outside;
    EXPECT_FALSE(unit.Intersect(Ray(dvec3(1.0000001, 0.5, -3), dvec3(0, 0, 1)), &outside, false));
}

}  // namespace
}  // namespace snell::render
