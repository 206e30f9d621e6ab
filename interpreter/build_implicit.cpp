// Implicit surfaces: isosurface (and its contained_by block).

#include "function/program.h"

#include "interpreter/builder.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

namespace snell::interp {

namespace {

scene::Isosurface* Iso(BlockState& st) {
    auto* boxed = std::get_if<scene::Boxed<scene::Isosurface>>(&ObjectOf(st).shape);
    return boxed ? &**boxed : nullptr;
}

scene::Isosurface& RequireIso(Interp& in, BlockState& st, const Token& kw) {
    scene::Isosurface* iso = Iso(st);
    if (!iso)
        in.Fail(kw.range, fmt::format("'{}' applies to isosurface, not {}", kw.name, st.Name()));
    return *iso;
}

bool IsContainedBy(const Token& t) {
    return t.source && t.source->kind == grammar::Expr::Kind::Block &&
           t.source->text == "contained_by";
}

/// isosurface values: the function block and contained_by { box | sphere }.
bool TakeIsoValue(Interp& in, Stream&, scene::Object& o, Token& t) {
    auto& iso = *std::get<scene::Boxed<scene::Isosurface>>(o.shape);
    if (t.value.Is(ValueKind::Function)) {
        if (iso.function) in.Fail(t.range, "the isosurface already has a function");
        iso.function = t.value.Payload<fn::Program>().shared_from_this();
        iso.functionText = iso.function->ToPov();
        return true;
    }
    if (t.value.Is(ValueKind::Object) && IsContainedBy(t)) {
        const scene::Object& c = t.value.Payload<ObjectValue>().object;
        if (!c.parentFromObject.IsIdentity())
            in.Fail(t.range,
                    "transforms inside contained_by are not supported (POV-Ray ignores "
                    "them too): transform the isosurface instead");
        if (const auto* b = std::get_if<scene::Box>(&c.shape)) {
            iso.sphereContainer = false;
            iso.corner1 = b->corner1;
            iso.corner2 = b->corner2;
        } else if (const auto* sp = std::get_if<scene::Sphere>(&c.shape)) {
            iso.sphereContainer = true;
            iso.center = sp->center;
            iso.radius = sp->radius;
        }
        return true;
    }
    return false;
}

void CheckIso(Interp& in, scene::Object& o, const grammar::Expr& block) {
    auto& iso = *std::get<scene::Boxed<scene::Isosurface>>(o.shape);
    if (!iso.function)
        in.Fail(block.nameRange.IsValid() ? block.nameRange : block.range,
                "isosurface needs a function { ... }");
    if (iso.function->ParamCount() < 3)
        in.Fail(block.range, "the isosurface's function must take (at least) x, y, z");
}

void IsoInit(Interp&, Stream&, scene::Object& o) { o.shape = scene::Isosurface{}; }

/// isosurface { function { f(x, y, z) } [contained_by { box {..} | sphere {..} }]
///   [threshold T] [accuracy A] [max_gradient G] [evaluate P0, P1, P2] [open]
///   [max_trace N | all_intersections] [modifiers] }
///   the points where f < T inside the container (default box { -1, 1 })
Value BuildIsosurface(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, IsoInit, TakeIsoValue, CheckIso);
}

/// contained_by { box { <c1>, <c2> } | sphere { <center>, radius } }
Value BuildContainedBy(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    Token t = s.Take();
    if (t.kind != Token::Kind::Value || !t.value.Is(ValueKind::Object))
        in.Fail(t.kind == Token::Kind::End ? block.range : t.range,
                fmt::format("contained_by needs a box or a sphere, found {}", Describe(t)));
    const scene::Object& o = t.value.Payload<ObjectValue>().object;
    if (!std::holds_alternative<scene::Box>(o.shape) &&
        !std::holds_alternative<scene::Sphere>(o.shape))
        in.Fail(t.range, "contained_by takes a box or a sphere");
    if (!s.AtEnd()) in.Fail(s.Peek().range, "contained_by takes one box or sphere");
    return t.value;
}

void Threshold(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    if (auto* blob = std::get_if<scene::Blob>(&ObjectOf(st).shape)) {
        blob->threshold = ReadFloat(in, s, "the threshold (a float)");
        return;
    }
    RequireIso(in, st, kw).threshold = ReadFloat(in, s, "the threshold (a float)");
}
void Accuracy(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    support::SourceRange at;
    double a = ReadFloat(in, s, "the accuracy (a float)", &at);
    if (!(a > 0)) in.Fail(at, "the accuracy must be positive");
    RequireIso(in, st, kw).accuracy = a;
}
void MaxGradient(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    support::SourceRange at;
    double g = ReadFloat(in, s, "the max_gradient (a float)", &at);
    if (!(g > 0)) in.Fail(at, "max_gradient must be positive");
    RequireIso(in, st, kw).maxGradient = g;
}
void Evaluate(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    auto& iso = RequireIso(in, st, kw);
    iso.evaluate = true;
    iso.evaluateParams.x = ReadFloat(in, s, "the first evaluate parameter (a float)");
    iso.evaluateParams.y = ReadFloat(in, s, "the second evaluate parameter (a float)");
    iso.evaluateParams.z = ReadFloat(in, s, "the third evaluate parameter (a float)");
}
void MaxTrace(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    support::SourceRange at;
    double n = ReadFloat(in, s, "max_trace (an integer)", &at);
    if (!(n >= 1)) in.Fail(at, "max_trace must be at least 1");
    RequireIso(in, st, kw).maxTrace = static_cast<int>(n);
}
void AllIntersections(Interp& in, Stream&, BlockState& st, const Token& kw) {
    RequireIso(in, st, kw).allIntersections = true;
}

// ------------------------------------------------------------------------------ polynomials

/// The coefficients of a `<c0, c1, ...>` argument: a vector (up to 5) or a long list.
std::vector<double> ReadCoefficients(Interp& in, Stream& s, std::size_t count,
                                     std::string_view what) {
    Token t = s.Take();
    std::vector<double> c;
    if (t.IsValue(ValueKind::Vector)) {
        for (int i = 0; i < t.value.Dims(); ++i) c.push_back(t.value.Num(i));
    } else if (t.IsValue(ValueKind::Array) && t.value.Payload<ArrayValue>().dims.size() == 1) {
        for (const Value& v : t.value.Payload<ArrayValue>().elements) c.push_back(v.AsFloat());
    } else {
        in.Fail(
            t.kind == Token::Kind::End ? s.EndRange() : t.range,
            fmt::format("{} must be a vector of {} numbers, found {}", what, count, Describe(t)));
    }
    if (c.size() != count)
        in.Fail(t.range,
                fmt::format("{} must have {} numbers, this one has {}", what, count, c.size()));
    return c;
}

void SetPoly(scene::Object& o, int order, std::vector<double> c, std::string_view keyword) {
    scene::Poly p;
    p.order = order;
    p.coefficients = std::move(c);
    p.keyword = std::string(keyword);
    o.shape = std::move(p);
}

/// poly { order, <coefficients> [sturm] }: order 1..15, (order+1)(order+2)(order+3)/6
/// coefficients for x^order, x^(order-1) y, ... down to the constant
void PolyArgs(Interp& in, Stream& s, scene::Object& o) {
    support::SourceRange at;
    double order = ReadFloat(in, s, "the order of the poly (an integer 1 to 15)", &at);
    if (!(order >= 1 && order <= 15) || order != std::floor(order))
        in.Fail(at, fmt::format("the order of a poly is an integer from 1 to 15, not {}", order));
    int n = static_cast<int>(order);
    std::size_t count = static_cast<std::size_t>((n + 1) * (n + 2) * (n + 3) / 6);
    SetPoly(o, n, ReadCoefficients(in, s, count, "the coefficients of the poly"), "poly");
}
/// cubic { <20 coefficients> [sturm] }: poly { 3, ... }
void CubicArgs(Interp& in, Stream& s, scene::Object& o) {
    SetPoly(o, 3, ReadCoefficients(in, s, 20, "the coefficients of the cubic"), "cubic");
}
/// quartic { <35 coefficients> [sturm] }: poly { 4, ... }
void QuarticArgs(Interp& in, Stream& s, scene::Object& o) {
    SetPoly(o, 4, ReadCoefficients(in, s, 35, "the coefficients of the quartic"), "quartic");
}
/// quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }:
///   A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J = 0
void QuadricArgs(Interp& in, Stream& s, scene::Object& o) {
    glm::dvec3 abc = ReadVector(in, s, "the x^2, y^2, z^2 coefficients of the quadric");
    glm::dvec3 def = ReadVector(in, s, "the xy, xz, yz coefficients of the quadric");
    glm::dvec3 ghi = ReadVector(in, s, "the x, y, z coefficients of the quadric");
    double j = ReadFloat(in, s, "the constant of the quadric");
    // poly order 2's terms: x^2 xy xz x y^2 yz y z^2 z 1.
    SetPoly(o, 2, {abc.x, def.x, def.y, ghi.x, abc.y, def.z, ghi.y, abc.z, ghi.z, j}, "quadric");
}

Value BuildPoly(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, PolyArgs, nullptr, nullptr);
}
Value BuildCubic(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, CubicArgs, nullptr, nullptr);
}
Value BuildQuartic(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, QuarticArgs, nullptr, nullptr);
}
Value BuildQuadric(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, QuadricArgs, nullptr, nullptr);
}

/// superellipsoid { <e, n> }: east-west exponent e, north-south exponent n
void SuperellipsoidArgs(Interp& in, Stream& s, scene::Object& o) {
    support::SourceRange at;
    glm::dvec3 v = ReadVector(in, s, "the exponents <e, n> of the superellipsoid", &at);
    if (!(v.x > 0) || !(v.y > 0)) in.Fail(at, "the exponents of a superellipsoid must be positive");
    o.shape = scene::Superellipsoid{v.x, v.y};
}
Value BuildSuperellipsoid(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, SuperellipsoidArgs, nullptr, nullptr);
}

// ------------------------------------------------------------------------------ blob

void ReadStrength(Interp& in, Stream& s, scene::BlobComponent& c) {
    if (s.Peek().IsKeyword("strength")) s.Take();
    c.strength = ReadFloat(in, s, "the strength of the blob component (a float)");
}

void SetComponent(scene::Object& o, const scene::BlobComponent& c) {
    scene::Blob b;
    b.components.push_back(c);
    o.shape = std::move(b);
}

/// sphere { <centre>, radius, [strength] s } inside a blob
void SphereComponentArgs(Interp& in, Stream& s, scene::Object& o) {
    scene::BlobComponent c;
    c.a = ReadVector(in, s, "the centre of the blob component (a vector)");
    c.radius = ReadFloat(in, s, "the radius of the blob component (a float)");
    ReadStrength(in, s, c);
    SetComponent(o, c);
}

/// cylinder { <base>, <cap>, radius, [strength] s } inside a blob
void CylinderComponentArgs(Interp& in, Stream& s, scene::Object& o) {
    scene::BlobComponent c;
    c.cylinder = true;
    c.a = ReadVector(in, s, "the base of the blob component (a vector)");
    support::SourceRange at;
    c.b = ReadVector(in, s, "the cap of the blob component (a vector)", &at);
    if (c.a == c.b) in.Fail(at, "the cylinder's base and cap are the same point");
    c.radius = ReadFloat(in, s, "the radius of the blob component (a float)");
    ReadStrength(in, s, c);
    SetComponent(o, c);
}

/// The component's own transforms, applied to its points: translations, rotations and
/// uniform scales keep it a sphere or a round cylinder.
void PlaceComponent(Interp& in, const scene::Object& o, support::SourceRange at,
                    scene::BlobComponent* c) {
    if (o.parentFromObject.IsIdentity()) return;
    const glm::dmat4& m = o.parentFromObject.Matrix();
    glm::dvec3 cx(m[0]), cy(m[1]), cz(m[2]);
    double sx = glm::length(cx), sy = glm::length(cy), sz = glm::length(cz);
    double tol = 1e-9 * std::max({sx, sy, sz});
    if (std::abs(sx - sy) > tol || std::abs(sx - sz) > tol ||
        std::abs(glm::dot(cx, cy)) > tol * sx || std::abs(glm::dot(cx, cz)) > tol * sx ||
        std::abs(glm::dot(cy, cz)) > tol * sx)
        in.Fail(at,
                "a blob component can only be moved, rotated and scaled uniformly (scale "
                "the whole blob instead)");
    c->a = o.parentFromObject.ApplyPoint(c->a);
    c->b = o.parentFromObject.ApplyPoint(c->b);
    c->radius *= sx;
}

bool TakeBlobValue(Interp& in, Stream&, scene::Object& o, Token& t) {
    if (!t.value.Is(ValueKind::Object)) return false;
    const scene::Object& child = t.value.Payload<ObjectValue>().object;
    const auto* part = std::get_if<scene::Blob>(&child.shape);
    if (!part) return false;
    if (child.texture)
        in.Warn(t.range,
                "textures of blob components are not supported yet: the blob's "
                "texture is used");
    auto& blob = std::get<scene::Blob>(o.shape);
    for (scene::BlobComponent c : part->components) {
        PlaceComponent(in, child, t.range, &c);
        blob.components.push_back(c);
    }
    return true;
}

void BlobInit(Interp&, Stream&, scene::Object& o) { o.shape = scene::Blob{}; }

void CheckBlob(Interp& in, scene::Object& o, const grammar::Expr& block) {
    if (std::get<scene::Blob>(o.shape).components.empty())
        in.Warn(block.nameRange.IsValid() ? block.nameRange : block.range,
                "blob has no components");
}

/// blob { [threshold T] sphere { <c>, r, [strength] s } cylinder { <a>, <b>, r, [strength] s }
///   component s, r, <c> ... [sturm] [hierarchy] [modifiers] }
///   the points where the summed field of the components exceeds T (default 1)
Value BuildBlob(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, BlobInit, TakeBlobValue, CheckBlob);
}

// component strength, radius, <centre> (POV-Ray's old blob syntax)
void Component(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    auto* blob = std::get_if<scene::Blob>(&ObjectOf(st).shape);
    if (!blob) in.Fail(kw.range, fmt::format("'component' applies to blob, not {}", st.Name()));
    scene::BlobComponent c;
    c.strength = ReadFloat(in, s, "the strength of the component (a float)");
    c.radius = ReadFloat(in, s, "the radius of the component (a float)");
    c.a = ReadVector(in, s, "the centre of the component (a vector)");
    blob->components.push_back(c);
}

void IgnoredBlobFlag(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    OptionalBool(in, s);
}

constexpr CtxSet kObj = ctx::Object;

const KeywordInfo kImplicitKeywords[] = {
    {"isosurface", 0, nullptr, BuildIsosurface,
     "isosurface { function { f } [contained_by { box | sphere }] [threshold T] ... }",
     "the surface f(x, y, z) = threshold (inside: below it)"},
    {"poly", 0, nullptr, BuildPoly, "poly { order, <coefficients> [sturm] }",
     "the solid P(x, y, z) < 0 of a polynomial of order 1 to 15"},
    {"cubic", 0, nullptr, BuildCubic, "cubic { <20 coefficients> [sturm] }", "poly { 3, ... }"},
    {"quartic", 0, nullptr, BuildQuartic, "quartic { <35 coefficients> [sturm] }",
     "poly { 4, ... }"},
    {"quadric", 0, nullptr, BuildQuadric, "quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }",
     "A x^2 + B y^2 + C z^2 + D xy + E xz + F yz + G x + H y + I z + J < 0"},
    {"superellipsoid", 0, nullptr, BuildSuperellipsoid, "superellipsoid { <e, n> }",
     "(|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n) <= 1"},
    {"blob", 0, nullptr, BuildBlob,
     "blob { [threshold T] sphere { <c>, r, [strength] s } cylinder { <a>, <b>, r, s } ... }",
     "the solid where the summed field of the components exceeds the threshold"},
    {"component", kObj, Component, nullptr, "component strength, radius, <centre>",
     "a sphere component of a blob (POV-Ray's old syntax)"},
    {"hierarchy", kObj, IgnoredBlobFlag, nullptr, "hierarchy [bool]",
     "POV-Ray's blob and height_field bounding hierarchy (accepted; snell always has one)"},
    {"contained_by", 0, nullptr, BuildContainedBy, "contained_by { box {..} | sphere {..} }",
     "the container of an isosurface"},
    {"threshold", kObj, Threshold, nullptr, "threshold T",
     "the isosurface level (default 0) or the blob's field level (default 1)"},
    {"accuracy", kObj, Accuracy, nullptr, "accuracy A",
     "how finely the isosurface root is located (default 0.001)"},
    {"max_gradient", kObj, MaxGradient, nullptr, "max_gradient G",
     "POV-Ray's Lipschitz bound (default 1.1; used by --isosurface-method pov)"},
    {"evaluate", kObj, Evaluate, nullptr, "evaluate P0, P1, P2",
     "POV-Ray's adaptive max_gradient (accepted; the certified method needs none)"},
    {"max_trace", kObj, MaxTrace, nullptr, "max_trace N",
     "isosurface intersections kept for CSG (snell keeps all)"},
    {"all_intersections", kObj, AllIntersections, nullptr, "all_intersections",
     "keep every isosurface intersection (snell always does)"},
};

}  // namespace

Value BuildBlobComponent(Interp& in, Stream& s, const grammar::Expr& block, bool cylinder) {
    return BuildFamilyShape(in, s, block, cylinder ? CylinderComponentArgs : SphereComponentArgs,
                            nullptr, nullptr);
}

Value EvalLongVector(Interp& in, const grammar::Expr& e) {
    auto a = std::make_shared<ArrayValue>();
    a->dims = {static_cast<int>(e.args.size())};
    for (const auto& arg : e.args)
        a->elements.push_back(Value::Float(in.EvalFloat(*arg, "a coefficient")));
    in.CountBytes(a->elements.size() * sizeof(Value));
    return Value::Block(ValueKind::Array, std::move(a));
}

std::span<const KeywordInfo> ImplicitKeywords() { return kImplicitKeywords; }

}  // namespace snell::interp
