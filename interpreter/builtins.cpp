#include "interpreter/builtins.h"

#include "interpreter/builder.h"
#include "interpreter/evaluator.h"
#include "scene/transform.h"

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

namespace snell::interp {

namespace {

// ------------------------------------------------------------------------------ constants

struct Constant {
    std::string_view name;
    Value (*get)(const Interp&);
};

Value Vec(double a, double b, double c) {
    double v[3] = {a, b, c};
    return Value::Vector(v, 3);
}

const Constant kConstants[] = {
    {"clock", [](const Interp& in) { return Value::Float(in.options.animation.clock); }},
    {"clock_delta", [](const Interp& in) { return Value::Float(in.options.animation.clockDelta); }},
    {"clock_on", [](const Interp& in) { return Value::Float(in.options.animation.clockOn ? 1.0 : 0.0); }},
    {"false", [](const Interp&) { return Value::Float(0.0); }},
    {"final_clock", [](const Interp& in) { return Value::Float(in.options.animation.finalClock); }},
    {"final_frame", [](const Interp& in) { return Value::Float(in.options.animation.finalFrame); }},
    {"frame_number", [](const Interp& in) { return Value::Float(in.options.animation.frameNumber); }},
    {"image_height",
     [](const Interp& in) { return Value::Float(static_cast<double>(in.options.imageHeight)); }},
    {"image_width",
     [](const Interp& in) { return Value::Float(static_cast<double>(in.options.imageWidth)); }},
    {"initial_clock", [](const Interp& in) { return Value::Float(in.options.animation.initialClock); }},
    {"initial_frame", [](const Interp& in) { return Value::Float(in.options.animation.initialFrame); }},
    {"no", [](const Interp&) { return Value::Float(0.0); }},
    {"off", [](const Interp&) { return Value::Float(0.0); }},
    {"on", [](const Interp&) { return Value::Float(1.0); }},
    {"pi", [](const Interp&) { return Value::Float(std::numbers::pi); }},
    {"t",
     [](const Interp&) {
         double v[4] = {0, 0, 0, 1};
         return Value::Vector(v, 4);
     }},
    {"true", [](const Interp&) { return Value::Float(1.0); }},
    {"u",
     [](const Interp&) {
         double v[2] = {1, 0};
         return Value::Vector(v, 2);
     }},
    {"v",
     [](const Interp&) {
         double v[2] = {0, 1};
         return Value::Vector(v, 2);
     }},
    {"version", [](const Interp& in) { return Value::Float(in.version); }},
    {"x", [](const Interp&) { return Vec(1, 0, 0); }},
    {"y", [](const Interp&) { return Vec(0, 1, 0); }},
    {"yes", [](const Interp&) { return Value::Float(1.0); }},
    {"z", [](const Interp&) { return Vec(0, 0, 1); }},
};

// ------------------------------------------------------------------------------ functions

/// Evaluated arguments of one call, with typed accessors that fail at the argument's range.
struct Args {
    Interp& in;
    const grammar::Expr& call;
    std::vector<Value> v;

    std::size_t Count() const { return call.args.size(); }
    support::SourceRange Range(std::size_t i) const { return call.args[i]->range; }

    [[noreturn]] void Wrong(std::size_t i, std::string_view expected) const {
        in.Fail(Range(i), fmt::format("argument {} of '{}' must be {}, not {}", i + 1, call.text,
                                      expected, Describe(v[i])));
    }
    double F(std::size_t i) const {
        if (!v[i].Is(ValueKind::Float)) Wrong(i, "a float");
        return v[i].AsFloat();
    }
    int Int(std::size_t i) const { return static_cast<int>(std::clamp(F(i), -1e9, 1e9)); }
    glm::dvec3 V(std::size_t i) const {
        const Value& a = v[i];
        if (a.Is(ValueKind::Float)) return glm::dvec3(a.AsFloat());
        if (a.Is(ValueKind::Vector) && a.Dims() <= 3) return a.AsVec3();
        Wrong(i, "a 3-component vector");
    }
    const std::string& S(std::size_t i) const {
        if (!v[i].Is(ValueKind::String)) Wrong(i, "a string");
        return v[i].AsString();
    }
    [[noreturn]] void Domain(std::size_t i, std::string_view why) const {
        in.Fail(Range(i), fmt::format("{}: {}", call.text, why));
    }
};

Value Finite(Args& a, double r) {
    if (!std::isfinite(r))
        a.in.Fail(a.call.range,
                  fmt::format("'{}' gives a result that is not a finite number", a.call.text));
    return Value::Float(r);
}

Value Vec3(const glm::dvec3& p) { return Value::Vector3(p); }

Value Str(Interp& in, std::string s) {
    in.CountBytes(s.size());
    return Value::String(std::move(s));
}

using Impl = Value (*)(Args&);

struct Function {
    std::string_view name;
    int minArgs;
    int maxArgs;  ///< -1: any number
    Impl impl;
    bool lazy;  ///< gets its arguments unevaluated (defined)
};

template <double (*F)(double)>
Value Unary(Args& a) {
    return Finite(a, F(a.F(0)));
}

double Radians(double d) { return d * std::numbers::pi / 180.0; }
double Degrees(double r) { return r * 180.0 / std::numbers::pi; }
double Trunc(double x) { return std::trunc(x); }
double Floor(double x) { return std::floor(x); }
double Ceil(double x) { return std::ceil(x); }
double Abs(double x) { return std::fabs(x); }
double Sin(double x) { return std::sin(x); }
double Cos(double x) { return std::cos(x); }
double Tan(double x) { return std::tan(x); }
double Atan(double x) { return std::atan(x); }
double Sinh(double x) { return std::sinh(x); }
double Cosh(double x) { return std::cosh(x); }
double Tanh(double x) { return std::tanh(x); }
double Asinh(double x) { return std::asinh(x); }
double Exp(double x) { return std::exp(x); }

/// The object argument `i` made ready for geometry queries (cached per object value: loops
/// of trace() calls on one object build its shapes once).
const scene::PreparedGeometry& Geometry(Args& a, std::size_t i) {
    const Value& v = a.v[i];
    if (v.Is(ValueKind::Deferred)) a.in.UseDeferred(v, a.call.args[i]->text, a.Range(i));
    if (!v.Is(ValueKind::Object)) a.Wrong(i, "an object");
    if (!a.in.options.geometry)
        a.in.Fail(a.call.range, fmt::format("'{}' needs the renderer's geometry, which this "
                                            "command does not provide", a.call.text));
    auto& cache = a.in.preparedObjects;
    for (std::size_t k = 0; k < cache.size(); ++k) {
        if (cache[k].payload != v.PayloadPtr()) continue;
        std::rotate(cache.begin() + k, cache.begin() + k + 1, cache.end());
        return *cache.back().geometry;
    }
    std::string error;
    std::shared_ptr<const scene::PreparedGeometry> g =
        a.in.options.geometry->Prepare(v.Payload<ObjectValue>().object, &error);
    if (!g) a.in.Fail(a.Range(i), fmt::format("{}: {}", a.call.text, error));
    constexpr std::size_t kCached = 8;
    if (cache.size() == kCached) cache.erase(cache.begin());
    cache.push_back({v.PayloadPtr(), std::move(g)});
    return *cache.back().geometry;
}

/// trace(Object, Origin, Direction [, Normal]): the first hit (<0, 0, 0> on a miss); the
/// optional identifier receives the normal there (<0, 0, 0> on a miss), as POV-Ray.
Value Trace(Args& a) {
    for (std::size_t i = 0; i < 3; ++i) a.v.push_back(a.in.Eval(*a.call.args[i]));
    const scene::PreparedGeometry& g = Geometry(a, 0);
    glm::dvec3 dir = a.V(2);
    if (glm::length(dir) == 0) a.Domain(2, "the direction is a zero vector");
    scene::TraceHit hit = g.Trace(a.V(1), dir);
    if (a.Count() == 4) {
        const grammar::Expr& out = *a.call.args[3];
        if (out.kind != grammar::Expr::Kind::Ident)
            a.in.Fail(out.range, "the fourth argument of trace() must be an identifier, which "
                                 "receives the normal");
        a.in.symbols.Declare(a.in.symbols.Intern(out.text), Vec3(hit.normal));
    }
    return Vec3(hit.point);
}

Value Extent(Args& a, bool max) {
    glm::dvec3 lo, hi;
    Geometry(a, 0).Extents(&lo, &hi);
    return Vec3(max ? hi : lo);
}

Value Domain1(Args& a, double (*f)(double), bool ok, std::string_view why) {
    if (!ok) a.Domain(0, why);
    return Finite(a, f(a.F(0)));
}

const Function kFunctions[] = {
    {"abs", 1, 1, Unary<Abs>, false},
    {"acos", 1, 1,
     [](Args& a) {
         double x = a.F(0);
         return Domain1(
             a, [](double t) { return std::acos(t); }, x >= -1 && x <= 1,
             "the argument must lie in [-1, 1]");
     },
     false},
    {"acosh", 1, 1,
     [](Args& a) {
         return Domain1(
             a, [](double t) { return std::acosh(t); }, a.F(0) >= 1,
             "the argument must be at least 1");
     },
     false},
    {"asc", 1, 1,
     [](Args& a) {
         const std::string& s = a.S(0);
         return Value::Float(s.empty() ? 0.0 : static_cast<unsigned char>(s[0]));
     },
     false},
    {"asin", 1, 1,
     [](Args& a) {
         double x = a.F(0);
         return Domain1(
             a, [](double t) { return std::asin(t); }, x >= -1 && x <= 1,
             "the argument must lie in [-1, 1]");
     },
     false},
    {"asinh", 1, 1, Unary<Asinh>, false},
    {"atan", 1, 1, Unary<Atan>, false},
    {"atan2", 2, 2, [](Args& a) { return Finite(a, std::atan2(a.F(0), a.F(1))); }, false},
    {"atanh", 1, 1,
     [](Args& a) {
         double x = a.F(0);
         return Domain1(
             a, [](double t) { return std::atanh(t); }, x > -1 && x < 1,
             "the argument must lie in (-1, 1)");
     },
     false},
    {"ceil", 1, 1, Unary<Ceil>, false},
    {"chr", 1, 1,
     [](Args& a) {
         int code = a.Int(0);
         if (code < 1 || code > 0x10FFFF) a.Domain(0, "not a character code");
         std::string s;
         // UTF-8, so chr(233) is 'é' as in POV-Ray's utf8 charset.
         if (code < 0x80) {
             s += static_cast<char>(code);
         } else if (code < 0x800) {
             s += static_cast<char>(0xC0 | (code >> 6));
             s += static_cast<char>(0x80 | (code & 0x3F));
         } else if (code < 0x10000) {
             s += static_cast<char>(0xE0 | (code >> 12));
             s += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
             s += static_cast<char>(0x80 | (code & 0x3F));
         } else {
             s += static_cast<char>(0xF0 | (code >> 18));
             s += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
             s += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
             s += static_cast<char>(0x80 | (code & 0x3F));
         }
         return Str(a.in, std::move(s));
     },
     false},
    {"concat", 1, -1,
     [](Args& a) {
         std::string s;
         for (std::size_t i = 0; i < a.Count(); ++i) s += a.S(i);
         return Str(a.in, std::move(s));
     },
     false},
    {"cos", 1, 1, Unary<Cos>, false},
    {"cosh", 1, 1, Unary<Cosh>, false},
    {"defined", 1, 1,
     [](Args& a) {
         const grammar::Expr& arg = *a.call.args[0];
         if (arg.kind != grammar::Expr::Kind::Ident)
             a.in.Fail(arg.range, "defined() takes an identifier");
         return Value::Float(arg.bound || FindConstant(arg.text) >= 0 ? 1.0 : 0.0);
     },
     true},
    {"degrees", 1, 1, Unary<Degrees>, false},
    {"dimension_size", 2, 2,
     [](Args& a) {
         if (!a.v[0].Is(ValueKind::Array)) a.Wrong(0, "an array");
         const ArrayValue& arr = a.v[0].Payload<ArrayValue>();
         int d = a.Int(1);
         if (d < 1 || d > static_cast<int>(arr.dims.size()))
             a.Domain(1, fmt::format("the array has dimensions 1 to {}", arr.dims.size()));
         return Value::Float(arr.dims[static_cast<std::size_t>(d - 1)]);
     },
     false},
    {"dimensions", 1, 1,
     [](Args& a) {
         if (!a.v[0].Is(ValueKind::Array)) a.Wrong(0, "an array");
         return Value::Float(static_cast<double>(a.v[0].Payload<ArrayValue>().dims.size()));
     },
     false},
    {"div", 2, 2,
     [](Args& a) {
         double d = a.F(1);
         if (d == 0) a.Domain(1, "division by zero");
         return Finite(a, std::trunc(a.F(0) / d));
     },
     false},
    {"exp", 1, 1, Unary<Exp>, false},
    {"file_exists", 1, 1,
     [](Args& a) {
         std::error_code ec;
         return Value::Float(std::filesystem::exists(a.S(0), ec) ? 1.0 : 0.0);
     },
     false},
    {"floor", 1, 1, Unary<Floor>, false},
    {"inside", 2, 2,
     [](Args& a) { return Value::Float(Geometry(a, 0).Inside(a.V(1)) ? 1.0 : 0.0); }, false},
    {"int", 1, 1, Unary<Trunc>, false},
    {"ln", 1, 1,
     [](Args& a) {
         return Domain1(
             a, [](double t) { return std::log(t); }, a.F(0) > 0, "the argument must be positive");
     },
     false},
    {"log", 1, 1,
     [](Args& a) {
         return Domain1(
             a, [](double t) { return std::log10(t); }, a.F(0) > 0,
             "the argument must be positive");
     },
     false},
    {"max", 1, -1,
     [](Args& a) {
         double m = a.F(0);
         for (std::size_t i = 1; i < a.Count(); ++i) m = std::max(m, a.F(i));
         return Value::Float(m);
     },
     false},
    {"max_extent", 1, 1, [](Args& a) { return Extent(a, true); }, false},
    {"min", 1, -1,
     [](Args& a) {
         double m = a.F(0);
         for (std::size_t i = 1; i < a.Count(); ++i) m = std::min(m, a.F(i));
         return Value::Float(m);
     },
     false},
    {"min_extent", 1, 1, [](Args& a) { return Extent(a, false); }, false},
    {"mod", 2, 2,
     [](Args& a) {
         double d = a.F(1);
         if (d == 0) a.Domain(1, "division by zero");
         return Finite(a, std::fmod(a.F(0), d));
     },
     false},
    {"pow", 2, 2, [](Args& a) { return Finite(a, std::pow(a.F(0), a.F(1))); }, false},
    {"radians", 1, 1, Unary<Radians>, false},
    {"rand", 1, 1,
     [](Args& a) {
         double s = a.F(0);
         if (s < 0 || s >= static_cast<double>(a.in.randomStreams.size()) || s != std::floor(s))
             a.Domain(0, "not a random stream made by seed()");
         // POV-Ray 3.7's generator, bit for bit (checked against povray's rand output).
         std::uint32_t& state = a.in.randomStreams[static_cast<std::size_t>(s)];
         state = state * 1812433253u + 12345u;
         return Value::Float(state / 4294967295.0);
     },
     false},
    {"seed", 1, 1,
     [](Args& a) {
         double v = std::trunc(a.F(0));
         if (std::fabs(v) > 4294967295.0) a.Domain(0, "the seed is too large");
         a.in.randomStreams.push_back(static_cast<std::uint32_t>(static_cast<std::int64_t>(v)));
         return Value::Float(static_cast<double>(a.in.randomStreams.size() - 1));
     },
     false},
    {"select", 3, 4,
     [](Args& a) {
         double s = a.F(0);
         // POV-Ray: 3 arguments pick by sign (negative / otherwise), 4 by negative/zero/positive.
         std::size_t pick = a.Count() == 3 ? (s < 0 ? 1 : 2) : (s < 0 ? 1 : s == 0 ? 2 : 3);
         return a.v[pick];
     },
     false},
    {"sin", 1, 1, Unary<Sin>, false},
    {"sinh", 1, 1, Unary<Sinh>, false},
    {"sqrt", 1, 1,
     [](Args& a) {
         return Domain1(
             a, [](double t) { return std::sqrt(t); }, a.F(0) >= 0,
             "the argument must not be negative");
     },
     false},
    {"str", 3, 3, [](Args& a) { return Str(a.in, FormatNumber(a.F(0), a.Int(1), a.Int(2))); },
     false},
    {"strlen", 1, 1, [](Args& a) { return Value::Float(static_cast<double>(a.S(0).size())); },
     false},
    {"strlwr", 1, 1,
     [](Args& a) {
         std::string s = a.S(0);
         for (char& c : s)
             if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
         return Str(a.in, std::move(s));
     },
     false},
    {"strupr", 1, 1,
     [](Args& a) {
         std::string s = a.S(0);
         for (char& c : s)
             if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
         return Str(a.in, std::move(s));
     },
     false},
    {"substr", 3, 3,
     [](Args& a) {
         const std::string& s = a.S(0);
         double p = a.F(1), n = a.F(2);
         if (p < 1 || p > static_cast<double>(s.size()) + 1)
             a.Domain(1, "start is outside the string");
         if (n < 0 || p + n - 1 > static_cast<double>(s.size()))
             a.Domain(2, "length runs past the end of the string");
         return Str(a.in, s.substr(static_cast<std::size_t>(p) - 1, static_cast<std::size_t>(n)));
     },
     false},
    {"tan", 1, 1, Unary<Tan>, false},
    {"tanh", 1, 1, Unary<Tanh>, false},
    {"trace", 3, 4, Trace, true},
    {"val", 1, 1,
     [](Args& a) {
         // Like POV-Ray (and C's strtod): the longest numeric prefix, 0 when there is none.
         return Value::Float(std::strtod(a.S(0).c_str(), nullptr));
     },
     false},
    {"vaxis_rotate", 3, 3,
     [](Args& a) {
         glm::dvec3 axis = a.V(1);
         if (glm::length(axis) == 0) a.Domain(1, "the axis is a zero vector");
         return Vec3(scene::Transform::RotateAxis(axis, a.F(2)).ApplyVector(a.V(0)));
     },
     false},
    {"vcross", 2, 2, [](Args& a) { return Vec3(glm::cross(a.V(0), a.V(1))); }, false},
    {"vdot", 2, 2, [](Args& a) { return Finite(a, glm::dot(a.V(0), a.V(1))); }, false},
    {"vlength", 1, 1, [](Args& a) { return Finite(a, glm::length(a.V(0))); }, false},
    {"vnormalize", 1, 1,
     [](Args& a) {
         glm::dvec3 v = a.V(0);
         double len = glm::length(v);
         if (len == 0) {
             // POV-Ray warns and returns the zero vector.
             a.in.Warn(a.Range(0), "vnormalize of a zero-length vector gives <0, 0, 0>");
             return Vec3(v);
         }
         return Vec3(v / len);
     },
     false},
    {"vrotate", 2, 2,
     [](Args& a) { return Vec3(scene::Transform::RotateEuler(a.V(1)).ApplyVector(a.V(0))); },
     false},
    {"vstr", 5, 5,
     [](Args& a) {
         int n = a.Int(0);
         if (n < 1 || n > 5) a.Domain(0, "the number of components must be 1 to 5");
         const Value& vec = a.v[1];
         if (!vec.IsNumeric()) a.Wrong(1, "a vector");
         const std::string& sep = a.S(2);
         int width = a.Int(3), precision = a.Int(4);
         std::string s;
         for (int i = 0; i < n; ++i) {
             // A float is its first component only, the rest 0, as POV-Ray 3.7 prints it
             // (vstr(3, 90, ...) is "90,0,0": math.inc's VRotationD returns a float).
             double c = vec.Is(ValueKind::Float) ? (i == 0 ? vec.AsFloat() : 0)
                                                 : (i < vec.Dims() ? vec.Num(i) : 0);
             if (i) s += sep;
             s += FormatNumber(c, width, precision);
         }
         return Str(a.in, std::move(s));
     },
     false},
};

}  // namespace

std::string FormatNumber(double value, int width, int precision) {
    if (precision < 0) precision = 6;
    precision = std::min(precision, 40);
    int w = std::min(std::abs(width), 200);
    char buf[512];
    if (width < 0)
        std::snprintf(buf, sizeof buf, "%0*.*f", w, precision, value);
    else
        std::snprintf(buf, sizeof buf, "%*.*f", w, precision, value);
    return buf;
}

int FindConstant(std::string_view name) {
    auto it = std::lower_bound(std::begin(kConstants), std::end(kConstants), name,
                               [](const Constant& c, std::string_view n) { return c.name < n; });
    if (it != std::end(kConstants) && it->name == name)
        return static_cast<int>(it - std::begin(kConstants));
    return -1;
}

Value ConstantValue(int index, const Interp& in) { return kConstants[index].get(in); }

int FindFunction(std::string_view name) {
    auto it = std::lower_bound(std::begin(kFunctions), std::end(kFunctions), name,
                               [](const Function& f, std::string_view n) { return f.name < n; });
    if (it != std::end(kFunctions) && it->name == name)
        return static_cast<int>(it - std::begin(kFunctions));
    return -1;
}

Value CallFunction(int index, Interp& in, const grammar::Expr& call) {
    const Function& f = kFunctions[index];
    int n = static_cast<int>(call.args.size());
    if (n < f.minArgs || (f.maxArgs >= 0 && n > f.maxArgs)) {
        std::string expected = f.maxArgs < 0 ? fmt::format("at least {}", f.minArgs)
                               : f.minArgs == f.maxArgs
                                   ? fmt::format("{}", f.minArgs)
                                   : fmt::format("{} or {}", f.minArgs, f.maxArgs);
        bool singular = f.minArgs == 1 && (f.maxArgs == 1 || f.maxArgs < 0);
        in.Fail(call.range, fmt::format("'{}' takes {} argument{}, not {}", f.name, expected,
                                        singular ? "" : "s", n));
    }
    Args a{in, call, {}};
    if (!f.lazy) {
        a.v.reserve(call.args.size());
        for (const grammar::ExprPtr& arg : call.args) a.v.push_back(in.Eval(*arg));
    }
    return f.impl(a);
}

std::vector<std::string_view> BuiltinNames() {
    std::vector<std::string_view> names;
    for (const Constant& c : kConstants) names.push_back(c.name);
    for (const Function& f : kFunctions) names.push_back(f.name);
    return names;
}

}  // namespace snell::interp
