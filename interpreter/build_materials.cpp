// Material blocks: texture, pigment, finish, reflection, interior, normal, material, image_map.
#include "interpreter/build_patterns.h"
#include "interpreter/builder.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string_view>

namespace snell::interp {

namespace {

namespace fs = std::filesystem;

/// `F` with F > 0 (an exponent, a roughness or an index of refraction of 0 or less means
/// nothing). `what` ("the roughness") names it in the type error and in the range error.
double ReadPositive(Interp& in, Stream& s, std::string_view what) {
    support::SourceRange at;
    double v = ReadFloat(in, s, fmt::format("{} (a float)", what), &at);
    if (v <= 0) in.Fail(at, fmt::format("{} must be positive", what));
    return v;
}

// ------------------------------------------------------------------------------ pigment

/// `White filter 0.9`: a colour value followed by colour words that only set components
/// (red green blue filter transmit) is one colour in POV-Ray; the parser hands over two items.
/// Folds such following items into `c`.
scene::Colour ContinueColour(Interp& in, Stream& s, scene::Colour c) {
    using P = grammar::ColourPart;
    for (;;) {
        const Token& next = s.Peek();
        if (!next.IsValue(ValueKind::Colour) || !next.source ||
            next.source->kind != grammar::Expr::Kind::Colour || next.source->colour.empty())
            return c;
        for (const grammar::ColourItem& item : next.source->colour)
            if (item.part != P::Red && item.part != P::Green && item.part != P::Blue &&
                item.part != P::Filter && item.part != P::Transmit)
                return c;
        Token t = s.Take();
        scene::Colour more = t.value.AsColour();
        for (const grammar::ColourItem& item : t.source->colour) {
            switch (item.part) {
                case P::Red: c.rgb.x = more.rgb.x; break;
                case P::Green: c.rgb.y = more.rgb.y; break;
                case P::Blue: c.rgb.z = more.rgb.z; break;
                case P::Filter: c.filter = more.filter; break;
                case P::Transmit: c.transmit = more.transmit; break;
                default: break;
            }
        }
    }
}

/// pigment { [Ident] [colour] [checker [colour [, colour]]] [image_map { ... }] [modifiers] }
///   Ident       a declared pigment to start from
///   colour      a solid colour (a float f means rgbft <f,f,f,f,f>, as in POV-Ray)
///   checker     the checker pattern; without colours POV-Ray's blue and green
///   image_map   an image pattern (rendered by the renderer when it supports it)
///   translate rotate scale matrix transform   place the pattern
/// Inside an object or texture the block starts from the current pigment, as in POV-Ray.
class PigmentState : public PatternBlock {
  public:
    PigmentState(const grammar::Expr& block, const BlockState* context)
        : PatternBlock(ctx::Pigment, block) {
        if (context && context->CurrentPigment()) From(*context->CurrentPigment());
        if (context) placement = context->PigmentPlacement();
        pigment.range = block.range;
    }
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        local = t * local;
    }
    /// Starts from a declared or enclosing pigment (its pattern becomes editable).
    void From(const scene::Pigment& p) {
        pigment = p;
        if (p.pattern) pattern = *p.pattern;
        colourMap = p.colourMap;
        pigmentMap = p.pigmentMap;
        listColours = p.listColours;
        listCount = p.listCount;
        listPigments = false;
        if (p.kind == scene::PigmentKind::Checker) {
            // Editable as the checker pattern (Finished() makes it a plain checker again).
            pigment.kind = scene::PigmentKind::Pattern;
            pattern = scene::Pattern{};
            pattern.kind = scene::PatternKind::Checker;
            listColours = {p.checker[0], p.checker[1], scene::Colour{}};
            listCount = 2;
        }
    }
    bool TakeListEntry(Interp& in, Stream& s, int index) override;
    void StartPattern(scene::PatternKind kind) override {
        pigment.kind = scene::PigmentKind::Pattern;
        pattern.kind = kind;
        setsPattern = true;
    }
    bool HasPattern() const override { return pigment.kind != scene::PigmentKind::Solid; }
    bool TakeValue(Interp& in, Stream& s, Token& t) override {
        if (t.value.Is(ValueKind::Pigment)) {
            From(t.value.Payload<scene::Pigment>());
            pigment.range = block.range;
            return true;
        }
        if (t.value.Is(ValueKind::ColourMap)) {
            colourMap =
                std::make_shared<const scene::ColourMap>(t.value.Payload<scene::ColourMap>());
            pigmentMap.reset();
            return true;
        }
        if (t.value.Is(ValueKind::PigmentMap)) {
            pigmentMap =
                std::make_shared<const scene::PigmentMap>(t.value.Payload<scene::PigmentMap>());
            colourMap.reset();
            return true;
        }
        if (t.value.Is(ValueKind::ImageMap)) {
            pigment.kind = scene::PigmentKind::ImageMap;
            pigment.image =
                std::make_shared<const scene::ImageMap>(t.value.Payload<scene::ImageMap>());
            setsPattern = true;
            return true;
        }
        if (t.value.Is(ValueKind::Colour) || t.value.Is(ValueKind::Float) ||
            t.value.Is(ValueKind::Vector)) {
            pigment.kind = scene::PigmentKind::Solid;
            pigment.colour = ContinueColour(
                in, s, Convert(in, t.value, ArgType::Colour, t.range, "a colour").AsColour());
            setsPattern = true;
            return true;
        }
        return false;
    }
    /// The pigment with the pattern state folded in.
    scene::Pigment Finished() {
        scene::Pigment p = pigment;
        bool list = IsBlockPattern(pattern.kind);
        if (p.kind == scene::PigmentKind::Pattern && pattern.kind == scene::PatternKind::Checker &&
            !patternModifiers && !listPigments && pattern.warps.empty()) {
            // A plain checker of two colours: the renderer filters it in closed form.
            p.kind = scene::PigmentKind::Checker;
            p.checker = {listColours[0], listColours[1]};
        }
        if (p.kind == scene::PigmentKind::Pattern) {
            p.pattern = std::make_shared<const scene::Pattern>(pattern);
            p.colourMap = list ? nullptr : colourMap;
            p.listColours = listColours;
            p.listCount = listCount;
            p.pigmentMap = list ? nullptr : pigmentMap;
            if (list && listPigments) {
                auto map = std::make_shared<scene::PigmentMap>();
                for (int i = 0; i < listCount; ++i)
                    map->entries.push_back({static_cast<double>(i), entries[static_cast<std::size_t>(i)]});
                p.pigmentMap = std::move(map);
            }
        } else {
            p.pattern.reset();
            p.colourMap.reset();
            p.pigmentMap.reset();
        }
        return p;
    }
    scene::Pigment pigment;
    std::shared_ptr<const scene::PigmentMap> pigmentMap;
    /// A block pattern's entries as pigments (colours made solid), used when any is a pigment.
    std::array<scene::Pigment, 3> entries{};
    bool listPigments = false;
    scene::Transform placement;
    scene::Transform local;
    bool setsPattern = false;
};

bool IsColourToken(const Token& t) {
    return t.IsValue(ValueKind::Colour) || t.IsValue(ValueKind::Float) ||
           t.IsValue(ValueKind::Vector);
}

bool PigmentState::TakeListEntry(Interp& in, Stream& s, int index) {
    auto i = static_cast<std::size_t>(index);
    const Token& next = s.Peek();
    if (IsColourToken(next)) {
        listColours[i] = ContinueColour(in, s, ReadColour(in, s, "a colour of the pattern"));
        entries[i] = scene::Pigment{};
        entries[i].colour = listColours[i];
        entries[i].range = next.range;
        return true;
    }
    if (!next.IsValue(ValueKind::Pigment)) return false;
    Token t = s.Take();
    entries[i] = t.value.Payload<scene::Pigment>();
    listPigments = true;
    return true;
}

// quick_color C: a preview colour for POV-Ray's low quality modes; meaningless here.
void QuickColour(Interp& in, Stream& s, BlockState&, const Token&) {
    ReadColour(in, s, "the quick_color (a colour)");
}

// A POV-Ray pattern snell does not render: an error, since the picture would be wrong
// (deferred to the first use when it happens inside a #declare).
void UnsupportedPattern(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    // A stand-in pattern, so the modifiers that follow (frequency, turbulence...) do not add
    // errors of their own: the named feature is the one error.
    // (Not in a texture: a patterned texture would then ask for a texture_map of its own.)
    if (auto* b = dynamic_cast<PatternBlock*>(&st); b && st.where != ctx::Texture)
        b->StartPattern(scene::PatternKind::Bozo);
    in.FailUnsupported(kw.range,
                       fmt::format("the '{}' pattern is not supported by snell", kw.name));
}

/// POV-Ray's patterns, maps and pattern modifiers that snell does not render.
constexpr std::string_view kUnsupportedPatterns[] = {
    "aoi",         "cells",         "crackle",    "cubic",      "density_file",
    "facets",      "image_pattern", "magnet",     "pavement",
    "quilted",     "slope",         "solid",      "spiral2",
    "square",      "tiling",        "triangular", "uv_mapping", "warp",
};

/// The pigment a finished body describes.
scene::Pigment CompletePigment(PigmentState& st) {
    // The block's own transforms apply where the pattern currently is: conjugate them by
    // the placement so that `translate x  pigment { scale 2 }` scales the moved pattern.
    scene::Transform local =
        st.placement.IsIdentity() ? st.local : st.placement.Inverted() * st.local * st.placement;
    st.pigment.textureFromPigment = local * st.pigment.textureFromPigment;
    return st.Finished();
}

Value BuildPigment(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    PigmentState st(block, context);
    ReadBody(in, s, st);
    return Value::Block(ValueKind::Pigment, std::make_shared<scene::Pigment>(CompletePigment(st)));
}

// ------------------------------------------------------------------------------ image_map

/// image_map { [png|jpeg|tiff|exr|ppm|tga|gif|sys] "file" [map_type N] [interpolate N]
///             [once] }
///   format       image format; guessed from the file extension when omitted
///   "file"       found like an #include: the scene's folder, -L folders, the stdlib
///   map_type N   0 planar (default), 1 spherical, 2 cylindrical, 5 torus
///   interpolate  0 none, 2 bilinear, 4 normalized distance
///   once         no tiling
class ImageMapState : public BlockState {
  public:
    using BlockState::BlockState;
    bool TakeValue(Interp&, Stream&, Token& t) override {
        if (!t.value.Is(ValueKind::String) || !image.path.empty()) return false;
        image.path = t.value.AsString();
        pathRange = t.range;
        return true;
    }
    scene::ImageMap image;
    support::SourceRange pathRange;
};

/// image_map's format keywords, with the file extensions that imply each when the keyword is
/// left out ("sys", the system's default format, has none).
struct ImageFormatInfo {
    std::string_view name;
    std::string_view extensions[2];
    std::string_view doc = "image format";
};
constexpr ImageFormatInfo kImageFormats[] = {
    {"png", {".png"}},           {"jpeg", {".jpg", ".jpeg"}},
    {"tiff", {".tif", ".tiff"}}, {"exr", {".exr"}},
    {"ppm", {".ppm"}},           {"tga", {".tga"}},
    {"gif", {".gif"}},           {"sys", {}, "image format (the system's default)"},
};

void ImageFormat(Interp& in, Stream&, BlockState& st, const Token& kw) {
    static_cast<ImageMapState&>(st).image.format = std::string(kw.name);
}

void MapType(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "the map_type (0, 1, 2 or 5)", &at);
    int type = static_cast<int>(v);
    if (type != 0 && type != 1 && type != 2 && type != 5)
        in.Fail(at, fmt::format("map_type {} is not one of 0 (planar), 1 (spherical), "
                                "2 (cylindrical), 5 (torus)",
                                v));
    static_cast<ImageMapState&>(st).image.mapType = type;
}

void Interpolate(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "the interpolate mode (0, 2 or 4)", &at);
    int mode = static_cast<int>(v);
    if (mode != 0 && mode != 2 && mode != 4)
        in.Fail(at, fmt::format("interpolate {} is not one of 0, 2 (bilinear), 4 (normalized)", v));
    static_cast<ImageMapState&>(st).image.interpolate = mode;
}

void Once(Interp&, Stream&, BlockState& st, const Token&) {
    static_cast<ImageMapState&>(st).image.once = true;
}

// filter all F | transmit all F: the same amount for every pixel (palette entries: no)
void ImageAll(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    const Token& next = s.Peek();
    if (!next.IsKeyword("all"))
        in.Fail(next.kind == Token::Kind::End ? s.EndRange() : next.range,
                fmt::format("expected 'all' after '{}' (per-palette-entry values are not "
                            "supported), found {}",
                            kw.name, Describe(next)));
    s.Take();
    double v = ReadFloat(in, s, fmt::format("the {} amount (a float)", kw.name));
    scene::ImageMap& im = static_cast<ImageMapState&>(st).image;
    (kw.name == "filter" ? im.filterAll : im.transmitAll) = v;
}

Value BuildImageMap(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    ImageMapState st(ctx::ImageMap, block);
    ReadBody(in, s, st);
    scene::ImageMap& im = st.image;
    im.range = block.range;
    if (im.path.empty()) in.Fail(block.range, "image_map needs a file name");
    if (im.format.empty()) {
        std::string ext = fs::path(im.path).extension().string();
        for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        for (const ImageFormatInfo& format : kImageFormats)
            for (std::string_view e : format.extensions)
                if (!e.empty() && ext == e) im.format = format.name;
        if (im.format.empty())
            in.Fail(st.pathRange, fmt::format("cannot tell the image format of '{}'; write it "
                                              "before the name (png, jpeg, tiff, exr...)",
                                              im.path));
    }
    im.resolvedPath = FindDataFile(in, im.path, st.pathRange);
    if (im.resolvedPath.empty())
        in.Fail(st.pathRange, fmt::format("cannot find image file '{}'", im.path));
    return Value::Block(ValueKind::ImageMap, std::make_shared<scene::ImageMap>(std::move(im)));
}

// ------------------------------------------------------------------------------ reflection

/// reflection { [colour Cmin [,] [colour Cmax]]
///              [fresnel [on|off|schlick|polarized|s|p|schlick_naive]]
///              [falloff F] [exponent F] [metallic [F]] }
///   Cmin, Cmax   reflection at normal and grazing incidence; one colour means both
///   fresnel      reflection follows the Fresnel equations with the interior's ior;
///                without a second colour the minimum becomes 0 (POV-Ray's rule);
///                schlick / polarized / s / p / schlick_naive choose snell's teaching
///                variants (s, p: one polarisation only; schlick_naive: no TIR handling)
///   falloff F    exponent of the (1 - cos) blend between Cmin and Cmax (default 1)
///   exponent F   reflection = reflection^(1/F) (default 1)
///   metallic F   tints the reflection by the pigment (default amount 1)
class ReflectionState : public BlockState {
  public:
    using BlockState::BlockState;
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        if (!IsColourToken(t) || colours == 2) return false;
        glm::dvec3 c =
            Convert(in, t.value, ArgType::Colour, t.range, "a reflection colour").AsColour().rgb;
        (colours == 0 ? value.reflection.min : value.reflection.max) = c;
        ++colours;
        return true;
    }
    ReflectionValue value;
    int colours = 0;
};

/// `fresnel [on|off|schlick|polarized|s|p|schlick_naive]`: returns whether it is on and sets
/// *mode. The mode words are snell extensions; a declared identifier of the same name (`s`,
/// `p`) is read as POV-Ray reads it, as the on/off value.
bool ReadFresnel(Interp& in, Stream& s, std::optional<scene::FresnelMode>* mode) {
    static constexpr struct {
        std::string_view word;
        scene::FresnelMode mode;
        std::string_view extension;
    } kModes[] = {
        {"schlick", scene::FresnelMode::Schlick, "fresnel schlick"},
        {"polarized", scene::FresnelMode::Polarized, "fresnel polarized"},
        {"s", scene::FresnelMode::S, "fresnel s"},
        {"p", scene::FresnelMode::P, "fresnel p"},
        {"schlick_naive", scene::FresnelMode::SchlickNaive, "fresnel schlick_naive"},
    };
    const Token& next = s.Peek();
    for (const auto& m : kModes) {
        if (!next.IsKeyword(m.word)) continue;
        s.Take();
        *mode = m.mode;
        in.UseExtension(m.extension);
        return true;
    }
    return OptionalBool(in, s);
}

void ReflectionFresnel(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    auto& r = static_cast<ReflectionState&>(st);
    r.value.reflection.fresnel = ReadFresnel(in, s, &r.value.mode);
    r.value.reflection.fresnelRange =
        r.value.reflection.fresnel ? kw.range : support::SourceRange{};
}

void Falloff(Interp& in, Stream& s, BlockState& st, const Token&) {
    static_cast<ReflectionState&>(st).value.reflection.falloff =
        ReadFloat(in, s, "the reflection falloff (a float)");
}

void ReflectionMetallic(Interp& in, Stream& s, BlockState& st, const Token&) {
    static_cast<ReflectionState&>(st).value.reflection.metallic =
        OptionalFloat(in, s).value_or(1.0);
}

Value BuildReflection(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    ReflectionState st(ctx::Reflection, block);
    ReadBody(in, s, st);
    scene::Reflection& r = st.value.reflection;
    if (st.colours == 1) {
        r.max = r.min;
        if (r.fresnel) r.min = glm::dvec3(0.0);
    }
    return Value::Block(ValueKind::Reflection,
                        std::make_shared<ReflectionValue>(std::move(st.value)));
}

// ------------------------------------------------------------------------------ finish

/// finish { [Ident] [ambient C] [emission C] [diffuse [albedo] F] [brilliance F]
///          [phong [albedo] F] [phong_size F] [specular [albedo] F] [roughness F]
///          [metallic [F]] [reflection C | reflection { ... }] [reflection_exponent F]
///          [conserve_energy [bool]] [ior F]
///          [fresnel [on|off|schlick|polarized|s|p|schlick_naive]] }
///   ambient C      light the surface gives without any light source (default 0.1)
///   diffuse F      Lambertian reflection of light sources (default 0.6)
///   brilliance F   exponent on the diffuse cosine (default 1)
///   phong F, phong_size F         Phong highlight and its tightness (0, 40)
///   specular F, roughness F       Blinn highlight and its roughness (0, 0.05)
///   metallic [F]   highlights take the pigment's colour
///   reflection     old form `reflection C` (constant) or the block form
///   ior F          POV-Ray moves it to the object's interior (deprecated there, kept here)
///   fresnel        snell extension: Fresnel reflection from 0 to 1 (with the ior above)
class FinishState : public BlockState {
  public:
    FinishState(const grammar::Expr& block, const BlockState* context)
        : BlockState(ctx::Finish, block) {
        if (context && context->CurrentFinish()) value.finish = *context->CurrentFinish();
        value.finish.range = block.range;
    }
    bool TakeValue(Interp&, Stream&, Token& t) override {
        if (t.value.Is(ValueKind::Finish)) {
            value = t.value.Payload<FinishValue>();
            value.finish.range = block.range;
            return true;
        }
        if (t.value.Is(ValueKind::Reflection)) {
            SetReflection(t.value.Payload<ReflectionValue>());
            return true;
        }
        return false;
    }
    void SetReflection(const ReflectionValue& r) {
        value.finish.reflection = r.reflection;
        if (r.mode) value.finish.fresnelMode = *r.mode;
    }
    FinishValue value;
    support::SourceRange phongSizeAt, roughnessAt;
    bool fresnelShorthand = false;
    support::SourceRange fresnelAt;
    std::optional<scene::FresnelMode> fresnelMode;
};

/// `[albedo] F`: POV-Ray 3.7's albedo form rescales the amount for energy conservation,
/// which snell does not; it warns and uses the amount as given.
double ReadAmount(Interp& in, Stream& s, const Token& kw, std::string_view what) {
    if (s.Peek().IsKeyword("albedo")) {
        Token a = s.Take();
        in.Warn(a.range, fmt::format("'{} albedo' is not supported by snell; the amount is used "
                                     "as a plain '{}'",
                                     kw.name, kw.name));
    }
    return ReadFloat(in, s, what);
}

FinishValue& Fin(BlockState& st) { return static_cast<FinishState&>(st).value; }

void Ambient(Interp& in, Stream& s, BlockState& st, const Token&) {
    Fin(st).finish.ambient = ReadColour(in, s, "the ambient colour (a float or colour)").rgb;
}
void Emission(Interp& in, Stream& s, BlockState& st, const Token&) {
    Fin(st).finish.emission = ReadColour(in, s, "the emission colour (a float or colour)").rgb;
}
void Diffuse(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Fin(st).finish.diffuse = ReadAmount(in, s, kw, "the diffuse amount (a float)");
    if (s.Peek().IsValue(ValueKind::Float)) {
        // POV-Ray 3.7's optional second value: light through thin surfaces (backside).
        Token t = s.Take();
        in.Warn(t.range,
                "the second 'diffuse' value (backside illumination) is not supported "
                "by snell; ignored");
    }
}
void Brilliance(Interp& in, Stream& s, BlockState& st, const Token&) {
    Fin(st).finish.brilliance = ReadFloat(in, s, "the brilliance (a float)");
}
void Phong(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Fin(st).finish.phong = ReadAmount(in, s, kw, "the phong amount (a float)");
}
void PhongSize(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Fin(st).finish.phongSize = ReadFloat(in, s, "the phong_size (a float)");
    static_cast<FinishState&>(st).phongSizeAt = kw.range;
}
void Specular(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Fin(st).finish.specular = ReadAmount(in, s, kw, "the specular amount (a float)");
}
void Roughness(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Fin(st).finish.roughness = ReadPositive(in, s, "the roughness");
    static_cast<FinishState&>(st).roughnessAt = kw.range;
}
void FinishMetallic(Interp& in, Stream& s, BlockState& st, const Token&) {
    Fin(st).finish.metallic = OptionalFloat(in, s).value_or(1.0);
}
// reflection C (the old form; the block form arrives as a value)
void ReflectionAmount(Interp& in, Stream& s, BlockState& st, const Token&) {
    glm::dvec3 c = ReadColour(in, s, "the reflection amount (a float or colour)").rgb;
    ReflectionValue r;
    r.reflection.min = r.reflection.max = c;
    static_cast<FinishState&>(st).SetReflection(r);
}
// exponent F in reflection { }; reflection_exponent F, its old form, in finish { }
void ReflectionExponent(Interp& in, Stream& s, BlockState& st, const Token&) {
    scene::Reflection& r = st.where == ctx::Finish
                               ? Fin(st).finish.reflection
                               : static_cast<ReflectionState&>(st).value.reflection;
    r.exponent = ReadPositive(in, s, "the reflection exponent");
}
void ConserveEnergy(Interp& in, Stream& s, BlockState& st, const Token&) {
    Fin(st).finish.conserveEnergy = OptionalBool(in, s);
}
void FinishIor(Interp& in, Stream& s, BlockState& st, const Token&) {
    Fin(st).ior = ReadPositive(in, s, "the index of refraction");
}
// fresnel [on|off|schlick|polarized|s|p|schlick_naive]   (snell extension inside finish)
void FinishFresnel(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    auto& f = static_cast<FinishState&>(st);
    std::optional<scene::FresnelMode> mode;
    bool on = ReadFresnel(in, s, &mode);
    f.fresnelShorthand = on;
    f.fresnelAt = kw.range;
    if (mode) f.fresnelMode = mode;
    in.UseExtension("finish fresnel");
}
void IgnoredFinishItem(Interp& in, Stream& s, BlockState&, const Token& kw) {
    SkipArguments(s);
    WarnUnsupported(in, kw, "ignored");
}

Value BuildFinish(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    FinishState st(block, context);
    ReadBody(in, s, st);
    scene::Finish& f = st.value.finish;
    if (st.fresnelShorthand) {
        scene::Reflection& r = f.reflection;
        if (r.max == glm::dvec3(0.0) && r.min == glm::dvec3(0.0)) r.max = glm::dvec3(1.0);
        r.min = glm::dvec3(0.0);
        r.fresnel = true;
        r.fresnelRange = st.fresnelAt;
        if (st.fresnelMode) f.fresnelMode = *st.fresnelMode;
    }
    if (st.phongSizeAt.IsValid() && f.phong == 0)
        in.Warn(st.phongSizeAt, "'phong_size' has no effect without 'phong'");
    if (st.roughnessAt.IsValid() && f.specular == 0)
        in.Warn(st.roughnessAt, "'roughness' has no effect without 'specular'");
    return Value::Block(ValueKind::Finish, std::make_shared<FinishValue>(std::move(st.value)));
}

// ------------------------------------------------------------------------------ interior

/// interior { [Ident] [ior F] [dispersion F] [fade_distance F] [fade_power F] }
///   ior F            index of refraction (default 1: no refraction)
///   dispersion F     kept in the scene; the renderer may ignore it
///   fade_distance F, fade_power F   attenuation inside (kept; the renderer may ignore it)
///   caustics, fade_colour, dispersion_samples, media: POV-Ray extras, ignored with a warning
class InteriorState : public BlockState {
  public:
    InteriorState(const grammar::Expr& block, const BlockState* context)
        : BlockState(ctx::Interior, block) {
        if (context && context->CurrentInterior()) interior = *context->CurrentInterior();
        interior.range = block.range;
    }
    bool TakeValue(Interp&, Stream&, Token& t) override {
        if (!t.value.Is(ValueKind::Interior)) return false;
        interior = t.value.Payload<scene::Interior>();
        interior.range = block.range;
        return true;
    }
    scene::Interior interior;
};

scene::Interior& Int(BlockState& st) { return static_cast<InteriorState&>(st).interior; }

void InteriorIor(Interp& in, Stream& s, BlockState& st, const Token&) {
    Int(st).ior = ReadPositive(in, s, "the index of refraction");
}
void Dispersion(Interp& in, Stream& s, BlockState& st, const Token&) {
    Int(st).dispersion = ReadFloat(in, s, "the dispersion (a float)");
}
void FadeDistance(Interp& in, Stream& s, BlockState& st, const Token&) {
    Int(st).fadeDistance = ReadFloat(in, s, "the fade_distance (a float)");
}
void FadePower(Interp& in, Stream& s, BlockState& st, const Token&) {
    Int(st).fadePower = ReadFloat(in, s, "the fade_power (a float)");
}

Value BuildInterior(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    InteriorState st(block, context);
    ReadBody(in, s, st);
    return Value::Block(ValueKind::Interior,
                        std::make_shared<scene::Interior>(std::move(st.interior)));
}

// ------------------------------------------------------------------------------ texture

/// texture { [Ident] [pigment { }] [finish { }] [normal { }] [modifiers] }
/// texture { pattern texture_map { [V texture body] ... } [pattern modifiers] [modifiers] }
/// texture { checker|brick|hexagon texture { } texture { } ... [modifiers] }
/// texture { tiles texture { } tile2 texture { } }
///   Ident        a declared texture to start from (a layered one too)
///   texture_map  a patterned texture: each entry is shaded in full and the colours blended
///   modifiers    translate rotate scale matrix transform: move the whole texture
class TextureState : public PatternBlock {
  public:
    /// POV-Ray starts every texture { } from the default texture (`#default` included).
    TextureState(const grammar::Expr& block, const scene::Texture* defaults)
        : PatternBlock(ctx::Texture, block) {
        if (defaults) value.texture = *defaults;
        value.texture.range = block.range;
    }
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        value.texture.objectFromTexture = t * value.texture.objectFromTexture;
    }
    void StartPattern(scene::PatternKind kind) override {
        pattern.kind = kind;
        has = true;
    }
    bool HasPattern() const override { return has; }
    bool TakeListEntry(Interp&, Stream& s, int index) override {
        if (!s.Peek().IsValue(ValueKind::Texture)) return false;
        Token t = s.Take();
        list[static_cast<std::size_t>(index)] =
            std::make_shared<const scene::Texture>(t.value.Payload<TextureValue>().texture);
        return true;
    }
    /// The plain texture that pigment, finish and normal items edit: the top layer of a
    /// layered texture (copied once), else the texture itself.
    scene::Texture& Plain() {
        auto& layers = value.texture.layers;
        if (layers.empty()) return value.texture;
        if (!topCopied) {
            layers.back() = std::make_shared<scene::Texture>(*layers.back());
            topCopied = true;
        }
        return const_cast<scene::Texture&>(*layers.back());
    }
    const scene::Texture& Plain() const {
        const auto& layers = value.texture.layers;
        return layers.empty() ? value.texture : *layers.back();
    }
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        switch (t.value.Kind()) {
            case ValueKind::Texture:
                value = t.value.Payload<TextureValue>();
                value.texture.range = block.range;
                topCopied = false;
                return true;
            case ValueKind::TextureMap:
                map = t.value.Payload<TextureMapValue>().entries;
                hasMap = true;
                return true;
            case ValueKind::Pigment:
                Plain().pigment = t.value.Payload<scene::Pigment>();
                return true;
            case ValueKind::Finish: {
                const FinishValue& f = t.value.Payload<FinishValue>();
                Plain().finish = f.finish;
                if (f.ior) value.finishIor = f.ior;
                return true;
            }
            case ValueKind::Normal:
                Plain().normal = TextureNormalOf(t.value.Payload<NormalValue>());
                return true;
            default:
                return false;
        }
    }
    const scene::Pigment* CurrentPigment() const override { return &Plain().pigment; }
    const scene::Finish* CurrentFinish() const override { return &Plain().finish; }
    const scene::Normal* CurrentNormal() const override { return Plain().normal.get(); }
    scene::Transform PigmentPlacement() const override { return value.texture.objectFromTexture; }
    TextureValue value;
    std::array<std::shared_ptr<const scene::Texture>, 3> list{};
    std::vector<scene::TextureMapEntry> map;
    bool has = false, hasMap = false, topCopied = false;
};

/// A block pattern's texture that was not given: the default texture.
std::shared_ptr<const scene::Texture> DefaultEntry(Interp& in) {
    return in.defaultTexture ? in.defaultTexture : scene::DefaultTexture();
}

/// The texture a finished body describes (a patterned one gets its entries).
TextureValue CompleteTexture(Interp& in, TextureState& st) {
    scene::Texture& t = st.value.texture;
    if (st.patternModifiers && !st.has)
        in.Warn(st.block.range, "pattern modifiers in a texture without a pattern have no effect");
    if (!st.has) return std::move(st.value);
    t.pattern = std::make_shared<const scene::Pattern>(st.pattern);
    t.layers.clear();
    t.map.clear();
    if (IsBlockPattern(st.pattern.kind)) {
        for (int i = 0; i < st.listCount; ++i) {
            auto e = st.list[static_cast<std::size_t>(i)];
            if (!e) e = DefaultEntry(in);
            t.map.push_back({static_cast<double>(i), std::move(e)});
        }
    } else if (st.hasMap) {
        t.map = st.map;
    } else {
        in.Fail(st.block.range, fmt::format("a texture with the '{}' pattern needs a texture_map",
                                            scene::PatternKindName(st.pattern.kind)));
    }
    return std::move(st.value);
}

Value BuildTexture(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    TextureState st(block, in.defaultTexture.get());
    ReadBody(in, s, st);
    return Value::Block(ValueKind::Texture,
                        std::make_shared<TextureValue>(CompleteTexture(in, st)));
}

/// tiles { texture { } tile2 texture { } }: the old form of a checker of two textures (a
/// texture value, so the enclosing texture { } becomes this patterned texture).
class TilesState : public BlockState {
  public:
    using BlockState::BlockState;
    bool TakeValue(Interp&, Stream&, Token& t) override {
        if (!t.value.Is(ValueKind::Texture)) return false;
        // POV-Ray puts the first texture where checker puts its second one (measured).
        tiles[second ? 0 : 1] =
            std::make_shared<const scene::Texture>(t.value.Payload<TextureValue>().texture);
        return true;
    }
    std::array<std::shared_ptr<const scene::Texture>, 2> tiles{};
    bool second = false;
};

void Tile2(Interp&, Stream&, BlockState& st, const Token&) {
    static_cast<TilesState&>(st).second = true;
}

Value BuildTiles(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    TilesState st(ctx::Tiles, block);
    ReadBody(in, s, st);
    auto value = std::make_shared<TextureValue>();
    scene::Texture& t = value->texture;
    t.range = block.range;
    auto pattern = std::make_shared<scene::Pattern>();
    pattern->kind = scene::PatternKind::Checker;
    t.pattern = std::move(pattern);
    for (std::size_t i = 0; i < 2; ++i) {
        auto e = st.tiles[i];
        if (!e) e = DefaultEntry(in);
        t.map.push_back({static_cast<double>(i), std::move(e)});
    }
    return Value::Block(ValueKind::Texture, std::move(value));
}

// ------------------------------------------------------------------------------ maps

/// pigment_map { [Ident] [V pigment body] ... } and texture_map { [Ident] [V texture body] }:
/// each entry's body is read as the inside of a pigment { } or texture { } block (from the
/// default one). Entries come in increasing order; between two, both are evaluated and
/// blended.
scene::Normal ReadNormalEntry(Interp& in, Stream& s, const grammar::Expr& entry);

class BodyMapState : public BlockState {
  public:
    BodyMapState(const grammar::Expr& block, ValueKind kind) : BlockState(0, block), kind(kind) {}
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        if (t.value.Is(ValueKind::PigmentMap) && kind == ValueKind::PigmentMap) {
            pigments = t.value.Payload<scene::PigmentMap>();
            return true;
        }
        if (t.value.Is(ValueKind::TextureMap) && kind == ValueKind::TextureMap) {
            textures = t.value.Payload<TextureMapValue>();
            return true;
        }
        if (t.value.Is(ValueKind::NormalMap) && kind == ValueKind::NormalMap) {
            normals = t.value.Payload<scene::NormalMap>();
            return true;
        }
        if (!t.source || t.source->kind != grammar::Expr::Kind::Entry) return false;
        const grammar::Expr& entry = *t.source;
        Stream es(in, grammar::Tok::RBracket, entry.range);
        es.SetEndRange(EntryEndRange(entry));
        // An entry may leave out its value under `average` (a weight, 1 by default).
        double v = es.Peek().IsValue(ValueKind::Float)
                       ? ReadFloat(in, es, "the entry's value (a float)")
                       : 1.0;
        if (kind == ValueKind::PigmentMap) {
            PigmentState ps(entry, nullptr);
            ReadBody(in, es, ps);
            pigments.entries.push_back({v, CompletePigment(ps)});
        } else if (kind == ValueKind::NormalMap) {
            normals.entries.push_back({v, ReadNormalEntry(in, es, entry)});
        } else {
            TextureState ts(entry, in.defaultTexture.get());
            ReadBody(in, es, ts);
            textures.entries.push_back(
                {v, std::make_shared<const scene::Texture>(CompleteTexture(in, ts).texture)});
        }
        if (pigments.entries.size() > 256 || textures.entries.size() > 256 ||
            normals.entries.size() > 256)
            in.Fail(entry.range, fmt::format("a {} has at most 256 entries", KindName(kind)));
        return true;
    }
    ValueKind kind;
    scene::PigmentMap pigments;
    scene::NormalMap normals;
    TextureMapValue textures;
};

template <class Entries>
void SortEntries(Interp& in, const grammar::Expr& block, Entries& e) {
    auto less = [](const auto& a, const auto& b) { return a.value < b.value; };
    if (std::is_sorted(e.begin(), e.end(), less)) return;
    in.Warn(block.range, fmt::format("{} entries are not in increasing order; sorted", block.text));
    std::stable_sort(e.begin(), e.end(), less);
}

Value BuildBodyMap(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    bool pigment = block.text == "pigment_map";
    bool normal = block.text == "normal_map";
    BodyMapState st(block, pigment  ? ValueKind::PigmentMap
                           : normal ? ValueKind::NormalMap
                                    : ValueKind::TextureMap);
    ReadBody(in, s, st);
    if (normal) {
        SortEntries(in, block, st.normals.entries);
        return Value::Block(ValueKind::NormalMap,
                            std::make_shared<scene::NormalMap>(std::move(st.normals)));
    }
    if (pigment) {
        SortEntries(in, block, st.pigments.entries);
        return Value::Block(ValueKind::PigmentMap,
                            std::make_shared<scene::PigmentMap>(std::move(st.pigments)));
    }
    SortEntries(in, block, st.textures.entries);
    return Value::Block(ValueKind::TextureMap,
                        std::make_shared<TextureMapValue>(std::move(st.textures)));
}

// ------------------------------------------------------------------------------ normal

/// normal { [Ident] [pattern [amount]] [bump_size F] [accuracy F] [slope_map { }]
///          [pattern modifiers] [transforms] }
///   pattern     bumps, dents, ripples, waves, wrinkles (bump formulas of their own) or any
///               other pattern (its value is a height field; slope_map shapes it)
///   amount      the bump size (0.5); bump_size F sets it too
///   accuracy F  the sampling distance of a height field's gradient (0.02)
/// A pattern or map snell does not render makes the normal smooth, with a warning.
class NormalState : public PatternBlock {
  public:
    NormalState(const grammar::Expr& block, const BlockState* context)
        : PatternBlock(ctx::Normal, block) {
        if (context && context->CurrentNormal()) From(*context->CurrentNormal());
        if (context) placement = context->PigmentPlacement();
        normal.range = block.range;
    }
    void From(const scene::Normal& n) {
        normal = n;
        if (n.pattern) {
            pattern = *n.pattern;
            has = true;
        }
    }
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        local = t * local;
    }
    void StartPattern(scene::PatternKind kind) override {
        pattern.kind = kind;
        has = true;
    }
    bool HasPattern() const override { return has; }
    bool TakeListEntry(Interp&, Stream& s, int index) override {
        if (!s.Peek().IsValue(ValueKind::Normal)) return false;
        Token t = s.Take();
        list[static_cast<std::size_t>(index)] = t.value.Payload<NormalValue>().normal;
        listNormals = true;
        return true;
    }
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        switch (t.value.Kind()) {
            case ValueKind::NormalMap:
                normal.normalMap =
                    std::make_shared<const scene::NormalMap>(t.value.Payload<scene::NormalMap>());
                return true;
            case ValueKind::Normal: {
                const NormalValue& v = t.value.Payload<NormalValue>();
                if (v.unsupported) smooth = true;
                From(v.normal);
                normal.range = block.range;
                return true;
            }
            case ValueKind::SlopeMap:
                normal.slopeMap = t.value.Payload<SlopeMapValue>().entries;
                return true;
            case ValueKind::Float:
                normal.amount = t.value.AsFloat();
                return true;
            default:
                // Inside a smooth (unsupported) normal, whatever belongs to the unknown
                // construct is dropped with it.
                return smooth;
        }
    }
    scene::Normal normal;
    scene::Transform placement, local;
    std::array<scene::Normal, 3> list{};
    bool listNormals = false;
    bool has = false;
    bool smooth = false;  ///< something snell does not render: no perturbation
};

// bump_size F
void BumpSize(Interp& in, Stream& s, BlockState& st, const Token&) {
    static_cast<NormalState&>(st).normal.amount = ReadFloat(in, s, "the bump_size (a float)");
}
// accuracy F
void Accuracy(Interp& in, Stream& s, BlockState& st, const Token&) {
    static_cast<NormalState&>(st).normal.accuracy = ReadPositive(in, s, "the accuracy");
}
// no_bump_scale [bool]
void NoBumpScale(Interp& in, Stream& s, BlockState&, const Token& kw) {
    OptionalBool(in, s);
    WarnUnsupported(in, kw, "ignored (bumps scale with the normal)");
}
// A pattern snell does not render inside a normal: the surface stays smooth.
void UnsupportedNormalPattern(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    auto& n = static_cast<NormalState&>(st);
    if (!n.smooth)
        in.Warn(kw.range, fmt::format("the '{}' normal pattern is not supported by snell; the "
                                      "surface stays smooth",
                                      kw.name));
    n.smooth = true;
}

NormalValue CompleteNormal(NormalState& st) {
    NormalValue v;
    v.normal = st.normal;
    v.unsupported = st.smooth;
    if (st.has && !st.smooth) {
        scene::Transform local = st.placement.IsIdentity()
                                     ? st.local
                                     : st.placement.Inverted() * st.local * st.placement;
        v.normal.textureFromNormal = local * v.normal.textureFromNormal;
        v.normal.pattern = std::make_shared<const scene::Pattern>(st.pattern);
        if (IsBlockPattern(st.pattern.kind) && st.listNormals) {
            auto map = std::make_shared<scene::NormalMap>();
            for (int i = 0; i < st.listCount; ++i)
                map->entries.push_back({static_cast<double>(i), st.list[static_cast<std::size_t>(i)]});
            v.normal.normalMap = std::move(map);
        }
    } else {
        v.normal.pattern.reset();
        v.normal.normalMap.reset();
    }
    return v;
}

Value BuildNormal(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    NormalState st(block, context);
    ReadBody(in, s, st);
    return Value::Block(ValueKind::Normal, std::make_shared<NormalValue>(CompleteNormal(st)));
}

scene::Normal ReadNormalEntry(Interp& in, Stream& s, const grammar::Expr& entry) {
    NormalState st(entry, nullptr);
    ReadBody(in, s, st);
    return CompleteNormal(st).normal;
}

/// bump_map { }: not rendered; the normal it is in stays smooth.
Value BuildUnsupportedNormalBlock(Interp& in, Stream&, const grammar::Expr& block,
                                  const BlockState*) {
    in.Warn(block.nameRange.IsValid() ? block.nameRange : block.range,
            fmt::format("'{}' is not supported by snell; the surface stays smooth", block.text));
    NormalValue v;
    v.unsupported = true;
    return Value::Block(ValueKind::Normal, std::make_shared<NormalValue>(std::move(v)));
}

// ------------------------------------------------------------------------------ material

/// material { [Ident] [texture { }] [interior { }] [modifiers] }
class MaterialState : public BlockState {
  public:
    using BlockState::BlockState;
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        if (!value.texture) value.texture = std::make_shared<TextureValue>();
        auto tex = std::make_shared<TextureValue>(*value.texture);
        tex->texture.objectFromTexture = t * tex->texture.objectFromTexture;
        value.texture = std::move(tex);
    }
    bool TakeValue(Interp&, Stream&, Token& t) override {
        switch (t.value.Kind()) {
            case ValueKind::Material:
                value = t.value.Payload<MaterialValue>();
                return true;
            case ValueKind::Texture:
                value.texture = std::make_shared<TextureValue>(t.value.Payload<TextureValue>());
                return true;
            case ValueKind::Interior:
                value.interior =
                    std::make_shared<scene::Interior>(t.value.Payload<scene::Interior>());
                return true;
            default:
                return false;
        }
    }
    MaterialValue value;
};

Value BuildMaterial(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    MaterialState st(ctx::Material, block);
    ReadBody(in, s, st);
    return Value::Block(ValueKind::Material, std::make_shared<MaterialValue>(std::move(st.value)));
}

// ------------------------------------------------------------------------------ the table

constexpr CtxSet kPig = ctx::Pigment;
constexpr CtxSet kFin = ctx::Finish;
constexpr CtxSet kRef = ctx::Reflection;
constexpr CtxSet kInt = ctx::Interior;
constexpr CtxSet kImg = ctx::ImageMap;

const KeywordInfo kMaterialKeywords[] = {
    {"texture", 0, nullptr, BuildTexture, "texture { [Ident] pigment finish normal modifiers }",
     "surface appearance: pigment, finish and normal"},
    {"pigment", 0, nullptr, BuildPigment, "pigment { [Ident] colour | checker | image_map }",
     "surface colour or pattern"},
    {"finish", 0, nullptr, BuildFinish, "finish { [Ident] ambient diffuse phong ... }",
     "how the surface reflects light"},
    {"reflection", 0, nullptr, BuildReflection,
     "reflection { Cmin [, Cmax] fresnel falloff exponent metallic }",
     "mirror reflection, constant, angle-dependent or Fresnel"},
    {"interior", 0, nullptr, BuildInterior, "interior { [Ident] ior ... }",
     "what is inside a solid: index of refraction"},
    {"normal", 0, nullptr, BuildNormal, "normal { pattern [amount] bump_size slope_map }",
     "bumps: perturbs the surface normal by a pattern"},
    {"normal_map", 0, nullptr, BuildBodyMap, "normal_map { [value normal body] ... }",
     "the normals of a pattern's values (their perturbed normals blended)"},
    {"bump_map", 0, nullptr, BuildUnsupportedNormalBlock, "bump_map { png \"file\" }",
     "an image as bump heights (not supported: the surface stays smooth)"},
    {"bump_size", ctx::Normal, BumpSize, nullptr, "bump_size F", "depth of the bumps (0.5)"},
    {"accuracy", ctx::Normal, Accuracy, nullptr, "accuracy F",
     "sampling distance of a pattern's slope (0.02)"},
    {"no_bump_scale", ctx::Normal, NoBumpScale, nullptr, "no_bump_scale [bool]",
     "bumps keep their depth when scaled (ignored)"},
    {"material", 0, nullptr, BuildMaterial, "material { [Ident] texture interior }",
     "a texture and an interior together"},
    {"pigment_map", 0, nullptr, BuildBodyMap, "pigment_map { [value pigment body] ... }",
     "the pigments of a pattern's values"},
    {"texture_map", 0, nullptr, BuildBodyMap, "texture_map { [value texture body] ... }",
     "the textures of a pattern's values (each shaded, then blended)"},
    {"tiles", 0, nullptr, BuildTiles, "tiles { texture { } tile2 texture { } }",
     "old form of a checker of two textures"},
    {"tile2", ctx::Tiles, Tile2, nullptr, "tile2 texture { }", "the second texture of tiles"},
    {"image_map", 0, nullptr, BuildImageMap,
     "image_map { [format] \"file\" map_type interpolate once }", "an image as a pigment pattern"},

    {"quick_color", kPig, QuickColour, nullptr, "quick_color colour", "preview colour (ignored)"},
    {"quick_colour", kPig, QuickColour, nullptr, "quick_colour colour", "preview colour (ignored)"},

    {"map_type", kImg, MapType, nullptr, "map_type N",
     "0 planar, 1 spherical, 2 cylindrical, 5 torus"},
    {"interpolate", kImg, Interpolate, nullptr, "interpolate N",
     "0 none, 2 bilinear, 4 normalized"},
    {"once", kImg, Once, nullptr, "once", "the image is not repeated"},
    {"filter", kImg, ImageAll, nullptr, "filter all F", "filter amount for every pixel"},
    {"transmit", kImg, ImageAll, nullptr, "transmit all F", "transmit amount for every pixel"},

    {"ambient", kFin, Ambient, nullptr, "ambient colour", "light without any light source (0.1)"},
    {"emission", kFin, Emission, nullptr, "emission colour", "light the surface emits (0)"},
    {"diffuse", kFin, Diffuse, nullptr, "diffuse [albedo] F", "Lambertian amount (0.6)"},
    {"brilliance", kFin, Brilliance, nullptr, "brilliance F", "exponent on the diffuse cosine (1)"},
    {"phong", kFin, Phong, nullptr, "phong [albedo] F", "Phong highlight amount (0)"},
    {"phong_size", kFin, PhongSize, nullptr, "phong_size F", "Phong highlight tightness (40)"},
    {"specular", kFin, Specular, nullptr, "specular [albedo] F", "Blinn highlight amount (0)"},
    {"roughness", kFin, Roughness, nullptr, "roughness F", "Blinn highlight roughness (0.05)"},
    {"metallic", kFin, FinishMetallic, nullptr, "metallic [F]",
     "highlights take the pigment colour"},
    {"reflection", kFin, ReflectionAmount, nullptr, "reflection colour | reflection { ... }",
     "mirror reflection amount"},
    {"reflection_exponent", kFin, ReflectionExponent, nullptr, "reflection_exponent F",
     "old form of reflection { exponent }"},
    {"conserve_energy", kFin, ConserveEnergy, nullptr, "conserve_energy [bool]",
     "reflection takes light from transmission"},
    {"ior", kFin, FinishIor, nullptr, "ior F", "index of refraction, moved to the interior"},
    {"fresnel", kFin, FinishFresnel, nullptr, "fresnel [on|off|schlick|polarized|s|p|schlick_naive]",
     "snell extension: Fresnel reflection 0..1 using the interior's ior"},
    {"irid", kFin, IgnoredFinishItem, nullptr, "irid { }", "iridescence (not supported, ignored)"},
    {"crand", kFin, IgnoredFinishItem, nullptr, "crand F", "graininess (not supported, ignored)"},
    {"subsurface", kFin, IgnoredFinishItem, nullptr, "subsurface { }",
     "subsurface scattering (not supported, ignored)"},

    {"fresnel", kRef, ReflectionFresnel, nullptr, "fresnel [on|off|schlick|polarized|s|p|schlick_naive]",
     "angle-dependent reflection from the Fresnel equations"},
    {"falloff", kRef, Falloff, nullptr, "falloff F", "exponent of the min..max blend (1)"},
    {"exponent", kRef, ReflectionExponent, nullptr, "exponent F", "reflection^(1/F) (1)"},
    {"metallic", kRef, ReflectionMetallic, nullptr, "metallic [F]", "tints the reflection"},

    {"ior", kInt, InteriorIor, nullptr, "ior F", "index of refraction (1)"},
    {"dispersion", kInt, Dispersion, nullptr, "dispersion F", "ior spread over wavelengths (1)"},
    {"fade_distance", kInt, FadeDistance, nullptr, "fade_distance F", "attenuation distance"},
    {"fade_power", kInt, FadePower, nullptr, "fade_power F", "attenuation exponent"},
    {"caustics", kInt, IgnoredFinishItem, nullptr, "caustics F", "fake caustics (ignored)"},
    {"fade_color", kInt, IgnoredFinishItem, nullptr, "fade_color C",
     "attenuation colour (ignored)"},
    {"fade_colour", kInt, IgnoredFinishItem, nullptr, "fade_colour C",
     "attenuation colour (ignored)"},
    {"dispersion_samples", kInt, IgnoredFinishItem, nullptr, "dispersion_samples N", "(ignored)"},
};

}  // namespace

namespace {

/// Appends the plain layers of `t`, placed by `outer`, bottom first. False when `t` is a
/// patterned texture (POV-Ray does not accept one as a layer).
bool AppendLayers(const scene::Texture& t, const scene::Transform& outer,
                  std::vector<std::shared_ptr<const scene::Texture>>& out) {
    if (t.pattern) return false;
    if (!t.layers.empty()) {
        scene::Transform placed = outer * t.objectFromTexture;
        for (const auto& layer : t.layers)
            if (layer && !AppendLayers(*layer, placed, out)) return false;
        return true;
    }
    if (outer.IsIdentity()) {
        out.push_back(std::make_shared<const scene::Texture>(t));
    } else {
        auto copy = std::make_shared<scene::Texture>(t);
        copy->objectFromTexture = outer * t.objectFromTexture;
        out.push_back(std::move(copy));
    }
    return true;
}

}  // namespace

TextureValue LayerTextures(Interp& in, const TextureValue& bottom,
                           const scene::Transform& bottomPlacement, const TextureValue& top,
                           const scene::Transform& topPlacement, support::SourceRange at) {
    TextureValue r;
    r.texture.range = top.texture.range;
    if (!AppendLayers(bottom.texture, bottomPlacement, r.texture.layers) ||
        !AppendLayers(top.texture, topPlacement, r.texture.layers))
        in.Fail(at, "a patterned texture (texture_map, or a checker, brick or hexagon of "
                    "textures) cannot be a layer of a layered texture (POV-Ray does not accept "
                    "it either); declare the layers inside one of its entries instead");
    r.finishIor = top.finishIor ? top.finishIor : bottom.finishIor;
    return r;
}

std::shared_ptr<const scene::Normal> TextureNormalOf(const NormalValue& v) {
    if (!v.normal.pattern) return nullptr;
    return std::make_shared<const scene::Normal>(v.normal);
}

std::span<const KeywordInfo> MaterialKeywords() {
    static const std::vector<KeywordInfo> rows = [] {
        std::vector<KeywordInfo> r(std::begin(kMaterialKeywords), std::end(kMaterialKeywords));
        for (const ImageFormatInfo& f : kImageFormats)
            r.push_back({f.name, ctx::ImageMap, ImageFormat, nullptr, f.name, f.doc});
        std::span<const KeywordInfo> patterns = PatternKeywords();
        r.insert(r.end(), patterns.begin(), patterns.end());
        for (std::string_view name : kUnsupportedPatterns) {
            r.push_back({name, ctx::Pigment | ctx::Texture, UnsupportedPattern, nullptr, name,
                         "a POV-Ray pattern snell does not render (an error)"});
            r.push_back({name, ctx::Normal, UnsupportedNormalPattern, nullptr, name,
                         "a POV-Ray pattern snell does not render as a normal (smooth)"});
        }
        return r;
    }();
    return rows;
}

}  // namespace snell::interp
