// Atmosphere blocks: sky_sphere and fog.
#include "interpreter/builder.h"
#include "interpreter/registry.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace snell::interp {

namespace {

support::SourceRange NameOf(const grammar::Expr& block) {
    return block.nameRange.IsValid() ? block.nameRange : block.range;
}

// ------------------------------------------------------------------------------ sky_sphere

/// sky_sphere { [pigment { }]... [emission C] [transforms] }
///   pigment     layers, the first at the bottom; each is evaluated at the ray's direction
///               (a point on the unit sphere, after the inverse of the sky's transforms)
///   emission C  scales the sky's colour (1); the background shows through what the
///               layers transmit, unscaled
/// The last sky_sphere of a scene is the one rendered; `#declare S = sky_sphere { }` keeps one
/// for `sky_sphere { S ... }`.
class SkySphereState : public BlockState {
  public:
    explicit SkySphereState(const grammar::Expr& block) : BlockState(ctx::SkySphere, block) {
        sky.range = block.range;
    }
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        sky.worldFromSky = t * sky.worldFromSky;
    }
    bool TakeValue(Interp&, Stream&, Token& t) override {
        if (t.value.Is(ValueKind::SkySphere)) {  // a declared sky to start from
            sky = t.value.Payload<scene::SkySphere>();
            sky.range = block.range;
            return true;
        }
        if (!t.value.Is(ValueKind::Pigment)) return false;
        sky.pigments.push_back(t.value.Payload<scene::Pigment>());
        return true;
    }
    scene::SkySphere sky;
};

void SkyEmission(Interp& in, Stream& s, BlockState& st, const Token&) {
    static_cast<SkySphereState&>(st).sky.emission =
        ReadColour(in, s, "the sky's emission (a float or colour)").rgb;
}

Value BuildSkySphere(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    if (context) in.Fail(NameOf(block), "sky_sphere is only allowed at the top level of a scene");
    SkySphereState st(block);
    ReadBody(in, s, st);
    if (st.sky.pigments.empty()) {
        in.Warn(NameOf(block), "a sky_sphere without a pigment has no effect");
        return {};
    }
    // A value: declared, or placed in the scene by the top level (the last one counts).
    return Value::Block(ValueKind::SkySphere, std::make_shared<scene::SkySphere>(std::move(st.sky)));
}

// ------------------------------------------------------------------------------ fog

/// fog { [fog_type 1|2] distance D colour [fog_offset F] [fog_alt F] [up V] [transforms]
///       [turbulence V] [turb_depth F] [octaves N] [omega F] [lambda F] }
///   fog_type   1 constant (default), 2 ground fog: density 1 up to fog_offset along `up`,
///              1 / (1 + ((h - fog_offset) / fog_alt)^2) above (what POV-Ray computes)
///   distance   the depth at which exp(-depth / distance) of the object's colour is left
///   colour     the fog's colour; its transmit is the least share of the object seen, its
///              filter tints the object by the fog colour
///   turbulence (and turb_depth, octaves, omega, lambda) is not rendered: a warning
/// Several fogs are applied in order.
class FogState : public BlockState {
  public:
    explicit FogState(const grammar::Expr& block) : BlockState(ctx::Fog, block) {
        fog.range = block.range;
    }
    void ApplyTransform(Interp&, const scene::Transform& t, support::SourceRange) override {
        transform = t * transform;
    }
    bool TakeValue(Interp& in, Stream& s, Token& t) override {
        if (!t.value.Is(ValueKind::Colour) && !t.value.Is(ValueKind::Float) &&
            !t.value.Is(ValueKind::Vector))
            return false;
        fog.colour = Convert(in, t.value, ArgType::Colour, t.range, "the fog colour").AsColour();
        return true;
    }
    scene::Fog fog;
    scene::Transform transform;
    bool turbulenceWarned = false;
};

FogState& FogOf(BlockState& st) { return static_cast<FogState&>(st); }

void FogType(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    double v = ReadFloat(in, s, "the fog_type (1 or 2)", &at);
    if (v != 1 && v != 2) in.Fail(at, fmt::format("fog_type {} is not 1 (constant) or 2 (ground)", v));
    FogOf(st).fog.type = static_cast<int>(v);
}
void FogDistance(Interp& in, Stream& s, BlockState& st, const Token&) {
    FogOf(st).fog.distance = ReadFloat(in, s, "the fog distance (a float)");
}
void FogOffset(Interp& in, Stream& s, BlockState& st, const Token&) {
    FogOf(st).fog.offset = ReadFloat(in, s, "the fog_offset (a float)");
}
void FogAlt(Interp& in, Stream& s, BlockState& st, const Token&) {
    FogOf(st).fog.alt = ReadFloat(in, s, "the fog_alt (a float)");
}
void FogUp(Interp& in, Stream& s, BlockState& st, const Token&) {
    support::SourceRange at;
    glm::dvec3 v = ReadVector(in, s, "the fog's up direction (a vector)", &at);
    if (!(glm::length(v) > 0)) in.Fail(at, "the fog's up direction must not be zero");
    FogOf(st).fog.up = v;
}
void FogTurbulence(Interp& in, Stream& s, BlockState& st, const Token& kw) {
    if (kw.name == "turbulence")
        ReadVector(in, s, "the fog turbulence (a float or vector)");
    else
        ReadFloat(in, s, fmt::format("the {} (a float)", kw.name));
    FogState& f = FogOf(st);
    if (!f.turbulenceWarned)
        WarnUnsupported(in, kw, "ignored (fog turbulence is not rendered; the fog is smooth)");
    f.turbulenceWarned = true;
}

Value BuildFog(Interp& in, Stream& s, const grammar::Expr& block, const BlockState* context) {
    if (context) in.Fail(NameOf(block), "fog is only allowed at the top level of a scene");
    FogState st(block);
    ReadBody(in, s, st);
    scene::Fog& f = st.fog;
    if (!(f.distance > 0)) {
        // POV-Ray treats a zero distance as no fog.
        in.Warn(NameOf(block), "a fog without a positive distance has no effect");
        return {};
    }
    if (f.type == 2 && !(f.alt > 0)) {
        in.Warn(NameOf(block), "a ground fog needs a positive fog_alt; fog_alt 1e-6 is used");
        f.alt = 1e-6;
    }
    // Translations do not move the up direction (POV-Ray): directions transform linearly.
    glm::dvec3 up = glm::dvec3(st.transform.Matrix() * glm::dvec4(f.up, 0.0));
    f.up = glm::length(up) > 0 ? glm::normalize(up) : glm::dvec3(0, 1, 0);
    in.scene.fogs.push_back(f);
    return {};
}

constexpr CtxSet kSky = ctx::SkySphere;
constexpr CtxSet kFog = ctx::Fog;

const KeywordInfo kRows[] = {
    {"sky_sphere", 0, nullptr, BuildSkySphere, "sky_sphere { pigment { }... emission C }",
     "the colour of rays that hit nothing, by direction"},
    {"fog", 0, nullptr, BuildFog, "fog { fog_type distance colour fog_offset fog_alt up }",
     "constant or ground fog over everything by depth"},
    {"emission", kSky, SkyEmission, nullptr, "emission C", "brightness of the sky (1)"},
    {"fog_type", kFog, FogType, nullptr, "fog_type N", "1 constant, 2 ground fog (1)"},
    {"distance", kFog, FogDistance, nullptr, "distance D", "depth for exp(-1) of the colour"},
    {"fog_offset", kFog, FogOffset, nullptr, "fog_offset F", "ground fog: height of full density"},
    {"fog_alt", kFog, FogAlt, nullptr, "fog_alt F", "ground fog: 25% density at offset + alt"},
    {"up", kFog, FogUp, nullptr, "up V", "ground fog: the up direction (y)"},
    {"turbulence", kFog, FogTurbulence, nullptr, "turbulence V", "(not rendered: warned)"},
    {"turb_depth", kFog, FogTurbulence, nullptr, "turb_depth F", "(not rendered: warned)"},
    {"octaves", kFog, FogTurbulence, nullptr, "octaves N", "(not rendered: warned)"},
    {"omega", kFog, FogTurbulence, nullptr, "omega F", "(not rendered: warned)"},
    {"lambda", kFog, FogTurbulence, nullptr, "lambda F", "(not rendered: warned)"},
};

}  // namespace

std::span<const KeywordInfo> AtmosphereKeywords() { return kRows; }

}  // namespace snell::interp
