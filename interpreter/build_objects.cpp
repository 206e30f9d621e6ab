// Object blocks: the primitives, CSG, object { }, and the modifiers every object takes.
#include "interpreter/build_patterns.h"
#include "interpreter/builder.h"
#include "interpreter/registry.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace snell::interp {

namespace {

std::uint64_t TreeSize(const scene::Object& o) {
    std::uint64_t n = 1;
    if (const scene::Csg* c = o.AsCsg())
        for (const scene::Object& child : c->children) n += TreeSize(child);
    return n;
}

/// A part of an object block that is a block itself: `clipped_by { objects | bounded_by }`,
/// `bounded_by { objects | clipped_by }`, and mesh2's lists (`vertex_vectors { N, ... }`...).
struct ObjectPart {
    enum class Kind { Clip, Bound, List };
    Kind kind = Kind::Clip;
    bool useOther = false;  ///< clipped_by/bounded_by named the other list
    scene::ObjectList objects;
    std::string name;                  ///< List: which one
    std::vector<glm::dvec3> vectors;  ///< List: its entries
    support::SourceRange range;
};

/// The object being built. Texture rules (POV-Ray's):
///   - pigment/finish/normal directly in an object edit the object's texture (a copy of the
///     default texture if it has none yet);
///   - a texture given before a transform moves with the object, one given after does not:
///     when a texture is attached, the object's transform so far is inverted into
///     Object::objectFromTexture, so later transforms apply to both;
///   - CSG children without a texture inherit the CSG's (null texture = inherit).
/// True for a plain texture whose pigment is one colour with no filter or transmit: as the
/// top of a layered texture it hides every layer under it.
bool HidesBelow(const scene::Texture& t) {
    auto opaque = [](const scene::Colour& c) { return c.filter == 0 && c.transmit == 0; };
    if (!t.IsPlain()) return false;
    if (t.pigment.kind == scene::PigmentKind::Solid) return opaque(t.pigment.colour);
    if (t.pigment.kind == scene::PigmentKind::Checker)
        return opaque(t.pigment.checker[0]) && opaque(t.pigment.checker[1]);
    return false;
}

class ObjectState : public BlockState {
  public:
    ObjectState(Interp& in, const grammar::Expr& block, bool csg)
        : BlockState(ctx::Object, block), csg(csg), fallback(in.defaultTexture.get()) {
        v.object.range = block.range;
    }

    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        v.object.parentFromObject = t * v.object.parentFromObject;
        for (scene::Light& l : v.lights) l.position = t.ApplyPoint(l.position);
    }

    bool TakeValue(Interp& in, Stream& s, Token& t) override;

    const scene::Texture* Tex() const { return tex ? tex.get() : v.object.texture.get(); }
    /// What a nested pigment or finish starts from: the object's texture, else the default
    /// one (`#default` may have changed it).
    const scene::Texture* Base() const { return Tex() ? Tex() : fallback; }
    const scene::Pigment* CurrentPigment() const override {
        return Base() ? &Base()->pigment : nullptr;
    }
    const scene::Finish* CurrentFinish() const override {
        return Base() ? &Base()->finish : nullptr;
    }
    const scene::Interior* CurrentInterior() const override { return v.object.interior.get(); }
    const scene::Normal* CurrentNormal() const override {
        return Base() ? Base()->normal.get() : nullptr;
    }
    scene::Transform PigmentPlacement() const override {
        if (!Tex()) return {};  // a new texture is placed where the object is now
        return v.object.parentFromObject * v.object.objectFromTexture * Tex()->objectFromTexture;
    }

    /// The texture to edit: the object's own (copied once), else a fresh default placed
    /// where the object is now.
    scene::Texture& EditTexture(Interp& in, support::SourceRange at) {
        if (!tex) {
            if (v.object.texture) {
                tex = std::make_shared<scene::Texture>(*v.object.texture);
            } else {
                tex = std::make_shared<scene::Texture>(
                    in.defaultTexture ? *in.defaultTexture : *scene::DefaultTexture());
                tex->range = at;
                editedAt = at;
                v.object.objectFromTexture = v.object.parentFromObject.Inverted();
            }
        }
        return *tex;
    }

    void AttachTexture(Interp& in, const TextureValue& tv, support::SourceRange at) {
        scene::Transform placement = v.object.parentFromObject.Inverted();
        if (tex && (textureAt.IsValid() || editedAt.IsValid())) {
            // POV-Ray's layered texture: the new texture goes on top of the one before.
            if (HidesBelow(tv.texture)) {
                bool second = textureAt.IsValid();
                support::Diagnostic d{support::Severity::Warning, at,
                                      "this texture is layered over the one before and hides "
                                      "it: its pigment has no filter or transmit",
                                      {}};
                d.Note(second ? textureAt : editedAt,
                       second ? "the texture below" : "the pigment or finish below");
                in.Warn(std::move(d));
            }
            TextureValue bottom;
            bottom.texture = *tex;
            TextureValue layered =
                LayerTextures(in, bottom, v.object.objectFromTexture, tv, placement, at);
            tex = std::make_shared<scene::Texture>(std::move(layered.texture));
            v.object.objectFromTexture = scene::Transform();
        } else {
            tex = std::make_shared<scene::Texture>(tv.texture);
            v.object.objectFromTexture = std::move(placement);
        }
        textureAt = at;
        editedAt = {};
        if (tv.finishIor) {
            finishIor = tv.finishIor;
            finishIorAt = at;
        }
    }

    void AttachPigment(Interp& in, const scene::Pigment& p, support::SourceRange at) {
        scene::Texture& t = EditTexture(in, at);
        if (pigmentAt.IsValid() && (t.pigment.kind != p.kind || !(t.pigment.colour == p.colour))) {
            support::Diagnostic d{
                support::Severity::Warning, at, "this pigment replaces the one given before", {}};
            d.Note(pigmentAt, "the earlier pigment");
            in.Warn(std::move(d));
        }
        pigmentAt = at;
        t.pigment = p;
    }

    void AttachFinish(Interp& in, const FinishValue& f, support::SourceRange at) {
        EditTexture(in, at).finish = f.finish;
        if (f.ior) {
            finishIor = f.ior;
            finishIorAt = at;
        }
    }

    /// clipped_by / bounded_by: the objects move into this object's coordinates as they are
    /// now (transforms given later apply to both, as POV-Ray does).
    void AttachClip(Interp& in, ObjectPart clip) {
        if (!clipping) clipping = std::make_shared<scene::Clipping>();
        bool bounded = clip.kind == ObjectPart::Kind::Bound;
        scene::ObjectList& list = bounded ? clipping->boundedBy : clipping->clippedBy;
        (bounded ? clipping->boundRange : clipping->clipRange) = clip.range;
        if (clip.useOther) {
            (bounded ? boundByClip : clipByBound) = true;
            return;
        }
        scene::Transform objectFromParent = v.object.parentFromObject.Inverted();
        for (scene::Object& o : clip.objects) {
            o.parentFromObject = objectFromParent * o.parentFromObject;
            list.push_back(std::move(o));
        }
    }

    /// Ends the object: commits the texture and the finish's ior, counts the object.
    Value Complete(Interp& in) {
        if (clipping) {
            if (clipByBound) clipping->clippedBy = clipping->boundedBy;
            if (boundByClip) clipping->boundedBy = clipping->clippedBy;
            if ((clipByBound && clipping->boundedBy.empty()) ||
                (boundByClip && clipping->clippedBy.empty()))
                in.Warn(clipByBound ? clipping->clipRange : clipping->boundRange,
                        "this names the other list, which has no objects: it has no effect");
            v.object.clipping = std::move(clipping);
        }
        if (csg) std::get<scene::Csg>(v.object.shape).children = std::move(children);
        if (tex) v.object.texture = std::move(tex);
        if (finishIor) {
            auto interior = std::make_shared<scene::Interior>(
                v.object.interior ? *v.object.interior : *scene::DefaultInterior());
            interior->ior = *finishIor;
            if (!v.object.interior) interior->range = finishIorAt;
            v.object.interior = std::move(interior);
        }
        in.CountObjects(1, block.nameRange.IsValid() ? block.nameRange : block.range);
        return Value::Block(ValueKind::Object, std::make_shared<ObjectValue>(std::move(v)));
    }

    ObjectValue v;
    bool csg;
    const scene::Texture* fallback;
    bool hasBase = false;  ///< object { }: the object to start from was given
    std::shared_ptr<scene::Texture> tex;
    std::optional<double> finishIor;
    support::SourceRange finishIorAt;
    support::SourceRange textureAt, pigmentAt;
    support::SourceRange editedAt;  ///< where a pigment/finish made this object's texture
    /// Chunked: a 600k-sphere union grows without holding old and new storage at once.
    scene::ObjectList children;
    std::shared_ptr<scene::Clipping> clipping;
    bool clipByBound = false, boundByClip = false;
};

bool ObjectState::TakeValue(Interp& in, Stream& s, Token& t) {
    switch (t.value.Kind()) {
        case ValueKind::Texture:
            AttachTexture(in, t.value.Payload<TextureValue>(), t.range);
            return true;
        case ValueKind::Pigment:
            AttachPigment(in, t.value.Payload<scene::Pigment>(), t.range);
            return true;
        case ValueKind::Finish:
            AttachFinish(in, t.value.Payload<FinishValue>(), t.range);
            return true;
        case ValueKind::Normal:
            EditTexture(in, t.range).normal = TextureNormalOf(t.value.Payload<NormalValue>());
            return true;
        case ValueKind::Interior:
            v.object.interior =
                std::make_shared<scene::Interior>(t.value.Payload<scene::Interior>());
            return true;
        case ValueKind::Material: {
            const MaterialValue& m = t.value.Payload<MaterialValue>();
            if (m.texture) AttachTexture(in, *m.texture, t.range);
            if (m.interior) v.object.interior = m.interior;
            return true;
        }
        case ValueKind::Object: {
            if (!csg) {
                in.Fail(t.range, fmt::format("{} cannot contain an object; use union {{ }} to "
                                             "group objects",
                                             Name()));
            }
            ObjectValue child = t.value.TakePayload<ObjectValue>();
            for (scene::Light& l : child.lights) v.lights.push_back(std::move(l));
            children.push_back(std::move(child.object));
            return true;
        }
        case ValueKind::ObjectPart: {
            ObjectPart part = t.value.TakePayload<ObjectPart>();
            if (part.kind == ObjectPart::Kind::List)
                in.Fail(t.range, fmt::format("{} belongs inside mesh2", part.name));
            AttachClip(in, std::move(part));
            return true;
        }
        case ValueKind::Light:
            if (!csg) in.Fail(t.range, fmt::format("a light_source cannot be inside {}", Name()));
            v.lights.push_back(t.value.Payload<scene::Light>());
            return true;
        default:
            return false;
    }
}

ObjectState& Obj(BlockState& st) { return static_cast<ObjectState&>(st); }

// ------------------------------------------------------------------------------ modifiers

void NoShadow(Interp&, Stream&, BlockState& st, const Token&) { Obj(st).v.object.noShadow = true; }

void Hollow(Interp& in, Stream& s, BlockState& st, const Token&) {
    Obj(st).v.object.hollow = OptionalBool(in, s);
}

// inverse: swaps inside and outside (for CSG)
void Inverse(Interp&, Stream&, BlockState& st, const Token&) {
    Obj(st).v.object.inverse = !Obj(st).v.object.inverse;
}

// open: cylinder and cone without end caps
void Open(Interp& in, Stream&, BlockState& st, const Token& kw) {
    auto& shape = Obj(st).v.object.shape;
    if (auto* c = std::get_if<scene::Cylinder>(&shape))
        c->open = true;
    else if (auto* k = std::get_if<scene::Cone>(&shape))
        k->open = true;
    else if (auto* p = std::get_if<scene::Prism>(&shape))
        p->open = true;
    else if (auto* iso = std::get_if<scene::Boxed<scene::Isosurface>>(&shape))
        (*iso)->open = true;
    else if (auto* r = std::get_if<scene::Sor>(&shape))
        r->open = true;
    else
        in.Fail(kw.range,
                fmt::format("'open' applies to cylinder, cone, prism, isosurface and sor, not {}",
                            st.Name()));
}

// sturm: the torus is solved with Sturm sequences (more robust, slower)
void Sturm(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    OptionalBool(in, s);
    if (auto* t = std::get_if<scene::Torus>(&Obj(st).v.object.shape))
        t->sturm = true;
    else if (auto* p = std::get_if<scene::Poly>(&Obj(st).v.object.shape))
        p->sturm = true;
    else if (std::holds_alternative<scene::Blob>(Obj(st).v.object.shape))
        return;  // snell's blob solver is exact without it
    else if (std::holds_alternative<scene::Prism>(Obj(st).v.object.shape) ||
             std::holds_alternative<scene::Lathe>(Obj(st).v.object.shape) ||
             std::holds_alternative<scene::Sor>(Obj(st).v.object.shape))
        return;  // their roots are bracketed on monotone pieces already
    else
        in.Warn(kw.range, fmt::format("'sturm' has no effect on {}", st.Name()));
}

// no_image | no_reflection | double_illuminate [bool]
void ObjectFlag(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    bool on = OptionalBool(in, s);
    scene::Object& o = Obj(st).v.object;
    if (kw.name == "no_image")
        o.noImage = on;
    else if (kw.name == "no_reflection")
        o.noReflection = on;
    else
        o.doubleIlluminate = on;
}

void IgnoredObjectFlag(Interp& in, Stream& s, BlockState&, const Token& kw) {
    OptionalBool(in, s);
    WarnUnsupported(in, kw, "ignored");
}

// ------------------------------------------------------------------------------ shapes

/// Reads the shape's arguments, then the modifiers.
template <class Shape>
Value BuildShape(Interp& in, Stream& s, const grammar::Expr& block,
                 void (*readArgs)(Interp&, Stream&, Shape&, const grammar::Expr&)) {
    ObjectState st(in, block, false);
    Shape shape;
    readArgs(in, s, shape, block);
    st.v.object.shape = shape;
    ReadBody(in, s, st);
    return st.Complete(in);
}

/// sphere { <center>, radius [modifiers] }
void SphereArgs(Interp& in, Stream& s, scene::Sphere& sp, const grammar::Expr&) {
    sp.center = ReadVector(in, s, "the center of the sphere (a vector)");
    sp.radius = ReadFloat(in, s, "the radius of the sphere (a float)");
}

/// plane { <normal>, distance [modifiers] }
///   the points p with dot(p, normalize(normal)) = distance; the inside is below
void PlaneArgs(Interp& in, Stream& s, scene::Plane& p, const grammar::Expr&) {
    support::SourceRange at;
    glm::dvec3 n = ReadVector(in, s, "the normal of the plane (a vector)", &at);
    if (glm::length(n) == 0) in.Fail(at, "the normal of the plane is a zero vector");
    p.normal = glm::normalize(n);  // POV-Ray normalises, keeping the distance as given
    p.distance = ReadFloat(in, s, "the distance of the plane (a float)");
}

/// box { <corner1>, <corner2> [modifiers] }
void BoxArgs(Interp& in, Stream& s, scene::Box& b, const grammar::Expr&) {
    glm::dvec3 a = ReadVector(in, s, "the first corner of the box (a vector)");
    glm::dvec3 c = ReadVector(in, s, "the second corner of the box (a vector)");
    b.corner1 = glm::min(a, c);  // POV-Ray orders the corners
    b.corner2 = glm::max(a, c);
}

/// cylinder { <base>, <cap>, radius [open] [modifiers] }
void CylinderArgs(Interp& in, Stream& s, scene::Cylinder& c, const grammar::Expr&) {
    c.base = ReadVector(in, s, "the base point of the cylinder (a vector)");
    support::SourceRange at;
    c.cap = ReadVector(in, s, "the cap point of the cylinder (a vector)", &at);
    if (c.base == c.cap) in.Fail(at, "the cylinder's base and cap are the same point");
    c.radius = ReadFloat(in, s, "the radius of the cylinder (a float)");
}

/// cone { <base>, base_radius, <cap>, cap_radius [open] [modifiers] }
void ConeArgs(Interp& in, Stream& s, scene::Cone& c, const grammar::Expr&) {
    c.base = ReadVector(in, s, "the base point of the cone (a vector)");
    c.baseRadius = ReadFloat(in, s, "the base radius of the cone (a float)");
    support::SourceRange at;
    c.cap = ReadVector(in, s, "the cap point of the cone (a vector)", &at);
    if (c.base == c.cap) in.Fail(at, "the cone's base and cap are the same point");
    c.capRadius = ReadFloat(in, s, "the cap radius of the cone (a float)");
}

/// disc { <center>, <normal>, radius [, hole_radius] [modifiers] }
void DiscArgs(Interp& in, Stream& s, scene::Disc& d, const grammar::Expr&) {
    d.center = ReadVector(in, s, "the center of the disc (a vector)");
    support::SourceRange at;
    glm::dvec3 n = ReadVector(in, s, "the normal of the disc (a vector)", &at);
    if (glm::length(n) == 0) in.Fail(at, "the normal of the disc is a zero vector");
    d.normal = glm::normalize(n);
    d.radius = ReadFloat(in, s, "the radius of the disc (a float)");
    if (s.Peek().IsValue(ValueKind::Float)) d.holeRadius = ReadFloat(in, s, "the hole radius");
}

/// torus { major_radius, minor_radius [sturm] [modifiers] }
///   around the y axis, in the xz plane
void TorusArgs(Interp& in, Stream& s, scene::Torus& t, const grammar::Expr&) {
    t.major = ReadFloat(in, s, "the major radius of the torus (a float)");
    t.minor = ReadFloat(in, s, "the minor radius of the torus (a float)");
}

/// A string argument (a font or file name, the text of `text`).
std::string ReadString(Interp& in, Stream& s, std::string_view what, support::SourceRange* at) {
    const Token& next = s.Peek();
    if (!next.IsValue(ValueKind::String)) {
        in.Fail(next.kind == Token::Kind::End ? s.EndRange() : next.range,
                fmt::format("expected {}, found {}", what, Describe(next)));
    }
    Token t = s.Take();
    if (at) *at = t.range;
    return t.value.AsString();
}

/// Where a font named in a scene is: found like an include file (the scene's folder, the -L
/// folders, snell's stdlib), then in Debian's fonts-povray folder, where POV-Ray's own fonts
/// (timrom.ttf, cyrvetic.ttf, crystal.ttf, povlogo.ttf) are installed; ".ttf" is added to a
/// name without an extension, as POV-Ray does.
std::string FindFont(Interp& in, const std::string& name, support::SourceRange at) {
    constexpr const char* kFonts = "/usr/share/fonts/truetype/povray";
    std::string found = FindDataFile(in, name, at, kFonts);
    // POV-Ray adds ".ttf" to a name without an extension (`ttf "cyrvetic"`).
    if (found.empty() && !std::filesystem::path(name).has_extension())
        found = FindDataFile(in, name + ".ttf", at, kFonts);
    return found;
}

/// text { ttf "font.ttf" "string" thickness [, offset] [modifiers] }
///   font        a TrueType font, found like an include file, then in fonts-povray
///   string      the characters, one glyph each (the font's Macintosh Roman map first)
///   thickness   the glyphs are extruded from z = 0 to z = thickness
///   offset      added to the pen position after each character (default <0, 0>)
void TextArgs(Interp& in, Stream& s, scene::Text& text, const grammar::Expr& block) {
    auto data = std::make_shared<scene::TextData>();
    const Token& kind = s.Peek();
    if (!kind.IsKeyword("ttf"))
        in.Fail(kind.kind == Token::Kind::End ? block.range : kind.range,
                fmt::format("text needs 'ttf \"font.ttf\"' first, found {}", Describe(kind)));
    s.Take();
    support::SourceRange fontAt;
    data->font = ReadString(in, s, "the font file name of text (a string)", &fontAt);
    data->resolvedPath = FindFont(in, data->font, fontAt);
    if (data->resolvedPath.empty())
        in.Fail(fontAt, fmt::format("cannot find font file '{}'", data->font));
    data->string = ReadString(in, s, "the string of text", nullptr);
    data->thickness = ReadFloat(in, s, "the thickness of text (a float)");
    if (s.Peek().kind == Token::Kind::Value && s.Peek().value.IsNumeric())
        data->offset = ReadVector(in, s, "the offset of text (a vector)");
    text.data = std::move(data);
}

/// prism { [linear_spline | quadratic_spline | cubic_spline | bezier_spline]
///         [linear_sweep | conic_sweep] height1, height2, N, <u, v> * N [open] [modifiers] }
///   the profile (u along x, v along z) swept along y from height1 to height2; conic_sweep
///   scales it by y towards the apex at the origin. Sub-profiles close where a point repeats
///   the first; quadratic and cubic splines add a control point before (and cubic one after)
///   each sub-profile, bezier takes four points per piece.
/// Reads `linear_spline | quadratic_spline | cubic_spline | bezier_spline` and, when `conic`
/// is given, `linear_sweep | conic_sweep`, in any order.
void SplineWords(Stream& s, scene::PrismSpline* spline, bool* conic) {
    for (;;) {
        const Token& t = s.Peek();
        if (t.IsKeyword("linear_spline")) *spline = scene::PrismSpline::Linear;
        else if (t.IsKeyword("quadratic_spline")) *spline = scene::PrismSpline::Quadratic;
        else if (t.IsKeyword("cubic_spline")) *spline = scene::PrismSpline::Cubic;
        else if (t.IsKeyword("bezier_spline")) *spline = scene::PrismSpline::Bezier;
        else if (conic && t.IsKeyword("linear_sweep")) *conic = false;
        else if (conic && t.IsKeyword("conic_sweep")) *conic = true;
        else break;
        s.Take();
    }
}

/// `N, <u, v> * N`: the count (at least `minimum`, a multiple of `multiple`) and the points.
std::vector<glm::dvec2> ReadPoints(Interp& in, Stream& s, std::string_view shape, int minimum,
                                   int multiple) {
    support::SourceRange at;
    double count = ReadFloat(in, s, fmt::format("the number of points of the {}", shape), &at);
    if (!(count >= minimum) || count != std::floor(count) || count > 1e7)
        in.Fail(at, fmt::format("this {} needs a whole number of points, at least {}, not {}",
                                shape, minimum, count));
    if (static_cast<long>(count) % multiple != 0)
        in.Fail(at, fmt::format("a bezier_spline {} takes four points per piece", shape));
    std::vector<glm::dvec2> points;
    points.reserve(static_cast<std::size_t>(count));
    std::string what = fmt::format("a point of the {} (a 2-vector)", shape);
    for (long i = 0; i < static_cast<long>(count); ++i) {
        glm::dvec3 q = ReadVector(in, s, what);
        points.emplace_back(q.x, q.y);
    }
    return points;
}

void PrismArgs(Interp& in, Stream& s, scene::Prism& p, const grammar::Expr& block) {
    SplineWords(s, &p.spline, &p.conic);
    p.height1 = ReadFloat(in, s, "the first height of the prism (a float)");
    p.height2 = ReadFloat(in, s, "the second height of the prism (a float)");
    static constexpr int kMinPoints[] = {3, 5, 6, 4};
    bool bezier = p.spline == scene::PrismSpline::Bezier;
    p.points = ReadPoints(in, s, "prism", kMinPoints[static_cast<int>(p.spline)], bezier ? 4 : 1);
    if (p.height1 == p.height2)
        in.Warn(block.nameRange.IsValid() ? block.nameRange : block.range,
                "the prism's two heights are equal: it has no volume");
}

/// lathe { [linear_spline | quadratic_spline | cubic_spline | bezier_spline] N, <r, y>...
///         [sturm] [modifiers] }
///   the profile (r = distance from the y axis) turned around the y axis; quadratic adds a
///   control point before the first piece, cubic one at either end, bezier takes four
///   points per piece; inside is decided by the even-odd rule on the profile
void LatheArgs(Interp& in, Stream& s, scene::Lathe& l, const grammar::Expr&) {
    SplineWords(s, &l.spline, nullptr);
    static constexpr int kMinPoints[] = {2, 3, 4, 4};
    bool bezier = l.spline == scene::PrismSpline::Bezier;
    l.points = ReadPoints(in, s, "lathe", kMinPoints[static_cast<int>(l.spline)], bezier ? 4 : 1);
}

/// sor { N, <r, y>... [open] [sturm] [modifiers] }
///   r^2 is a cubic in y between consecutive points (y increasing); the first and last point
///   only shape the slopes at the ends; base and cap discs unless open
void SorArgs(Interp& in, Stream& s, scene::Sor& sor, const grammar::Expr&) {
    support::SourceRange at = s.Peek().range;
    sor.points = ReadPoints(in, s, "sor", 4, 1);
    // The pieces run between the inner points, which must go up; the outer two only need to
    // differ in y from the point two along (POV-Ray's slope estimate divides by it).
    const std::size_t n = sor.points.size();
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (i >= 1 && i + 2 < n ? !(sor.points[i + 1].y > sor.points[i].y)
                                : i + 2 < n && sor.points[i + 2].y == sor.points[i].y)
            in.Fail(at, fmt::format("the points of a sor must go up in y: point {} is at y = {} "
                                    "and point {} at y = {}",
                                    i + 1, sor.points[i].y, i + 2, sor.points[i + 1].y));
}

/// polygon { N, <p>... [modifiers] }
///   coplanar points (2-vectors lie in z = 0); a sub-polygon closes where a point repeats its
///   first one, and nested sub-polygons make holes
void PolygonArgs(Interp& in, Stream& s, scene::PolygonShape& p, const grammar::Expr&) {
    support::SourceRange at;
    double count = ReadFloat(in, s, "the number of points of the polygon", &at);
    if (!(count >= 3) || count != std::floor(count) || count > 1e7)
        in.Fail(at, fmt::format("a polygon needs a whole number of points, at least 3, not {}",
                                count));
    for (long i = 0; i < static_cast<long>(count); ++i)
        p.points.push_back(ReadVector(in, s, "a point of the polygon (a vector)"));
}

Value BuildPolygon(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::PolygonShape>(in, s, b, PolygonArgs);
}

Value BuildLathe(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Lathe>(in, s, b, LatheArgs);
}
Value BuildSor(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Sor>(in, s, b, SorArgs);
}

Value BuildText(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Text>(in, s, b, TextArgs);
}
Value BuildPrism(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Prism>(in, s, b, PrismArgs);
}

Value BuildSphere(Interp& in, Stream& s, const grammar::Expr& b, const BlockState* context) {
    if (InBlob(context)) return BuildBlobComponent(in, s, b, false);
    return BuildShape<scene::Sphere>(in, s, b, SphereArgs);
}
Value BuildPlane(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Plane>(in, s, b, PlaneArgs);
}
Value BuildBox(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Box>(in, s, b, BoxArgs);
}
Value BuildCylinder(Interp& in, Stream& s, const grammar::Expr& b, const BlockState* context) {
    if (InBlob(context)) return BuildBlobComponent(in, s, b, true);
    return BuildShape<scene::Cylinder>(in, s, b, CylinderArgs);
}
Value BuildCone(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Cone>(in, s, b, ConeArgs);
}
Value BuildDisc(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Disc>(in, s, b, DiscArgs);
}
Value BuildTorus(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Torus>(in, s, b, TorusArgs);
}

/// A shape of another file's family (build_implicit.cpp): its values go to `take` first.
class FamilyShapeState : public ObjectState {
  public:
    FamilyShapeState(Interp& in, const grammar::Expr& block, ShapeValueFn take)
        : ObjectState(in, block, false), take(take) {}
    bool TakeValue(Interp& in, Stream& s, Token& t) override {
        return (take && take(in, s, v.object, t)) || ObjectState::TakeValue(in, s, t);
    }
    ShapeValueFn take;
};

/// union | merge | intersection | difference { objects... [light_source...] [modifiers] }
///   union keeps every surface, merge drops inner ones, intersection keeps what is inside
///   all, difference is the first minus the others
Value BuildCsg(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    ObjectState st(in, block, true);
    scene::Csg csg;
    std::string_view name = block.text;
    csg.op = name == "union"          ? scene::CsgOp::Union
             : name == "merge"        ? scene::CsgOp::Merge
             : name == "intersection" ? scene::CsgOp::Intersection
                                      : scene::CsgOp::Difference;
    st.v.object.shape = std::move(csg);
    ReadBody(in, s, st);
    Value v = st.Complete(in);
    const ObjectValue& done = v.Payload<ObjectValue>();
    if (std::get<scene::Csg>(done.object.shape).children.empty() && done.lights.empty())
        in.Warn(block.nameRange.IsValid() ? block.nameRange : block.range,
                fmt::format("{} has no objects", name));
    return v;
}

/// object { Ident | object-block [modifiers] }
///   a copy of a declared (or literal) object, with further modifiers
class ObjectCopyState : public ObjectState {
  public:
    using ObjectState::ObjectState;
    bool TakeValue(Interp& in, Stream& s, Token& t) override {
        if (!t.value.Is(ValueKind::Object)) return ObjectState::TakeValue(in, s, t);
        if (hasBase) in.Fail(t.range, "object { } takes a single object; use union { } to group");
        // A declared object stays shared: copying it creates new objects.
        bool copied = !t.value.Unique();
        v = t.value.TakePayload<ObjectValue>();
        if (v.object.clipping) {
            clipping = std::make_shared<scene::Clipping>(*v.object.clipping);
            v.object.clipping.reset();
        }
        if (copied) in.CountObjects(TreeSize(v.object) - 1, t.range);
        v.object.range = block.range;
        hasBase = true;
        return true;
    }
};

Value BuildObject(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    ObjectCopyState st(in, block, false);
    s.consumer = &st;
    if (s.Peek().IsValue(ValueKind::Error)) throw EvalError{};  // reported already
    if (s.Peek().IsValue(ValueKind::Light))  // POV-Ray allows object { MyLight translate x }
        return ContinueLight(in, s, block, s.Take().value.Payload<scene::Light>());
    if (!s.Peek().IsValue(ValueKind::Object)) {
        const Token& t = s.Peek();
        in.Fail(t.kind == Token::Kind::End ? block.range : t.range,
                fmt::format("object {{ }} needs an object first (a declared one or an object "
                            "block), found {}",
                            Describe(t)));
    }
    ReadBody(in, s, st);
    return st.Complete(in);
}

// ------------------------------------------------------------------------------ meshes

constexpr std::uint32_t kFlat = 0xffffffffu;  ///< a face without normals (render kNoNormal)

/// triangle { <a>, <b>, <c> [modifiers] }: one flat triangle (a surface, not a solid)
void TriangleArgs(Interp& in, Stream& s, scene::Mesh& m, const grammar::Expr&) {
    auto d = std::make_shared<scene::MeshData>();
    for (const char* what : {"the first corner of the triangle (a vector)",
                             "the second corner of the triangle (a vector)",
                             "the third corner of the triangle (a vector)"})
        d->vertices.push_back(ReadVector(in, s, what));
    d->faces.push_back({0, 1, 2});
    m.data = std::move(d);
}

/// smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> [modifiers] }: the normals are
/// interpolated across the triangle for shading
void SmoothTriangleArgs(Interp& in, Stream& s, scene::Mesh& m, const grammar::Expr&) {
    auto d = std::make_shared<scene::MeshData>();
    for (int i = 0; i < 3; ++i) {
        d->vertices.push_back(ReadVector(in, s, "a corner of the smooth_triangle (a vector)"));
        d->normals.push_back(ReadVector(in, s, "a normal of the smooth_triangle (a vector)"));
    }
    d->faces.push_back({0, 1, 2});
    d->normalIndices.push_back({0, 1, 2});
    m.data = std::move(d);
}

Value BuildTriangle(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Mesh>(in, s, b, TriangleArgs);
}
Value BuildSmoothTriangle(Interp& in, Stream& s, const grammar::Expr& b, const BlockState*) {
    return BuildShape<scene::Mesh>(in, s, b, SmoothTriangleArgs);
}

/// The mesh being built by mesh { } or mesh2 { }.
class MeshState : public ObjectState {
  public:
    MeshState(Interp& in, const grammar::Expr& block)
        : ObjectState(in, block, false), data(std::make_shared<scene::MeshData>()) {}

    bool TakeValue(Interp& in, Stream& s, Token& t) override {
        if (t.IsValue(ValueKind::Object)) {
            const ObjectValue& o = t.value.Payload<ObjectValue>();
            const scene::Mesh* tri = std::get_if<scene::Mesh>(&o.object.shape);
            if (!tri || Name() != "mesh")
                in.Fail(t.range, fmt::format("{} takes triangles and smooth_triangles, not {}",
                                             Name(), Describe(t)));
            if (o.object.texture)
                WarnOnce(in, t.range, "per-triangle textures are not supported; the mesh's "
                                      "texture applies");
            AddTriangles(*tri->data, o.object.parentFromObject);
            return true;
        }
        if (t.IsValue(ValueKind::ObjectPart)) {
            const ObjectPart& part = t.value.Payload<ObjectPart>();
            if (part.kind == ObjectPart::Kind::List) return TakeList(in, part), true;
        }
        return ObjectState::TakeValue(in, s, t);
    }

    void AddTriangles(const scene::MeshData& tri, const scene::Transform& t) {
        auto base = static_cast<std::uint32_t>(data->vertices.size());
        auto normalBase = static_cast<std::uint32_t>(data->normals.size());
        for (const glm::dvec3& v : tri.vertices) data->vertices.push_back(t.ApplyPoint(v));
        for (const glm::dvec3& n : tri.normals) data->normals.push_back(t.ApplyNormal(n));
        for (std::size_t f = 0; f < tri.faces.size(); ++f) {
            const auto& face = tri.faces[f];
            data->faces.push_back({base + face[0], base + face[1], base + face[2]});
            if (!tri.normalIndices.empty()) {
                const auto& ni = tri.normalIndices[f];
                // Earlier flat faces get the flat marker now that the mesh has normals.
                data->normalIndices.resize(data->faces.size() - 1, {kFlat, kFlat, kFlat});
                data->normalIndices.push_back(
                    {normalBase + ni[0], normalBase + ni[1], normalBase + ni[2]});
            } else if (!data->normalIndices.empty()) {
                data->normalIndices.push_back({kFlat, kFlat, kFlat});
            }
        }
    }

    void TakeList(Interp& in, const ObjectPart& part) {
        const std::string& n = part.name;
        if (n == "vertex_vectors") data->vertices = part.vectors;
        else if (n == "normal_vectors") data->normals = part.vectors;
        else if (n == "face_indices") faceIndices = part;
        else if (n == "normal_indices") normalIndices = part;
        else WarnOnce(in, part.range, fmt::format("'{}' is not supported by snell; ignored", n));
    }

    /// mesh2: checks the indices against the lists and makes the faces.
    void FinishMesh2(Interp& in) {
        auto check = [&](const ObjectPart& list, std::size_t size, const char* what) {
            for (const glm::dvec3& v : list.vectors)
                for (int k = 0; k < 3; ++k)
                    if (!(v[k] >= 0) || v[k] >= static_cast<double>(size) || v[k] != std::floor(v[k]))
                        in.Fail(list.range, fmt::format("{} has an index {} outside the {} {} "
                                                        "given",
                                                        list.name, v[k], size, what));
        };
        check(faceIndices, data->vertices.size(), "vertex_vectors");
        for (const glm::dvec3& v : faceIndices.vectors)
            data->faces.push_back({static_cast<std::uint32_t>(v.x), static_cast<std::uint32_t>(v.y),
                                   static_cast<std::uint32_t>(v.z)});
        if (!normalIndices.vectors.empty()) {
            check(normalIndices, data->normals.size(), "normal_vectors");
            if (normalIndices.vectors.size() != faceIndices.vectors.size())
                in.Fail(normalIndices.range, "normal_indices must have one entry per face");
            for (const glm::dvec3& v : normalIndices.vectors)
                data->normalIndices.push_back({static_cast<std::uint32_t>(v.x),
                                               static_cast<std::uint32_t>(v.y),
                                               static_cast<std::uint32_t>(v.z)});
        } else if (data->normals.size() == data->vertices.size() && !data->normals.empty()) {
            data->normalIndices = data->faces;  // POV-Ray: normals follow the vertex indices
        }
    }

    void WarnOnce(Interp& in, support::SourceRange at, std::string message) {
        if (warned) return;
        warned = true;
        in.Warn(at, std::move(message));
    }

    std::shared_ptr<scene::MeshData> data;
    ObjectPart faceIndices, normalIndices;
    glm::dvec3 insideVector{0.0};
    bool warned = false;
};

/// mesh { triangle { } smooth_triangle { } ... [inside_vector <v>] [hierarchy] [modifiers] }
/// mesh2 { vertex_vectors { N, <v>... } [normal_vectors { N, <n>... }]
///         face_indices { N, <a, b, c>... } [normal_indices { N, <a, b, c>... }]
///         [inside_vector <v>] [modifiers] }
///   a surface of triangles (a solid for CSG when inside_vector is given); declared once and
///   used by object { } many times, its triangles are shared
Value BuildMesh(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    MeshState st(in, block);
    st.v.object.shape = scene::Mesh{};
    ReadBody(in, s, st);
    if (block.text == "mesh2") st.FinishMesh2(in);
    if (st.data->faces.empty())
        in.Fail(block.nameRange.IsValid() ? block.nameRange : block.range,
                fmt::format("{} has no triangles", block.text));
    st.data->insideVector = st.insideVector;
    std::get<scene::Mesh>(st.v.object.shape).data = std::move(st.data);
    return st.Complete(in);
}

/// The part a mesh2 list block makes (it must be inside mesh2).
ObjectPart MeshListPart(Interp& in, const grammar::Expr& block, const BlockState* context) {
    ObjectPart part;
    part.kind = ObjectPart::Kind::List;
    part.name = std::string(block.text);
    part.range = block.nameRange.IsValid() ? block.nameRange : block.range;
    if (!context || context->Name() != "mesh2")
        in.Fail(part.range, fmt::format("{} belongs inside mesh2", block.text));
    return part;
}

/// vertex_vectors | normal_vectors | uv_vectors | face_indices | normal_indices | uv_indices
/// { N, items... }: the lists of mesh2 (uv ones are read and ignored)
Value BuildMeshList(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    ObjectPart part = MeshListPart(in, block, context);
    support::SourceRange at;
    double count = ReadFloat(in, s, fmt::format("the number of entries of {}", block.text), &at);
    if (!(count >= 0) || count != std::floor(count) || count > 1e8)
        in.Fail(at, fmt::format("{} needs a whole number of entries, not {}", block.text, count));
    bool indices = part.name.find("indices") != std::string::npos;
    part.vectors.reserve(static_cast<std::size_t>(count));
    for (long i = 0; i < static_cast<long>(count); ++i) {
        part.vectors.push_back(ReadVector(in, s, fmt::format("an entry of {}", block.text)));
        // face_indices may name textures of texture_list after each face: skipped.
        while (indices && s.Peek().IsValue(ValueKind::Float)) s.Take();
    }
    if (!s.AtEnd())
        in.Fail(s.Peek().range, fmt::format("{} has more entries than the {} it announces",
                                            block.text, count));
    return Value::Block(ValueKind::ObjectPart, std::make_shared<ObjectPart>(std::move(part)));
}

/// texture_list { N, texture { }... }: read and ignored (per-triangle textures)
Value BuildTextureList(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    ObjectPart part = MeshListPart(in, block, context);
    while (!s.AtEnd()) s.Take();
    return Value::Block(ValueKind::ObjectPart, std::make_shared<ObjectPart>(std::move(part)));
}

// inside_vector <v>: the mesh is a solid; inside is an odd number of crossings along v
void InsideVector(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    support::SourceRange at;
    glm::dvec3 v = ReadVector(in, s, "the inside_vector (a vector)", &at);
    auto* mesh = dynamic_cast<MeshState*>(&st);
    if (!mesh) in.Fail(kw.range, fmt::format("'inside_vector' applies to meshes, not {}", st.Name()));
    if (glm::length(v) == 0) in.Fail(at, "the inside_vector is a zero vector");
    mesh->insideVector = v;
}

// hierarchy [bool]: POV-Ray's switch for the mesh's bounding hierarchy (snell always has one)
void Hierarchy(Interp& in, Stream& s, BlockState&, const Token&) { OptionalBool(in, s); }

/// clipped_by { objects | bounded_by }  /  bounded_by { objects | clipped_by }
///   clipped_by keeps the object's surface only inside all the objects (it is no longer a
///   closed solid); bounded_by is a bounding hint (snell renders the object whole)
Value BuildClip(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    ObjectPart clip;
    bool bounded = block.text == "bounded_by";
    clip.kind = bounded ? ObjectPart::Kind::Bound : ObjectPart::Kind::Clip;
    clip.range = block.nameRange.IsValid() ? block.nameRange : block.range;
    if (!context || !(context->where & ctx::Object))
        in.Fail(clip.range, fmt::format("{} belongs inside an object", block.text));
    std::string_view other = bounded ? "clipped_by" : "bounded_by";
    while (!s.AtEnd()) {
        Token t = s.Take();
        if (t.IsKeyword(other)) {
            clip.useOther = true;
        } else if (t.IsValue(ValueKind::Object)) {
            ObjectValue o = t.value.TakePayload<ObjectValue>();
            if (!o.lights.empty())
                in.Warn(t.range, fmt::format("light sources inside {} are ignored", block.text));
            clip.objects.push_back(std::move(o.object));
        } else if (t.IsValue(ValueKind::Error)) {
            continue;
        } else {
            in.Fail(t.range, fmt::format("{} takes objects or '{}', not {}", block.text, other,
                                         Describe(t)));
        }
    }
    if (clip.objects.empty() && !clip.useOther)
        in.Warn(clip.range, fmt::format("{} has no objects", block.text));
    return Value::Block(ValueKind::ObjectPart, std::make_shared<ObjectPart>(std::move(clip)));
}

constexpr CtxSet kObj = ctx::Object;

const KeywordInfo kObjectKeywords[] = {
    {"sphere", 0, nullptr, BuildSphere, "sphere { <center>, radius }", "a sphere"},
    {"plane", 0, nullptr, BuildPlane, "plane { <normal>, distance }",
     "an infinite plane; the inside is below"},
    {"box", 0, nullptr, BuildBox, "box { <corner1>, <corner2> }", "an axis-aligned box"},
    {"cylinder", 0, nullptr, BuildCylinder, "cylinder { <base>, <cap>, radius [open] }",
     "a capped cylinder"},
    {"cone", 0, nullptr, BuildCone, "cone { <base>, r1, <cap>, r2 [open] }",
     "a capped truncated cone"},
    {"disc", 0, nullptr, BuildDisc, "disc { <center>, <normal>, radius [, hole] }",
     "a flat disc, optionally with a hole"},
    {"torus", 0, nullptr, BuildTorus, "torus { major, minor [sturm] }",
     "a torus around the y axis"},
    {"text", 0, nullptr, BuildText, "text { ttf \"font.ttf\" \"string\" thickness, offset }",
     "TrueType glyphs extruded along z"},
    {"prism", 0, nullptr, BuildPrism,
     "prism { [spline] [sweep] height1, height2, N, <u,v>... [open] }",
     "a 2D profile swept along y"},
    {"polygon", 0, nullptr, BuildPolygon, "polygon { N, <p>... }",
     "a flat polygon, sub-polygons make holes"},
    {"triangle", 0, nullptr, BuildTriangle, "triangle { <a>, <b>, <c> }", "a flat triangle"},
    {"smooth_triangle", 0, nullptr, BuildSmoothTriangle,
     "smooth_triangle { <a>, <na>, <b>, <nb>, <c>, <nc> }", "a triangle with vertex normals"},
    {"mesh", 0, nullptr, BuildMesh, "mesh { triangles... [inside_vector <v>] }",
     "triangles sharing one bounding hierarchy"},
    {"mesh2", 0, nullptr, BuildMesh,
     "mesh2 { vertex_vectors normal_vectors face_indices normal_indices }",
     "an indexed triangle mesh"},
    {"vertex_vectors", 0, nullptr, BuildMeshList, "vertex_vectors { N, <v>... }",
     "mesh2: the vertices"},
    {"normal_vectors", 0, nullptr, BuildMeshList, "normal_vectors { N, <n>... }",
     "mesh2: the normals"},
    {"uv_vectors", 0, nullptr, BuildMeshList, "uv_vectors { N, <u, v>... }",
     "mesh2: texture coordinates (ignored)"},
    {"face_indices", 0, nullptr, BuildMeshList, "face_indices { N, <a, b, c>... }",
     "mesh2: the triangles"},
    {"normal_indices", 0, nullptr, BuildMeshList, "normal_indices { N, <a, b, c>... }",
     "mesh2: the normals of each triangle"},
    {"uv_indices", 0, nullptr, BuildMeshList, "uv_indices { N, <a, b, c>... }",
     "mesh2: texture coordinates per triangle (ignored)"},
    {"texture_list", 0, nullptr, BuildTextureList, "texture_list { N, texture... }",
     "mesh2: per-triangle textures (ignored)"},
    {"inside_vector", kObj, InsideVector, nullptr, "inside_vector <v>",
     "the mesh is a solid (for CSG)"},
    {"hierarchy", kObj, Hierarchy, nullptr, "hierarchy [bool]", "(always on)"},
    {"lathe", 0, nullptr, BuildLathe, "lathe { [spline] N, <r,y>... }",
     "a 2D profile turned around the y axis"},
    {"sor", 0, nullptr, BuildSor, "sor { N, <r,y>... [open] }",
     "a surface of revolution: r^2 cubic in y"},
    {"union", 0, nullptr, BuildCsg, "union { objects... }", "all objects, inner surfaces kept"},
    {"merge", 0, nullptr, BuildCsg, "merge { objects... }", "all objects, inner surfaces removed"},
    {"intersection", 0, nullptr, BuildCsg, "intersection { objects... }",
     "what is inside every object"},
    {"difference", 0, nullptr, BuildCsg, "difference { object, objects... }",
     "the first object minus the others"},
    {"object", 0, nullptr, BuildObject, "object { Ident modifiers }",
     "a copy of a declared object, with more modifiers"},

    {"no_shadow", kObj, NoShadow, nullptr, "no_shadow", "the object casts no shadow"},
    {"hollow", kObj, Hollow, nullptr, "hollow [bool]", "the object is hollow (for media)"},
    {"inverse", kObj, Inverse, nullptr, "inverse", "swaps inside and outside"},
    {"open", kObj, Open, nullptr, "open", "no end caps (cylinder, cone, prism, sor)"},
    {"sturm", kObj, Sturm, nullptr, "sturm", "robust root solver (torus)"},
    {"no_image", kObj, ObjectFlag, nullptr, "no_image [bool]", "not seen by camera rays"},
    {"no_reflection", kObj, ObjectFlag, nullptr, "no_reflection [bool]",
     "not seen in reflections"},
    {"no_radiosity", kObj, IgnoredObjectFlag, nullptr, "no_radiosity", "(not supported, ignored)"},
    {"double_illuminate", kObj, ObjectFlag, nullptr, "double_illuminate [bool]",
     "lit on the side away from the light as well"},
    {"clipped_by", 0, nullptr, BuildClip, "clipped_by { objects | bounded_by }",
     "keeps the surface only inside the objects"},
    {"bounded_by", 0, nullptr, BuildClip, "bounded_by { objects | clipped_by }",
     "a bounding hint (snell renders the object whole)"},
};

}  // namespace

std::span<const KeywordInfo> ObjectKeywords() { return kObjectKeywords; }

Value BuildFamilyShape(Interp& in, Stream& s, const grammar::Expr& block, ShapeArgsFn args,
                       ShapeValueFn take, ShapeCheckFn check) {
    FamilyShapeState st(in, block, take);
    s.consumer = &st;
    if (args) args(in, s, st.v.object);
    ReadBody(in, s, st);
    if (check) check(in, st.v.object, block);
    return st.Complete(in);
}

scene::Object& ObjectOf(BlockState& state) { return static_cast<ObjectState&>(state).v.object; }

}  // namespace snell::interp
