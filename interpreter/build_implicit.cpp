// Implicit surfaces: isosurface (and its contained_by block).

#include "function/program.h"

#include "interpreter/builder.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

#include <variant>

namespace snell::interp {

namespace {

scene::Isosurface* Iso(BlockState& st) {
    return std::get_if<scene::Isosurface>(&ObjectOf(st).shape);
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
    auto& iso = std::get<scene::Isosurface>(o.shape);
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
    auto& iso = std::get<scene::Isosurface>(o.shape);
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

constexpr CtxSet kObj = ctx::Object;

const KeywordInfo kImplicitKeywords[] = {
    {"isosurface", 0, nullptr, BuildIsosurface,
     "isosurface { function { f } [contained_by { box | sphere }] [threshold T] ... }",
     "the surface f(x, y, z) = threshold (inside: below it)"},
    {"contained_by", 0, nullptr, BuildContainedBy, "contained_by { box {..} | sphere {..} }",
     "the container of an isosurface"},
    {"threshold", kObj, Threshold, nullptr, "threshold T", "the isosurface level (default 0)"},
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

std::span<const KeywordInfo> ImplicitKeywords() { return kImplicitKeywords; }

}  // namespace snell::interp
