// Transform modifiers shared by every transformable block, and the transform { } block.
#include "interpreter/builder.h"
#include "interpreter/registry.h"
#include "scene/transform.h"

#include <fmt/format.h>
#include <glm/mat4x4.hpp>

#include <cmath>

namespace snell::interp {

namespace {

/// Range covering the keyword and its argument, for "no effect" warnings.
support::SourceRange Span(const Token& keyword, support::SourceRange arg) {
    return arg.file == keyword.range.file ? keyword.range.Merge(arg) : keyword.range;
}

// translate <vector>
//   vector  offset (a float f means <f, f, f>)
void Translate(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Arg a = ReadArg(in, s, ArgType::Vector, "the offset of 'translate' (a vector)");
    if (IsLiteral(a.source, 0.0)) in.Warn(Span(kw, a.range), "'translate 0' has no effect");
    st.ApplyTransform(in, scene::Transform::Translate(a.value.AsVec3()), Span(kw, a.range));
}

// rotate <vector>
//   vector  degrees about x, then y, then z (POV-Ray's left-handed sense)
void Rotate(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Arg a = ReadArg(in, s, ArgType::Vector, "the angles of 'rotate' (a vector of degrees)");
    if (IsLiteral(a.source, 0.0)) in.Warn(Span(kw, a.range), "'rotate 0' has no effect");
    st.ApplyTransform(in, scene::Transform::RotateEuler(a.value.AsVec3()), Span(kw, a.range));
}

// scale <vector>
//   vector  factors per axis (a float f means <f, f, f>); a zero factor is an error
void Scale(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Arg a = ReadArg(in, s, ArgType::Vector, "the factors of 'scale' (a float or vector)");
    glm::dvec3 f = a.value.AsVec3();
    if (f.x == 0 || f.y == 0 || f.z == 0) {
        // POV-Ray silently turns a zero factor into 1; snell refuses, since the object would
        // either be flat (invisible, no inside) or not where the author thinks.
        in.Fail(a.range, fmt::format("'scale' by <{}, {}, {}> is singular: a zero factor "
                                     "flattens the object",
                                     f.x, f.y, f.z));
    }
    if (IsLiteral(a.source, 1.0)) in.Warn(Span(kw, a.range), "'scale 1' has no effect");
    st.ApplyTransform(in, scene::Transform::Scale(f), Span(kw, a.range));
}

/// POV-Ray's `matrix <a,b,c, d,e,f, g,h,i, j,k,l>`: a 4x3 matrix applied to row vectors, so
/// the 12 numbers are the columns of our column-major matrix, three at a time.
scene::Transform MatrixFrom(Interp& in, const std::array<double, 12>& m, support::SourceRange at) {
    glm::dmat4 mat(1.0);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) mat[c][r] = m[static_cast<std::size_t>(c * 3 + r)];
    if (!scene::Transform::Invertible(mat))
        in.Fail(at, "this matrix is singular (it flattens space): it cannot transform an object");
    return scene::Transform(mat);
}

// matrix <12 floats>
//   the 4x3 matrix in POV-Ray's order: three rows of the linear part, then the translation
void Matrix(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    const Token& next = s.Peek();
    if (!next.IsValue(ValueKind::Matrix)) {
        support::SourceRange at = next.kind == Token::Kind::End ? s.EndRange() : next.range;
        in.Fail(at, fmt::format("expected the 12 numbers of 'matrix' as <...>, found {}",
                                Describe(next)));
    }
    Token t = s.Take();
    st.ApplyTransform(in, MatrixFrom(in, t.value.Payload<std::array<double, 12>>(), t.range),
                      Span(kw, t.range));
}

// transform Ident | transform { ... }
//   a declared transform, or a transform block (the block alone works as well)
void TransformModifier(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    const Token& next = s.Peek();
    if (!next.IsValue(ValueKind::Transform)) {
        support::SourceRange at = next.kind == Token::Kind::End ? s.EndRange() : next.range;
        in.Fail(at,
                fmt::format("expected a transform after 'transform', found {}", Describe(next)));
    }
    Token t = s.Take();
    st.ApplyTransform(in, t.value.Payload<scene::Transform>(), Span(kw, t.range));
}

/// The state of `transform { }`: modifiers compose in order; `inverse` anywhere inverts the
/// whole block at the end, as in POV-Ray.
class TransformState : public BlockState {
  public:
    using BlockState::BlockState;
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        result = t * result;
    }
    scene::Transform result;
    bool inverse = false;
};

// inverse    (in transform { }): inverts the whole transform
void InverseTransform(Interp&, Stream&, BlockState& st, const Token&) {
    static_cast<TransformState&>(st).inverse = true;
}

// transform { [Ident] [translate|rotate|scale|matrix|transform|inverse]... }
Value BuildTransform(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    TransformState st(ctx::Transform, block);
    ReadBody(in, s, st);
    scene::Transform t = st.inverse ? st.result.Inverted() : st.result;
    return Value::Block(ValueKind::Transform, std::make_shared<scene::Transform>(t));
}

const KeywordInfo kTransformKeywords[] = {
    {"translate", ctx::Transformable, Translate, nullptr, "translate <vector>",
     "moves by the vector"},
    {"rotate", ctx::Transformable, Rotate, nullptr, "rotate <degrees>",
     "rotates about x, then y, then z, in degrees"},
    {"scale", ctx::Transformable, Scale, nullptr, "scale <vector> | scale float",
     "scales per axis; a zero factor is an error"},
    {"matrix", ctx::Transformable, Matrix, nullptr, "matrix <12 floats>",
     "applies a 4x3 matrix (POV-Ray's row-vector order)"},
    {"transform", ctx::Transformable, TransformModifier, nullptr,
     "transform Ident | transform { ... }", "applies a declared or literal transform"},
    {"inverse", ctx::Transform, InverseTransform, nullptr, "inverse",
     "inverts the whole transform block"},
    {"transform", 0, nullptr, BuildTransform, "transform { modifiers... }",
     "a transform value: translate, rotate, scale, matrix, transform, inverse"},
};

}  // namespace

std::span<const KeywordInfo> TransformKeywords() { return kTransformKeywords; }

}  // namespace snell::interp
