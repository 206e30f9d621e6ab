#include "function/program.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace snell::fn {

EvalCounter& ThreadEvalCounter() {
    thread_local EvalCounter counter;
    return counter;
}

namespace {

// The operations in double, as POV-Ray's function VM computes them.
struct D {
    using T = double;
    static T Bool(bool b) { return b ? 1.0 : 0.0; }
    static T Less(T a, T b) { return Bool(a < b); }
    static T LessEqual(T a, T b) { return Bool(a <= b); }
    static T Greater(T a, T b) { return Bool(a > b); }
    static T GreaterEqual(T a, T b) { return Bool(a >= b); }
    static T Equal(T a, T b) { return Bool(a == b); }
    static T NotEqual(T a, T b) { return Bool(a != b); }
    static T And(T a, T b) { return Bool(a != 0 && b != 0); }
    static T Or(T a, T b) { return Bool(a != 0 || b != 0); }
    static T Not(T a) { return Bool(a == 0); }
    static T Select3(T a, T b, T c) { return a < 0 ? b : c; }
    static T Select4(T a, T b, T c, T d) { return a < 0 ? b : a == 0 ? c : d; }
    static T Cond(T a, T b, T c) { return a != 0 ? b : c; }
    static T Sqr(T a) { return a * a; }
    static T Min(T a, T b) { return std::min(a, b); }
    static T Max(T a, T b) { return std::max(a, b); }
    static T Abs(T a) { return std::abs(a); }
    static T Sqrt(T a) { return std::sqrt(a); }
    static T Exp(T a) { return std::exp(a); }
    static T Log(T a) { return std::log(a); }
    static T Log10(T a) { return std::log10(a); }
    static T Pow(T a, T b) { return std::pow(a, b); }
    static T Sin(T a) { return std::sin(a); }
    static T Cos(T a) { return std::cos(a); }
    static T Tan(T a) { return std::tan(a); }
    static T Asin(T a) { return std::asin(a); }
    static T Acos(T a) { return std::acos(a); }
    static T Atan(T a) { return std::atan(a); }
    static T Atan2(T a, T b) { return std::atan2(a, b); }
    static T Sinh(T a) { return std::sinh(a); }
    static T Cosh(T a) { return std::cosh(a); }
    static T Tanh(T a) { return std::tanh(a); }
    static T Asinh(T a) { return std::asinh(a); }
    static T Acosh(T a) { return std::acosh(a); }
    static T Atanh(T a) { return std::atanh(a); }
    static T Floor(T a) { return std::floor(a); }
    static T Ceil(T a) { return std::ceil(a); }
    static T Int(T a) { return std::trunc(a); }
    static T Mod(T a, T b) { return std::fmod(a, b); }
    static T Internal(const InternalFunction& f, const T* args) { return f.eval(args); }
};

// The same operations on intervals. Comparisons give [0, 0], [1, 1] or [0, 1].
struct I {
    using T = Interval;
    static T Maybe() { return {0.0, 1.0}; }
    static T Bool(bool b) { return b ? T(1.0) : T(0.0); }
    static T Less(T a, T b) { return a.hi < b.lo ? T(1.0) : a.lo >= b.hi ? T(0.0) : Maybe(); }
    static T LessEqual(T a, T b) { return a.hi <= b.lo ? T(1.0) : a.lo > b.hi ? T(0.0) : Maybe(); }
    static T Greater(T a, T b) { return Less(b, a); }
    static T GreaterEqual(T a, T b) { return LessEqual(b, a); }
    static T Equal(T a, T b) {
        if (a.IsPoint() && b.IsPoint()) return Bool(a.lo == b.lo);
        return a.hi < b.lo || b.hi < a.lo ? T(0.0) : Maybe();
    }
    static T NotEqual(T a, T b) { return Not(Equal(a, b)); }
    static bool SurelyNonZero(T a) { return a.lo > 0 || a.hi < 0; }
    static bool SurelyZero(T a) { return a.lo == 0 && a.hi == 0; }
    static T And(T a, T b) {
        if (SurelyZero(a) || SurelyZero(b)) return T(0.0);
        return SurelyNonZero(a) && SurelyNonZero(b) ? T(1.0) : Maybe();
    }
    static T Or(T a, T b) {
        if (SurelyNonZero(a) || SurelyNonZero(b)) return T(1.0);
        return SurelyZero(a) && SurelyZero(b) ? T(0.0) : Maybe();
    }
    static T Not(T a) { return SurelyZero(a) ? T(1.0) : SurelyNonZero(a) ? T(0.0) : Maybe(); }
    static T Select3(T a, T b, T c) { return a.hi < 0 ? b : a.lo >= 0 ? c : Hull(b, c); }
    static T Select4(T a, T b, T c, T d) {
        if (a.hi < 0) return b;
        if (a.lo > 0) return d;
        if (SurelyZero(a)) return c;
        T r = a.lo < 0 ? Hull(b, c) : c;
        return a.hi > 0 ? Hull(r, d) : r;
    }
    static T Cond(T a, T b, T c) { return SurelyNonZero(a) ? b : SurelyZero(a) ? c : Hull(b, c); }
    static T Sqr(T a) { return fn::Sqr(a); }
    static T Min(T a, T b) { return fn::Min(a, b); }
    static T Max(T a, T b) { return fn::Max(a, b); }
    static T Abs(T a) { return fn::Abs(a); }
    static T Sqrt(T a) { return fn::Sqrt(a); }
    static T Exp(T a) { return fn::Exp(a); }
    static T Log(T a) { return fn::Log(a); }
    static T Log10(T a) {
        if (a.lo <= 0) return T::Entire();
        return Increasing(a, [](double v) { return std::log10(v); });
    }
    static T Pow(T a, T b) { return fn::Pow(a, b); }
    static T Sin(T a) { return fn::Sin(a); }
    static T Cos(T a) { return fn::Cos(a); }
    static T Tan(T a) { return fn::Tan(a); }
    static T Asin(T a) { return fn::Asin(a); }
    static T Acos(T a) { return fn::Acos(a); }
    static T Atan(T a) {
        return Increasing(a, [](double v) { return std::atan(v); });
    }
    static T Atan2(T a, T b) { return fn::Atan2(a, b); }
    static T Sinh(T a) {
        return Increasing(a, [](double v) { return std::sinh(v); });
    }
    static T Cosh(T a) {
        T m = fn::Abs(a);
        T r = Increasing(m, [](double v) { return std::cosh(v); });
        r.lo = std::max(r.lo, 1.0);
        return r;
    }
    static T Tanh(T a) {
        return Increasing(a, [](double v) { return std::tanh(v); });
    }
    static T Asinh(T a) {
        return Increasing(a, [](double v) { return std::asinh(v); });
    }
    static T Acosh(T a) {
        if (a.lo < 1) return T::Entire();
        return Increasing(a, [](double v) { return std::acosh(v); });
    }
    static T Atanh(T a) {
        if (a.lo <= -1 || a.hi >= 1) return T::Entire();
        return Increasing(a, [](double v) { return std::atanh(v); });
    }
    static T Floor(T a) { return fn::Floor(a); }
    static T Ceil(T a) { return {std::ceil(a.lo), std::ceil(a.hi)}; }
    static T Int(T a) { return {std::trunc(a.lo), std::trunc(a.hi)}; }
    static T Mod(T a, T b) { return fn::Mod(a, b); }
    static T Internal(const InternalFunction& f, const T* args) {
        if (f.evalInterval) return f.evalInterval(args);
        bool points = true;
        double p[16];
        for (int i = 0; i < f.arity && i < 16; ++i) {
            points = points && args[i].IsPoint();
            p[i] = args[i].lo;
        }
        return points ? T(f.eval(p)) : T::Entire();
    }
};

template <class A>
typename A::T Run(const Program& prog, const typename A::T* params) {
    using T = typename A::T;
    constexpr int kStack = 256;
    std::array<T, kStack> small;
    std::vector<T> large;
    T* s = small.data();
    int n = prog.SlotCount();
    if (n > kStack) {
        large.resize(static_cast<std::size_t>(n));
        s = large.data();
    }
    int np = prog.ParamCount();
    for (int i = 0; i < np; ++i) s[i] = params[i];
    T* out = s + np;
    for (const Instr& in : prog.code) {
        const T& a = s[in.a];
        switch (in.op) {
            case Op::Const:
                *out = T(prog.constants[static_cast<std::size_t>(in.a)]);
                break;
            case Op::Add:
                *out = a + s[in.b];
                break;
            case Op::Sub:
                *out = a - s[in.b];
                break;
            case Op::Mul:
                *out = a * s[in.b];
                break;
            case Op::Div:
                *out = a / s[in.b];
                break;
            case Op::Neg:
                *out = -a;
                break;
            case Op::Sqr:
                *out = A::Sqr(a);
                break;
            case Op::Less:
                *out = A::Less(a, s[in.b]);
                break;
            case Op::LessEqual:
                *out = A::LessEqual(a, s[in.b]);
                break;
            case Op::Greater:
                *out = A::Greater(a, s[in.b]);
                break;
            case Op::GreaterEqual:
                *out = A::GreaterEqual(a, s[in.b]);
                break;
            case Op::Equal:
                *out = A::Equal(a, s[in.b]);
                break;
            case Op::NotEqual:
                *out = A::NotEqual(a, s[in.b]);
                break;
            case Op::And:
                *out = A::And(a, s[in.b]);
                break;
            case Op::Or:
                *out = A::Or(a, s[in.b]);
                break;
            case Op::Not:
                *out = A::Not(a);
                break;
            case Op::Select3:
                *out = A::Select3(a, s[in.b], s[in.c]);
                break;
            case Op::Select4:
                *out = A::Select4(a, s[in.b], s[in.c], s[in.d]);
                break;
            case Op::Cond:
                *out = A::Cond(a, s[in.b], s[in.c]);
                break;
            case Op::Min:
                *out = A::Min(a, s[in.b]);
                break;
            case Op::Max:
                *out = A::Max(a, s[in.b]);
                break;
            case Op::Abs:
                *out = A::Abs(a);
                break;
            case Op::Sqrt:
                *out = A::Sqrt(a);
                break;
            case Op::Exp:
                *out = A::Exp(a);
                break;
            case Op::Log:
                *out = A::Log(a);
                break;
            case Op::Log10:
                *out = A::Log10(a);
                break;
            case Op::Pow:
                *out = A::Pow(a, s[in.b]);
                break;
            case Op::PowInt:
                if constexpr (std::is_same_v<T, double>)
                    *out = std::pow(a, static_cast<double>(in.b));
                else
                    *out = fn::PowInt(a, in.b);
                break;
            case Op::Sin:
                *out = A::Sin(a);
                break;
            case Op::Cos:
                *out = A::Cos(a);
                break;
            case Op::Tan:
                *out = A::Tan(a);
                break;
            case Op::Asin:
                *out = A::Asin(a);
                break;
            case Op::Acos:
                *out = A::Acos(a);
                break;
            case Op::Atan:
                *out = A::Atan(a);
                break;
            case Op::Atan2:
                *out = A::Atan2(a, s[in.b]);
                break;
            case Op::Sinh:
                *out = A::Sinh(a);
                break;
            case Op::Cosh:
                *out = A::Cosh(a);
                break;
            case Op::Tanh:
                *out = A::Tanh(a);
                break;
            case Op::Asinh:
                *out = A::Asinh(a);
                break;
            case Op::Acosh:
                *out = A::Acosh(a);
                break;
            case Op::Atanh:
                *out = A::Atanh(a);
                break;
            case Op::Floor:
                *out = A::Floor(a);
                break;
            case Op::Ceil:
                *out = A::Ceil(a);
                break;
            case Op::Int:
                *out = A::Int(a);
                break;
            case Op::Mod:
                *out = A::Mod(a, s[in.b]);
                break;
            case Op::Degrees:
                *out = a * T(180.0 / std::numbers::pi);
                break;
            case Op::Radians:
                *out = a * T(std::numbers::pi / 180.0);
                break;
            case Op::Internal: {
                const InternalFunction* f = FindInternal(in.b);
                T argv[16];
                for (int i = 0; i < in.argc && i < 16; ++i)
                    argv[i] = s[prog.args[static_cast<std::size_t>(in.a + i)]];
                *out = A::Internal(*f, argv);
                break;
            }
        }
        ++out;
    }
    return s[prog.result];
}

}  // namespace

double Program::Eval(const double* a) const {
    ++ThreadEvalCounter().point;
    return Run<D>(*this, a);
}

Interval Program::Eval(const Interval* a) const {
    ++ThreadEvalCounter().interval;
    return Run<I>(*this, a);
}

double Program::Eval3(double x, double y, double z) const {
    double a[16] = {x, y, z};
    if (ParamCount() <= 16) return Eval(a);
    std::vector<double> v(static_cast<std::size_t>(ParamCount()), 0.0);
    v[0] = x, v[1] = y, v[2] = z;
    return Eval(v.data());
}

Interval Program::Eval3(const Interval& x, const Interval& y, const Interval& z) const {
    Interval a[16] = {x, y, z};
    if (ParamCount() <= 16) return Eval(a);
    std::vector<Interval> v(static_cast<std::size_t>(ParamCount()), Interval(0.0));
    v[0] = x, v[1] = y, v[2] = z;
    return Eval(v.data());
}

// ------------------------------------------------------------------------------ printing

namespace {

std::string Number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = buf;
    return v < 0 ? "(" + s + ")" : s;
}

const char* CallName(Op op) {
    switch (op) {
        case Op::Min:
            return "min";
        case Op::Max:
            return "max";
        case Op::Abs:
            return "abs";
        case Op::Sqrt:
            return "sqrt";
        case Op::Exp:
            return "exp";
        case Op::Log:
            return "ln";
        case Op::Log10:
            return "log";
        case Op::Pow:
            return "pow";
        case Op::Sin:
            return "sin";
        case Op::Cos:
            return "cos";
        case Op::Tan:
            return "tan";
        case Op::Asin:
            return "asin";
        case Op::Acos:
            return "acos";
        case Op::Atan:
            return "atan";
        case Op::Atan2:
            return "atan2";
        case Op::Sinh:
            return "sinh";
        case Op::Cosh:
            return "cosh";
        case Op::Tanh:
            return "tanh";
        case Op::Asinh:
            return "asinh";
        case Op::Acosh:
            return "acosh";
        case Op::Atanh:
            return "atanh";
        case Op::Floor:
            return "floor";
        case Op::Ceil:
            return "ceil";
        case Op::Int:
            return "int";
        case Op::Mod:
            return "mod";
        case Op::Degrees:
            return "degrees";
        case Op::Radians:
            return "radians";
        case Op::Select3:
        case Op::Select4:
            return "select";
        default:
            return nullptr;
    }
}

const char* Infix(Op op) {
    switch (op) {
        case Op::Add:
            return "+";
        case Op::Sub:
            return "-";
        case Op::Mul:
            return "*";
        case Op::Div:
            return "/";
        case Op::Less:
            return "<";
        case Op::LessEqual:
            return "<=";
        case Op::Greater:
            return ">";
        case Op::GreaterEqual:
            return ">=";
        case Op::Equal:
            return "=";
        case Op::NotEqual:
            return "!=";
        case Op::And:
            return "&";
        case Op::Or:
            return "|";
        default:
            return nullptr;
    }
}

}  // namespace

std::string Program::ToPov() const {
    // Each slot's text, fully parenthesised (shared subexpressions print once per use).
    std::vector<std::string> text(static_cast<std::size_t>(SlotCount()));
    for (int i = 0; i < ParamCount(); ++i)
        text[static_cast<std::size_t>(i)] = params[static_cast<std::size_t>(i)];
    auto t = [&](std::int32_t slot) -> const std::string& {
        return text[static_cast<std::size_t>(slot)];
    };
    for (std::size_t k = 0; k < code.size(); ++k) {
        const Instr& in = code[k];
        std::string s;
        if (in.op == Op::Const) {
            s = Number(constants[static_cast<std::size_t>(in.a)]);
        } else if (const char* op = Infix(in.op)) {
            s = "(" + t(in.a) + " " + op + " " + t(in.b) + ")";
        } else if (in.op == Op::Neg) {
            s = "(-" + t(in.a) + ")";
        } else if (in.op == Op::Not) {
            s = "(!" + t(in.a) + ")";
        } else if (in.op == Op::Sqr) {
            s = "(" + t(in.a) + " * " + t(in.a) + ")";
        } else if (in.op == Op::PowInt) {
            s = "pow(" + t(in.a) + ", " + std::to_string(in.b) + ")";
        } else if (in.op == Op::Cond) {
            s = "(" + t(in.a) + " ? " + t(in.b) + " : " + t(in.c) + ")";
        } else if (in.op == Op::Internal) {
            s = std::string(FindInternal(in.b)->name) + "(";
            for (int i = 0; i < in.argc; ++i)
                s += (i ? ", " : "") + t(args[static_cast<std::size_t>(in.a + i)]);
            s += ")";
        } else {
            s = std::string(CallName(in.op)) + "(" + t(in.a);
            bool two = in.op == Op::Min || in.op == Op::Max || in.op == Op::Pow ||
                       in.op == Op::Atan2 || in.op == Op::Mod;
            if (two || in.op == Op::Select3 || in.op == Op::Select4) s += ", " + t(in.b);
            if (in.op == Op::Select3 || in.op == Op::Select4) s += ", " + t(in.c);
            if (in.op == Op::Select4) s += ", " + t(in.d);
            s += ")";
        }
        text[static_cast<std::size_t>(ParamCount()) + k] = std::move(s);
    }
    return t(result);
}

}  // namespace snell::fn
