// Shapes from data: height_field (an image or a function on a grid), bicubic_patch and
// sphere_sweep.

#include "function/program.h"

#include "interpreter/builder.h"
#include "interpreter/engine.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <variant>

namespace snell::interp {

namespace {

using grammar::Tok;

/// The image types POV-Ray accepts before a height field's file name; snell reads the first
/// four (the others are an error when the object is used).
constexpr std::string_view kReadable[] = {"png", "pgm", "ppm", "tga"};
constexpr std::string_view kOtherTypes[] = {"exr", "gif", "hdr", "iff", "jpeg", "pot", "sys",
                                            "tiff"};

bool IsType(std::string_view word) {
    return std::find(std::begin(kReadable), std::end(kReadable), word) != std::end(kReadable) ||
           std::find(std::begin(kOtherTypes), std::end(kOtherTypes), word) !=
               std::end(kOtherTypes);
}

scene::HeightField& Field(scene::Object& o) { return *std::get<scene::Boxed<scene::HeightField>>(o.shape); }

/// `function W, H { f }` straight from the engine: the stream would read `function` followed
/// by a number as an expression.
void ReadFunctionSource(Interp& in, scene::HeightField& hf) {
    Engine& e = *in.engine;
    grammar::Token name = e.Take();
    auto resolution = [&](std::string_view what) {
        grammar::ExprPtr expr = e.parser.ParseValue();
        double v = in.EvalFloat(*expr, what);
        if (!(v >= 2) || v > 1e5)
            in.Fail(expr->range, fmt::format("{} must be 2 to 100000, not {}", what, v));
        return static_cast<int>(v);
    };
    hf.functionWidth = resolution("the height field's x resolution");
    if (e.Peek().kind == Tok::Comma) e.Take();
    hf.functionHeight = resolution("the height field's y resolution");
    if (e.Peek().kind != Tok::LBrace)
        in.Fail(e.Peek().range, "expected '{' and the function after the height field's "
                                "resolution");
    grammar::ExprPtr f = e.parser.ParseFunction(std::move(name));
    Value v = in.Eval(*f);
    if (!v.Is(ValueKind::Function)) in.Fail(f->range, "expected a function");
    hf.function = v.Payload<fn::Program>().shared_from_this();
    if (hf.function->ParamCount() < 2)
        in.Fail(f->range, "the height field's function must take (at least) x and y");
    hf.functionText = hf.function->ToPov();
}

void HeightFieldArgs(Interp& in, Stream& s, scene::Object& o) {
    o.shape = scene::HeightField{};
    scene::HeightField& hf = Field(o);
    const grammar::Token& first = in.engine->Peek();
    if (first.kind == Tok::Ident && first.text == "function") return ReadFunctionSource(in, hf);
    const Token& t = s.Peek();
    if ((t.kind == Token::Kind::Keyword || t.kind == Token::Kind::Word) && IsType(t.name))
        hf.format = std::string(s.Take().name);
    support::SourceRange at;
    const Token& file = s.Peek();
    if (!file.IsValue(ValueKind::String))
        in.Fail(file.kind == Token::Kind::End ? s.EndRange() : file.range,
                fmt::format("height_field needs an image file name or function W, H {{ f }}, "
                            "found {}",
                            Describe(file)));
    hf.path = s.Take().value.AsString();
    at = file.range;
    if (hf.format.empty()) {
        // POV-Ray takes the output file type (PNG by default); the extension says better.
        std::string ext = std::filesystem::path(hf.path).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        hf.format = ext == ".pgm" ? "pgm" : ext == ".ppm" ? "ppm" : ext == ".tga" ? "tga" : "png";
    }
    if (std::find(std::begin(kReadable), std::end(kReadable), hf.format) == std::end(kReadable))
        in.FailUnsupported(at, fmt::format("height_field from a {} file is not supported by "
                                           "snell (png, pgm, ppm and tga are)",
                                           hf.format));
    hf.resolvedPath = FindDataFile(in, hf.path, at);
    if (hf.resolvedPath.empty()) in.Fail(at, fmt::format("cannot find image file '{}'", hf.path));
}

scene::HeightField& RequireField(Interp& in, BlockState& st, const Token& kw) {
    auto* boxed = std::get_if<scene::Boxed<scene::HeightField>>(&ObjectOf(st).shape);
    scene::HeightField* hf = boxed ? &**boxed : nullptr;
    if (!hf)
        in.Fail(kw.range, fmt::format("'{}' applies to height_field, not {}", kw.name, st.Name()));
    return *hf;
}

void Smooth(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequireField(in, st, kw).smooth = true;
}

void WaterLevel(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    scene::HeightField& hf = RequireField(in, st, kw);
    support::SourceRange at;
    double w = ReadFloat(in, s, "the water level (a float from 0 to 1)", &at);
    if (!std::isfinite(w)) in.Fail(at, "the water level must be a finite number");
    hf.waterLevel = w;
}

/// height_field { [png | pgm | ppm | tga | ...] "file" | function W, H { f(x, y, z) }
///                [smooth] [water_level L] [hierarchy [B]] [modifiers] }
///   the unit square x, z in [0, 1] under heights y in [0, 1) from the image (its top row at
///   z = 1) or from f(x, 1 - z, 0) on a W x H grid; two triangles per cell; smooth
///   interpolates vertex normals; hits below the water level are left out
Value BuildHeightField(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, HeightFieldArgs, nullptr, nullptr);
}

// ------------------------------------------------------------------------------ bicubic_patch

scene::BicubicPatch& RequirePatch(Interp& in, BlockState& st, const Token& kw) {
    auto* p = std::get_if<scene::BicubicPatch>(&ObjectOf(st).shape);
    if (!p)
        in.Fail(kw.range, fmt::format("'{}' applies to bicubic_patch, not {}", kw.name, st.Name()));
    return *p;
}

int Steps(Interp& in, Stream& s, std::string_view what) {
    support::SourceRange at;
    double v = ReadFloat(in, s, what, &at);
    if (!(v >= 0) || v > 10) in.Fail(at, fmt::format("{} must be 0 to 10, not {}", what, v));
    return static_cast<int>(v);
}

void PatchType(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    scene::BicubicPatch& p = RequirePatch(in, st, kw);
    support::SourceRange at;
    double v = ReadFloat(in, s, "the patch type (0 or 1)", &at);
    if (v != 0 && v != 1) in.Fail(at, fmt::format("the patch type must be 0 or 1, not {}", v));
    p.type = static_cast<int>(v);
}
void Flatness(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePatch(in, st, kw).flatness = ReadFloat(in, s, "the flatness (a float)");
}
void USteps(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePatch(in, st, kw).uSteps = Steps(in, s, "u_steps");
}
void VSteps(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    RequirePatch(in, st, kw).vSteps = Steps(in, s, "v_steps");
}

/// Control points not read yet are NaN.
void PatchInit(Interp&, Stream&, scene::Object& o) {
    scene::BicubicPatch p;
    p.points.assign(16, glm::dvec3(std::numeric_limits<double>::quiet_NaN()));
    o.shape = p;
}

std::size_t PointsRead(const scene::BicubicPatch& p) {
    std::size_t n = 0;
    while (n < p.points.size() && !std::isnan(p.points[n].x)) ++n;
    return n;
}

bool TakePatchPoint(Interp& in, Stream&, scene::Object& o, Token& t) {
    auto& p = std::get<scene::BicubicPatch>(o.shape);
    if (!t.value.Is(ValueKind::Vector) && !t.value.Is(ValueKind::Float)) return false;
    std::size_t n = PointsRead(p);
    if (n == p.points.size()) in.Fail(t.range, "bicubic_patch takes 16 control points, no more");
    glm::dvec3 v = t.value.AsVec3();
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        in.Fail(t.range, "a control point must be finite");
    p.points[n] = v;
    return true;
}

void CheckPatch(Interp& in, scene::Object& o, const grammar::Expr& block) {
    std::size_t n = PointsRead(std::get<scene::BicubicPatch>(o.shape));
    if (n != 16)
        in.Fail(block.nameRange.IsValid() ? block.nameRange : block.range,
                fmt::format("bicubic_patch needs 16 control points, found {}", n));
}

/// bicubic_patch { type 0|1 [flatness F] [u_steps U] [v_steps V] <p1>, ... <p16> [modifiers] }
///   a Bezier patch through the four corner points, the others pulling it into shape (rows of
///   four); 2^U x 2^V cells of two smooth triangles (u_steps, v_steps default 0)
Value BuildBicubicPatch(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, PatchInit, TakePatchPoint, CheckPatch);
}

// ------------------------------------------------------------------------------ sphere_sweep

void SweepArgs(Interp& in, Stream& s, scene::Object& o) {
    scene::SphereSweep w;
    const Token& t = s.Peek();
    if (t.IsKeyword("linear_spline"))
        w.spline = scene::SweepSpline::Linear;
    else if (t.IsKeyword("b_spline"))
        w.spline = scene::SweepSpline::BSpline;
    else if (t.IsKeyword("cubic_spline"))
        w.spline = scene::SweepSpline::Cubic;
    else
        in.Fail(t.kind == Token::Kind::End ? s.EndRange() : t.range,
                fmt::format("sphere_sweep needs linear_spline, b_spline or cubic_spline first, "
                            "found {}",
                            Describe(t)));
    s.Take();
    support::SourceRange at;
    double n = ReadFloat(in, s, "the number of spheres (a float)", &at);
    std::size_t least = w.spline == scene::SweepSpline::Linear ? 2 : 4;
    if (!(n >= static_cast<double>(least)) || n > 1e6 || n != std::floor(n))
        in.Fail(at, fmt::format("a {} sphere_sweep needs at least {} spheres, not {}",
                                w.spline == scene::SweepSpline::Linear ? "linear_spline"
                                                                        : "curved",
                                least, n));
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
        glm::dvec3 c = ReadVector(in, s, "the centre of a sphere (a vector)");
        support::SourceRange rAt;
        double r = ReadFloat(in, s, "the radius of a sphere (a float)", &rAt);
        if (!(r >= 0) || !std::isfinite(r)) in.Fail(rAt, "a sphere's radius must be 0 or more");
        w.spheres.emplace_back(c, r);
    }
    in.CountBytes(w.spheres.size() * sizeof(glm::dvec4));
    o.shape = std::move(w);
}

void Tolerance(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    auto* w = std::get_if<scene::SphereSweep>(&ObjectOf(st).shape);
    if (!w) in.Fail(kw.range, fmt::format("'tolerance' applies to sphere_sweep, not {}", st.Name()));
    w->tolerance = ReadFloat(in, s, "the tolerance (a float)");
}

/// sphere_sweep { linear_spline | b_spline | cubic_spline N, <c1>, r1, ... <cN>, rN
///                [tolerance T] [modifiers] }
///   the space a sphere fills moving along the spline of centres and radii (at least 2
///   spheres for linear_spline, 4 for the curves); tolerance is POV-Ray's self-shadowing
///   distance, which snell does not need
Value BuildSphereSweep(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildFamilyShape(in, s, b, SweepArgs, nullptr, nullptr);
}

constexpr CtxSet kObj = ctx::Object;

const KeywordInfo kSurfaceKeywords[] = {
    {"height_field", 0, nullptr, BuildHeightField,
     "height_field { [type] \"file\" | function W, H { f } [smooth] [water_level L] }",
     "a grid of heights over the unit square from an image or a function"},
    {"smooth", kObj, Smooth, nullptr, "smooth", "height_field: interpolated vertex normals"},
    {"water_level", kObj, WaterLevel, nullptr, "water_level L",
     "height_field: leave out what lies below height L (default 0)"},
    {"bicubic_patch", 0, nullptr, BuildBicubicPatch,
     "bicubic_patch { type 0|1 [flatness F] [u_steps U] [v_steps V] <p1> ... <p16> }",
     "a Bezier patch from 16 control points, as smooth triangles"},
    {"type", kObj, PatchType, nullptr, "type 0|1", "bicubic_patch: POV-Ray's storage type"},
    {"flatness", kObj, Flatness, nullptr, "flatness F",
     "bicubic_patch: POV-Ray's subdivision stop (snell always subdivides fully)"},
    {"sphere_sweep", 0, nullptr, BuildSphereSweep,
     "sphere_sweep { linear_spline | b_spline | cubic_spline N, <c>, r, ... [tolerance T] }",
     "a sphere of varying radius swept along a spline"},
    {"tolerance", kObj, Tolerance, nullptr, "tolerance T",
     "sphere_sweep: POV-Ray's depth tolerance (accepted; snell needs none)"},
    {"u_steps", kObj, USteps, nullptr, "u_steps U", "bicubic_patch: 2^U cells along u"},
    {"v_steps", kObj, VSteps, nullptr, "v_steps V", "bicubic_patch: 2^V cells along v"},
};

}  // namespace

std::span<const KeywordInfo> SurfaceKeywords() { return kSurfaceKeywords; }

}  // namespace snell::interp
