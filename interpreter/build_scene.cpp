// Scene-level blocks: camera, light_source, global_settings, background, #default, and the
// POV-Ray blocks snell does not support (ignored with a warning, or refused).
#include "interpreter/build_patterns.h"
#include "interpreter/builder.h"
#include "interpreter/registry.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace snell::interp {

namespace {

// ------------------------------------------------------------------------------ camera

/// camera { [Ident] [perspective] [location <v>] [direction <v>] [right <v>] [up <v>]
///          [sky <v>] [angle F] [look_at <v>] [transforms] }
///   defaults: location <0,0,0>, direction <0,0,1>, right 1.33*x, up y, sky y
///   POV-Ray 3.5+ applies the settings in a fixed order, whatever the order written:
///     right, direction, angle (sets |direction| = 0.5*|right|/tan(angle/2)), up, sky,
///     location, look_at (re-aims direction, right and up around sky, keeping their lengths
///     and the handedness of right), then the transforms.
///   After a declared camera only transforms may follow (POV-Ray's rule).
class CameraState : public BlockState {
  public:
    using BlockState::BlockState;
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        transform = t * transform;
    }
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        if (t.value.Is(ValueKind::Camera)) {
            if (anySetting) in.Fail(t.range, "a declared camera must come first in camera { }");
            camera = t.value.Payload<scene::Camera>();
            fromDeclared = true;
            declaredAt = t.range;
            return true;
        }
        if (t.value.Is(ValueKind::Normal)) {
            in.Warn(t.range, "a camera normal is not supported by snell; ignored");
            return true;
        }
        return false;
    }
    /// Settings other than transforms cannot modify a declared camera.
    void Setting(Interp& in, const Token& kw) {
        if (fromDeclared) {
            support::Diagnostic d{support::Severity::Error,
                                  kw.range,
                                  fmt::format("only transforms may follow a declared camera, "
                                              "not '{}'",
                                              kw.name),
                                  {}};
            d.Note(declaredAt, "the declared camera");
            in.Fail(std::move(d));
        }
        anySetting = true;
    }
    scene::Camera camera;
    scene::Transform transform;
    glm::dvec3 sky{0, 1, 0};
    std::optional<glm::dvec3> right, up, lookAt;
    std::optional<double> angle;
    support::SourceRange angleAt, lookAtRange;
    bool fromDeclared = false;
    bool anySetting = false;
    std::string_view otherType;  ///< a projection snell renders as perspective
    support::SourceRange declaredAt;
};

CameraState& Cam(BlockState& st) { return static_cast<CameraState&>(st); }

void CamLocation(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    Cam(st).camera.location = ReadVector(in, s, "the camera location (a vector)");
}
void CamDirection(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    support::SourceRange at;
    glm::dvec3 d = ReadVector(in, s, "the camera direction (a vector)", &at);
    if (glm::length(d) == 0) in.Fail(at, "the camera direction is a zero vector");
    Cam(st).camera.direction = d;
}
void CamRight(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    support::SourceRange at;
    glm::dvec3 r = ReadVector(in, s, "the camera right vector (a vector)", &at);
    if (glm::length(r) == 0) in.Fail(at, "the camera right vector is a zero vector");
    Cam(st).right = r;
}
void CamUp(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    support::SourceRange at;
    glm::dvec3 u = ReadVector(in, s, "the camera up vector (a vector)", &at);
    if (glm::length(u) == 0) in.Fail(at, "the camera up vector is a zero vector");
    Cam(st).up = u;
}
void CamSky(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    support::SourceRange at;
    glm::dvec3 v = ReadVector(in, s, "the camera sky vector (a vector)", &at);
    if (glm::length(v) == 0) in.Fail(at, "the camera sky vector is a zero vector");
    Cam(st).sky = v;
}
void CamLookAt(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    Cam(st).lookAt = ReadVector(in, s, "the look_at point (a vector)", &Cam(st).lookAtRange);
}
void CamAngle(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    support::SourceRange at;
    double a = ReadFloat(in, s, "the viewing angle (a float, degrees)", &at);
    if (a < 0) in.Fail(at, "the viewing angle must not be negative");
    // Fisheye and panoramic cameras take 180 and more; they are warned about already and
    // rendered as perspective with the angle left out.
    if (!Cam(st).otherType.empty()) return;
    if (a >= 180) in.Fail(at, "the viewing angle must be smaller than 180 degrees");
    Cam(st).angle = a;
    Cam(st).angleAt = at;
}
void CamPerspective(Interp& in, Stream&, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
}
void CamOrthographic(Interp& in, Stream&, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    Cam(st).camera.orthographic = true;
}
void CamOtherType(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    Cam(st).Setting(in, kw);
    Cam(st).otherType = kw.name;
    SkipArguments(s);  // `cylinder N`
    in.Warn(kw.range, fmt::format("the '{}' camera is not supported by snell; rendered as "
                                  "perspective",
                                  kw.name));
}
void CamIgnored(Interp& in, Stream& s, BlockState&, const Token& kw) {
    SkipArguments(s);
    WarnUnsupported(in, kw, "ignored (snell has no focal blur)");
}

glm::dvec3 Safe(const glm::dvec3& v) { return glm::length(v) > 0 ? glm::normalize(v) : v; }

Value BuildCamera(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    CameraState st(ctx::Camera, block);
    // A camera with a bad setting is left out: its consistency checks would only repeat the
    // error (a misspelt `location` makes location and look_at equal).
    if (!ReadBody(in, s, st)) throw EvalError{};
    scene::Camera& c = st.camera;
    if (!st.fromDeclared) {
        if (st.right) c.right = *st.right;
        if (st.angle && *st.angle > 0) {
            // |direction| from the angle and |right|: the image spans `angle` horizontally.
            double length = 0.5 * glm::length(c.right) / std::tan(glm::radians(*st.angle) / 2.0);
            c.direction = Safe(c.direction) * length;
        }
        if (st.up) c.up = *st.up;
        if (st.lookAt) {
            double dirLength = glm::length(c.direction);
            double upLength = glm::length(c.up);
            double rightLength = glm::length(c.right);
            double handedness = glm::dot(glm::cross(c.up, c.direction), c.right);
            glm::dvec3 d = *st.lookAt - c.location;
            double scale = std::max({glm::length(c.location), glm::length(*st.lookAt), 1e-300});
            if (glm::length(d) <= 1e-14 * scale)
                in.Fail(st.lookAtRange, "the camera location and look_at point must differ");
            d = glm::normalize(d);
            glm::dvec3 r = glm::cross(st.sky, d);
            if (glm::length(r) <= 1e-12 * glm::length(st.sky)) {
                in.Warn(st.lookAtRange,
                        "the look_at direction is parallel to the sky vector; "
                        "keeping the right vector given");
                r = c.right;
            }
            r = Safe(r);
            c.up = glm::cross(d, r) * upLength;
            c.direction = d * dirLength;
            c.right = r * (handedness > 0 ? rightLength : -rightLength);
        }
        if (c.orthographic && (st.angle || (!st.right && !st.up))) {
            // POV-Ray (measured): with an angle, or with the default right and up, the
            // orthographic view covers what the perspective one shows at the look_at distance.
            double dist = st.lookAt ? glm::length(*st.lookAt - c.location) : glm::length(c.direction);
            double k = dist / glm::length(c.direction);
            c.right *= k;
            c.up *= k;
        }
    }
    c.location = st.transform.ApplyPoint(c.location);
    c.direction = st.transform.ApplyVector(c.direction);
    c.right = st.transform.ApplyVector(c.right);
    c.up = st.transform.ApplyVector(c.up);
    c.range = block.range;
    auto perpendicular = [](const glm::dvec3& a, const glm::dvec3& b) {
        return std::fabs(glm::dot(a, b)) <= 1e-10 * glm::length(a) * glm::length(b);
    };
    if (!perpendicular(c.right, c.up) || !perpendicular(c.right, c.direction) ||
        !perpendicular(c.up, c.direction))
        in.Warn(block.nameRange.IsValid() ? block.nameRange : block.range,
                "the camera vectors are not perpendicular (the image is sheared); a look_at "
                "re-aims them");
    return Value::Block(ValueKind::Camera, std::make_shared<scene::Camera>(c));
}

// ------------------------------------------------------------------------------ light

/// light_source { <position>, colour [shadowless] [spotlight] [parallel] [point_at <v>]
///                [radius F] [falloff F] [tightness F] [fade_distance F] [fade_power F]
///                [transforms] }   or  { Ident [modifiers] }
///   spotlight   intensity cos^tightness times a cubic from 1 inside `radius` degrees to 0 at
///               `falloff` degrees around point_at (30, 45, 0)
///   parallel    light along location - point_at everywhere, shadow rays to infinity
///   fade_*      intensity 2 / (1 + (d / fade_distance)^fade_power)
///   cylinder, area_light and their settings are accepted and the light is treated as a
///   point light, with a warning.
class LightState : public BlockState {
  public:
    using BlockState::BlockState;
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        light.position = t.ApplyPoint(light.position);
        light.pointAt = t.ApplyPoint(light.pointAt);
    }
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        if (t.value.Is(ValueKind::Object)) {
            in.Warn(t.range,
                    "objects inside a light_source (looks_like) are not supported by "
                    "snell; ignored");
            return true;
        }
        return false;
    }
    scene::Light light;
};

void Shadowless(Interp&, Stream&, BlockState& st, const Token&) {
    static_cast<LightState&>(st).light.shadowless = true;
}
void LightNoShadow(Interp& in, Stream&, BlockState&, const Token& kw) {
    in.Warn(kw.range,
            "'no_shadow' has no effect on a light source; 'shadowless' makes it cast "
            "no shadows");
}
void LightType(Interp& in, Stream& s, BlockState&, const Token& kw) {
    SkipArguments(s);
    in.Warn(kw.range, fmt::format("'{}' lights are not supported by snell; treated as a point "
                                  "light",
                                  kw.name));
}
scene::Light& LightOf(BlockState& st) { return static_cast<LightState&>(st).light; }
void Spotlight(Interp&, Stream&, BlockState& st, const Token&) { LightOf(st).spotlight = true; }
void Parallel(Interp&, Stream&, BlockState& st, const Token&) { LightOf(st).parallel = true; }
void PointAt(Interp& in, Stream& s, BlockState& st, const Token&) {
    LightOf(st).pointAt = ReadVector(in, s, "the point_at point (a vector)");
}
// radius, falloff, tightness, fade_distance, fade_power
void LightAmount(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    double v = ReadFloat(in, s, fmt::format("the {} (a float)", kw.name));
    scene::Light& l = LightOf(st);
    if (kw.name == "radius") l.radius = v;
    if (kw.name == "falloff") l.falloff = v;
    if (kw.name == "tightness") l.tightness = v;
    if (kw.name == "fade_distance") l.fadeDistance = v;
    if (kw.name == "fade_power") l.fadePower = v;
}
void LightIgnored(Interp& in, Stream& s, BlockState&, const Token& kw) {
    SkipArguments(s);
    WarnUnsupported(in, kw, "the light is treated as a point light");
}

Value BuildLight(Interp& in, Stream& s, const grammar::Expr& block, const BlockState*) {
    LightState st(ctx::Light, block);
    if (s.Peek().IsValue(ValueKind::Light)) {
        st.light = s.Take().value.Payload<scene::Light>();
    } else {
        st.light.position = ReadVector(in, s, "the position of the light_source (a vector)");
        st.light.colour = ReadColour(in, s, "the colour of the light_source").rgb;
    }
    st.light.range = block.range;
    ReadBody(in, s, st);
    return Value::Block(ValueKind::Light, std::make_shared<scene::Light>(st.light));
}

}  // namespace

Value ContinueLight(Interp& in, Stream& s, const grammar::Expr& block, scene::Light base) {
    LightState st(ctx::Light, block);
    st.light = std::move(base);
    ReadBody(in, s, st);
    return Value::Block(ValueKind::Light, std::make_shared<scene::Light>(st.light));
}

namespace {

// ------------------------------------------------------------------------------ globals

/// global_settings { [max_trace_level N] [adc_bailout F] [assumed_gamma F]
///                   [ambient_light colour] [ray_offset F] [texture_filter mode] }
///   max_trace_level  recursion limit, 1..256 (default 5)
///   adc_bailout      rays weaker than this are not traced (1/255)
///   ambient_light    multiplies every finish's ambient (1)
///   ray_offset F     snell extension: a naive fixed offset for spawned rays (0: none), to
///                    show self-intersection acne; snell's default offsets are robust
///   texture_filter   snell extension: none | distance | differentials
class GlobalState : public BlockState {
  public:
    GlobalState(const grammar::Expr& block, scene::GlobalSettings& g)
        : BlockState(ctx::Global, block), globals(g) {}
    scene::GlobalSettings& globals;
};

scene::GlobalSettings& Glob(BlockState& st) { return static_cast<GlobalState&>(st).globals; }

void MaxTraceLevel(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "max_trace_level (a whole number)", &at);
    double clamped = std::clamp(std::floor(v), 1.0, 256.0);
    if (clamped != v)
        in.Warn(at, fmt::format("max_trace_level {} is outside 1..256; using {}", v, clamped));
    Glob(st).maxTraceLevel = static_cast<int>(clamped);
}
void AdcBailout(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "adc_bailout (a float)", &at);
    if (v < 0) in.Fail(at, "adc_bailout must not be negative");
    Glob(st).adcBailout = v;
}
void AssumedGamma(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "assumed_gamma (a float)", &at);
    if (v <= 0) in.Fail(at, "assumed_gamma must be positive");
    Glob(st).assumedGamma = v;
    Glob(st).assumedGammaSet = true;
}
void AmbientLight(Interp& in, Stream& s, BlockState& st, const Token&) {
    Glob(st).ambientLight = ReadColour(in, s, "ambient_light (a colour)").rgb;
}
void RayOffset(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "the ray offset (a float; 0 for none)", &at);
    if (v < 0) in.Fail(at, "the ray offset must not be negative");
    Glob(st).rayOffset = scene::RayOffsetMode::Fixed;
    Glob(st).rayOffsetEpsilon = v;
    in.UseExtension("ray_offset");
}
void TextureFilterSetting(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    const Token& next = s.Peek();
    scene::TextureFilter f;
    if (next.IsKeyword("none"))
        f = scene::TextureFilter::None;
    else if (next.IsKeyword("distance"))
        f = scene::TextureFilter::Distance;
    else if (next.IsKeyword("differentials"))
        f = scene::TextureFilter::Differentials;
    else
        in.Fail(next.kind == Token::Kind::End ? s.EndRange() : next.range,
                fmt::format("expected none, distance or differentials after 'texture_filter', "
                            "found {}",
                            Describe(next)));
    s.Take();
    Glob(st).textureFilter = f;
    in.UseExtension("texture_filter");
}
void GlobalIgnored(Interp& in, Stream& s, BlockState&, const Token& kw) {
    SkipArguments(s);
    WarnUnsupported(in, kw, "ignored");
}
// charset ascii|utf8|sys: snell reads UTF-8 always
void Charset(Interp& in, Stream& s, BlockState&, const Token& kw) {
    const Token& next = s.Peek();
    if (next.IsKeyword("ascii") || next.IsKeyword("utf8") || next.IsKeyword("sys")) s.Take();
    WarnUnsupported(in, kw, "ignored (scene files are read as UTF-8)");
}

Value BuildGlobals(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    if (context)
        in.Fail(block.nameRange.IsValid() ? block.nameRange : block.range,
                "global_settings is only allowed at the top level of a scene");
    GlobalState st(block, in.scene.globals);
    in.scene.globals.range = block.range;
    ReadBody(in, s, st);
    return {};
}

// ------------------------------------------------------------------------------ background

/// background { colour }
class BackgroundState : public BlockState {
  public:
    using BlockState::BlockState;
    bool TakeValue(Interp& in, Stream&, Token& t) override {
        if (set) return false;
        if (!t.value.IsNumeric()) return false;
        colour = Convert(in, t.value, ArgType::Colour, t.range, "the background colour").AsColour();
        set = true;
        return true;
    }
    scene::Colour colour;
    bool set = false;
};

Value BuildBackground(Interp& in, Stream& s, const grammar::Expr& block,
                      const BlockState* context) {
    if (context)
        in.Fail(block.nameRange.IsValid() ? block.nameRange : block.range,
                "background is only allowed at the top level of a scene");
    BackgroundState st(ctx::Background, block);
    ReadBody(in, s, st);
    if (!st.set) in.Fail(block.range, "background needs a colour");
    in.scene.background = st.colour;
    return {};
}

// ------------------------------------------------------------------------------ unsupported

/// Blocks POV-Ray has and snell does not render but can leave out without changing the main
/// picture (atmosphere, global illumination, bounding hints): a warning, the body unread.
Value IgnoredBlock(Interp& in, Stream&, const grammar::Expr& block, const BlockState*) {
    in.Warn(block.nameRange.IsValid() ? block.nameRange : block.range,
            fmt::format("'{}' is not supported by snell; ignored", block.text));
    return {};
}

/// Blocks whose absence would change what the picture shows (other shapes, patterns): an
/// error, so a scene never renders silently wrong (deferred to the first use when it happens
/// inside a #declare, so unused declarations of an include file do no harm).
Value UnsupportedBlock(Interp& in, Stream&, const grammar::Expr& block, const BlockState*) {
    in.FailUnsupported(block.nameRange.IsValid() ? block.nameRange : block.range,
                       fmt::format("'{}' is not supported by snell", block.text));
}

constexpr std::string_view kIgnoredBlocks[] = {
    "rainbow",    "media",      "photons",
    "radiosity",  "subsurface", "looks_like",       "projected_through",
    "irid",       "bokeh",      "interior_texture", "density",
};

constexpr std::string_view kUnsupportedBlocks[] = {
    "material_map",  "color_map",      "colour_map",   "pigment_map",
    "normal_map",    "texture_map",   "slope_map",      "warp",
    "spline",
    "parametric",
    "julia_fractal", 
    "ovus",          "lemon",          "light_group",
};

constexpr CtxSet kCam = ctx::Camera;
constexpr CtxSet kLight = ctx::Light;
constexpr CtxSet kGlob = ctx::Global;

const KeywordInfo kSceneKeywords[] = {
    {"camera", 0, nullptr, BuildCamera, "camera { location look_at angle right up sky direction }",
     "the perspective camera"},
    {"light_source", 0, nullptr, BuildLight, "light_source { <position>, colour [shadowless] }",
     "a point light"},
    {"global_settings", 0, nullptr, BuildGlobals,
     "global_settings { max_trace_level adc_bailout assumed_gamma ambient_light }",
     "settings for the whole render"},
    {"background", 0, nullptr, BuildBackground, "background { colour }",
     "the colour of rays that hit nothing"},

    {"location", kCam, CamLocation, nullptr, "location <v>", "the eye point (<0,0,0>)"},
    {"direction", kCam, CamDirection, nullptr, "direction <v>", "towards the image centre (z)"},
    {"right", kCam, CamRight, nullptr, "right <v>", "image width and handedness (1.33*x)"},
    {"up", kCam, CamUp, nullptr, "up <v>", "image height (y)"},
    {"sky", kCam, CamSky, nullptr, "sky <v>", "which way is up for look_at (y)"},
    {"look_at", kCam, CamLookAt, nullptr, "look_at <v>", "aims the camera at a point"},
    {"angle", kCam, CamAngle, nullptr, "angle F", "horizontal field of view in degrees"},
    {"perspective", kCam, CamPerspective, nullptr, "perspective", "the perspective camera"},
    {"orthographic", kCam, CamOrthographic, nullptr, "orthographic",
     "parallel rays; right and up give the view's size"},
    {"fisheye", kCam, CamOtherType, nullptr, "fisheye", "(rendered as perspective)"},
    {"ultra_wide_angle", kCam, CamOtherType, nullptr, "ultra_wide_angle",
     "(rendered as perspective)"},
    {"omnimax", kCam, CamOtherType, nullptr, "omnimax", "(rendered as perspective)"},
    {"panoramic", kCam, CamOtherType, nullptr, "panoramic", "(rendered as perspective)"},
    {"spherical", kCam, CamOtherType, nullptr, "spherical", "(rendered as perspective)"},
    {"cylinder", kCam, CamOtherType, nullptr, "cylinder N", "(rendered as perspective)"},
    {"aperture", kCam, CamIgnored, nullptr, "aperture F", "focal blur (ignored)"},
    {"blur_samples", kCam, CamIgnored, nullptr, "blur_samples N", "focal blur (ignored)"},
    {"focal_point", kCam, CamIgnored, nullptr, "focal_point <v>", "focal blur (ignored)"},
    {"confidence", kCam, CamIgnored, nullptr, "confidence F", "focal blur (ignored)"},
    {"variance", kCam, CamIgnored, nullptr, "variance F", "focal blur (ignored)"},

    {"shadowless", kLight, Shadowless, nullptr, "shadowless", "the light casts no shadows"},
    {"no_shadow", kLight, LightNoShadow, nullptr, "no_shadow", "(no effect on lights)"},
    {"spotlight", kLight, Spotlight, nullptr, "spotlight",
     "a cone of light towards point_at (radius 30, falloff 45, tightness 0)"},
    {"cylinder", kLight, LightType, nullptr, "cylinder", "(treated as a point light)"},
    {"parallel", kLight, Parallel, nullptr, "parallel",
     "every light ray along location - point_at"},
    {"area_light", kLight, LightType, nullptr, "area_light <v>, <v>, N, M",
     "(treated as a point light)"},
    {"point_at", kLight, PointAt, nullptr, "point_at <v>", "where a spot or parallel light aims"},
    {"radius", kLight, LightAmount, nullptr, "radius F", "spotlight: full cone, degrees (30)"},
    {"falloff", kLight, LightAmount, nullptr, "falloff F", "spotlight: dark beyond, degrees (45)"},
    {"tightness", kLight, LightAmount, nullptr, "tightness F", "spotlight: cos^F across (0)"},
    {"fade_distance", kLight, LightAmount, nullptr, "fade_distance F",
     "intensity 2 / (1 + (d / F)^fade_power)"},
    {"fade_power", kLight, LightAmount, nullptr, "fade_power F", "see fade_distance (0: none)"},
    {"adaptive", kLight, LightIgnored, nullptr, "adaptive F", "(ignored)"},
    {"jitter", kLight, LightIgnored, nullptr, "jitter", "(ignored)"},
    {"circular", kLight, LightIgnored, nullptr, "circular", "(ignored)"},
    {"orient", kLight, LightIgnored, nullptr, "orient", "(ignored)"},
    {"area_illumination", kLight, LightIgnored, nullptr, "area_illumination [bool]", "(ignored)"},
    {"media_interaction", kLight, LightIgnored, nullptr, "media_interaction [bool]", "(ignored)"},
    {"media_attenuation", kLight, LightIgnored, nullptr, "media_attenuation [bool]", "(ignored)"},

    {"max_trace_level", kGlob, MaxTraceLevel, nullptr, "max_trace_level N",
     "recursion depth, 1..256 (5)"},
    {"adc_bailout", kGlob, AdcBailout, nullptr, "adc_bailout F", "weakest ray traced (1/255)"},
    {"assumed_gamma", kGlob, AssumedGamma, nullptr, "assumed_gamma F", "gamma of scene colours"},
    {"ambient_light", kGlob, AmbientLight, nullptr, "ambient_light colour",
     "scales every ambient (1)"},
    {"ray_offset", kGlob, RayOffset, nullptr, "ray_offset F",
     "snell extension: fixed offset for spawned rays (0 = none)"},
    {"texture_filter", kGlob, TextureFilterSetting, nullptr,
     "texture_filter none|distance|differentials", "snell extension: texture filtering"},
    {"charset", kGlob, Charset, nullptr, "charset ascii|utf8|sys", "(ignored)"},
    {"max_intersections", kGlob, GlobalIgnored, nullptr, "max_intersections N", "(ignored)"},
    {"number_of_waves", kGlob, GlobalIgnored, nullptr, "number_of_waves N", "(ignored)"},
    {"noise_generator", kGlob, GlobalIgnored, nullptr, "noise_generator N", "(ignored)"},
    {"hf_gray_16", kGlob, GlobalIgnored, nullptr, "hf_gray_16 [bool]", "(ignored)"},
    {"irid_wavelength", kGlob, GlobalIgnored, nullptr, "irid_wavelength colour", "(ignored)"},
    {"mm_per_unit", kGlob, GlobalIgnored, nullptr, "mm_per_unit F", "(ignored)"},

};

}  // namespace

// ------------------------------------------------------------------------------ #default

namespace {

/// #default { [texture { }] [pigment { }] [finish { }] [normal { }] }
///   changes POV-Ray's default texture for the objects that follow
class DefaultState : public BlockState {
  public:
    DefaultState(const grammar::Expr& block, const scene::Texture& start)
        : BlockState(ctx::Default, block), texture(start) {}
    bool TakeValue(Interp&, Stream&, Token& t) override {
        switch (t.value.Kind()) {
            case ValueKind::Texture:
                texture = t.value.Payload<TextureValue>().texture;
                return true;
            case ValueKind::Pigment:
                texture.pigment = t.value.Payload<scene::Pigment>();
                return true;
            case ValueKind::Finish:
                texture.finish = t.value.Payload<FinishValue>().finish;
                return true;
            case ValueKind::Normal:
                texture.normal = TextureNormalOf(t.value.Payload<NormalValue>());
                return true;
            default:
                return false;
        }
    }
    const scene::Pigment* CurrentPigment() const override { return &texture.pigment; }
    const scene::Finish* CurrentFinish() const override { return &texture.finish; }
    const scene::Normal* CurrentNormal() const override { return texture.normal.get(); }
    scene::Texture texture;
};

}  // namespace

/// default { texture { } pigment { } finish { } }: POV-Ray's statement form of #default.
Value BuildDefault(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    if (context)
        in.Fail(block.nameRange.IsValid() ? block.nameRange : block.range,
                "default is only allowed at the top level of a scene");
    DefaultState st(block, in.defaultTexture ? *in.defaultTexture : *scene::DefaultTexture());
    ReadBody(in, s, st);
    in.defaultTexture = std::make_shared<const scene::Texture>(std::move(st.texture));
    return {};
}

const KeywordInfo kDefaultKeywords[] = {
    {"default", 0, nullptr, BuildDefault, "default { texture pigment finish normal }",
     "the default texture of the objects that follow"},
};

void RunDefault(Interp& in, Stream& s) {
    static const grammar::Expr name = [] {
        grammar::Expr e;
        e.kind = grammar::Expr::Kind::Block;
        e.text = "#default";
        return e;
    }();
    DefaultState st(name, in.defaultTexture ? *in.defaultTexture : *scene::DefaultTexture());
    ReadBody(in, s, st);
    in.defaultTexture = std::make_shared<const scene::Texture>(std::move(st.texture));
}

std::span<const KeywordInfo> SceneKeywords() {
    static const std::vector<KeywordInfo> rows = [] {
        std::vector<KeywordInfo> r(std::begin(kSceneKeywords), std::end(kSceneKeywords));
        r.insert(r.end(), std::begin(kDefaultKeywords), std::end(kDefaultKeywords));
        std::span<const KeywordInfo> atmosphere = AtmosphereKeywords();
        r.insert(r.end(), atmosphere.begin(), atmosphere.end());
        for (std::string_view name : kIgnoredBlocks)
            r.push_back({name, 0, nullptr, IgnoredBlock, name,
                         "a POV-Ray feature snell leaves out (a warning)"});
        for (std::string_view name : kUnsupportedBlocks)
            r.push_back({name, 0, nullptr, UnsupportedBlock, name,
                         "a POV-Ray feature snell does not support (an error)"});
        return r;
    }();
    return rows;
}

}  // namespace snell::interp
