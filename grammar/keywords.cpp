#include "grammar/keywords.h"

#include "grammar/parser.h"

#include <algorithm>
#include <array>

namespace snell::grammar {

namespace {

// The one list of reserved words. Keep it sorted (a static_assert checks it): the lexer
// binary-searches it for every identifier. Expression words (pi, x, true, on, clock...) and
// built-in function names are deliberately absent: they are plain identifiers that the
// interpreter resolves. The colour words (rgb, red, filter...) have their own tokens and are
// not listed; `array` is listed but also gets its own token (the lexer checks it first).
// Do not add `function`: `function(x, y) { ... }` parses only while it is an identifier (a
// keyword followed by '(' is a bare keyword and a parenthesised expression: `scale (1 + k)`).
constexpr std::array kReserved = std::to_array<std::string_view>({
    "accuracy",
    "adc_bailout",
    "agate",
    "all",
    "all_intersections",
    "ambient",
    "ambient_light",
    "angle",
    "area_light",
    "array",
    "assumed_gamma",
    "b_spline",
    "background",
    "bezier_spline",
    "box",
    "bozo",
    "brilliance",
    "bumps",
    "camera",
    "caustics",
    "charset",
    "checker",
    "color_map",
    "colour_map",
    "cone",
    "conic_sweep",
    "conserve_energy",
    "crand",
    "cubic_spline",
    "cylinder",
    "dents",
    "difference",
    "differentials",
    "diffuse",
    "direction",
    "disc",
    "dispersion",
    "distance",
    "emission",
    "evaluate",
    "exponent",
    "exr",
    "fade_distance",
    "fade_power",
    "falloff",
    "finish",
    "flatness",
    "fresnel",
    "gif",
    "global_settings",
    "gradient",
    "granite",
    "hierarchy",
    "hollow",
    "image_map",
    "interior",
    "interpolate",
    "intersection",
    "inverse",
    "ior",
    "irid",
    "jpeg",
    "light_source",
    "linear_spline",
    "linear_sweep",
    "location",
    "look_at",
    "map_type",
    "marble",
    "material",
    "matrix",
    "max_gradient",
    "max_trace",
    "max_trace_level",
    "merge",
    "metallic",
    "no_shadow",
    "none",
    "normal",
    "object",
    "once",
    "open",
    "orthographic",
    "parallel",
    "perspective",
    "pgm",
    "phong",
    "phong_size",
    "pigment",
    "pigment_map",
    "plane",
    "png",
    "point_at",
    "polarized",
    "pot",
    "ppm",
    "quadratic_spline",
    "radius",
    "ray_offset",
    "reflection",
    "right",
    "ripples",
    "rotate",
    "roughness",
    "scale",
    "schlick",
    "shadowless",
    "sky",
    "smooth",
    "specular",
    "sphere",
    "spotlight",
    "strength",
    "sturm",
    "sys",
    "texture",
    "texture_filter",
    "tga",
    "threshold",
    "tiff",
    "tightness",
    "tolerance",
    "torus",
    "transform",
    "translate",
    "u_steps",
    "union",
    "up",
    "v_steps",
    "water_level",
    "waves",
    "wood",
    "wrinkles",
});

constexpr std::array kDirectives = std::to_array<std::string_view>({
    "break",   "case",   "debug", "declare", "default", "else",  "elseif",
    "end",     "error",  "fclose", "fopen",  "for",     "if",    "ifdef",
    "ifndef",  "include", "local", "macro",  "range",   "read",  "switch",
    "undef",   "version", "warning", "while", "write",
});

static_assert(std::is_sorted(kReserved.begin(), kReserved.end()), "keep kReserved sorted");
static_assert(std::adjacent_find(kReserved.begin(), kReserved.end()) == kReserved.end(),
              "kReserved has a duplicate");
static_assert(std::is_sorted(kDirectives.begin(), kDirectives.end()), "keep kDirectives sorted");

}  // namespace

std::span<const std::string_view> ReservedKeywords() { return kReserved; }

std::span<const std::string_view> DirectiveWords() { return kDirectives; }

bool IsReservedKeyword(std::string_view word) {
    return std::binary_search(kReserved.begin(), kReserved.end(), word);
}

}  // namespace snell::grammar
