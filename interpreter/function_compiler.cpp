// The function language: `function [(a, b, ...)] { expression }` compiled to fn::Program.
//
// Inside a function, the parameters (x, y, z unless listed; u and v alias x and y) are the
// only variables. Every other identifier is read once, when the function is compiled, as
// POV-Ray does: declared floats, vector components (`V.x`), built-in constants, and other
// functions, which are inlined. Operators: + - * / unary - + !, < <= > >= = != & |, ?:.
// Built-ins: abs acos acosh asin asinh atan atan2 atanh ceil cos cosh degrees exp floor int
// ln log max min mod pow radians select sin sinh sqrt tan tanh, and `internal(N)` (the body
// of functions.inc's declarations).

#include "interpreter/function_compiler.h"

#include "interpreter/engine.h"

#include "interpreter/builder.h"
#include "interpreter/builtins.h"
#include "interpreter/evaluator.h"
#include "interpreter/registry.h"

#include <fmt/format.h>

#include <cmath>
#include <string_view>
#include <unordered_map>

namespace snell::interp {

namespace {

using grammar::Expr;
using K = grammar::Expr::Kind;
using fn::Instr;
using fn::Op;

struct BuiltinOp {
    std::string_view name;
    Op op;
    int minArgs, maxArgs;  ///< maxArgs -1: any number (min, max)
};

constexpr BuiltinOp kBuiltins[] = {
    {"abs", Op::Abs, 1, 1},         {"acos", Op::Acos, 1, 1},      {"acosh", Op::Acosh, 1, 1},
    {"asin", Op::Asin, 1, 1},       {"asinh", Op::Asinh, 1, 1},    {"atan", Op::Atan, 1, 1},
    {"atan2", Op::Atan2, 2, 2},     {"atanh", Op::Atanh, 1, 1},    {"ceil", Op::Ceil, 1, 1},
    {"cos", Op::Cos, 1, 1},         {"cosh", Op::Cosh, 1, 1},      {"degrees", Op::Degrees, 1, 1},
    {"exp", Op::Exp, 1, 1},         {"floor", Op::Floor, 1, 1},    {"int", Op::Int, 1, 1},
    {"ln", Op::Log, 1, 1},          {"log", Op::Log10, 1, 1},      {"max", Op::Max, 2, -1},
    {"min", Op::Min, 2, -1},        {"mod", Op::Mod, 2, 2},        {"pow", Op::Pow, 2, 2},
    {"radians", Op::Radians, 1, 1}, {"select", Op::Select3, 3, 4}, {"sin", Op::Sin, 1, 1},
    {"sinh", Op::Sinh, 1, 1},       {"sqrt", Op::Sqrt, 1, 1},      {"tan", Op::Tan, 1, 1},
    {"tanh", Op::Tanh, 1, 1},
};

const BuiltinOp* FindBuiltin(std::string_view name) {
    for (const BuiltinOp& b : kBuiltins)
        if (b.name == name) return &b;
    return nullptr;
}

class Compiler {
  public:
    Compiler(fn::Program& p, NameResolver& names) : p(p), names(names) {}

    void SetParams(const Expr& block) {
        if (block.args.empty()) {
            p.params = {"x", "y", "z"};
            slots = {{"x", 0}, {"y", 1}, {"z", 2}, {"u", 0}, {"v", 1}};
            return;
        }
        for (const auto& a : block.args) {
            if (a->kind != K::Ident) names.Fail(a->range, "a function parameter must be a name");
            if (slots.count(a->text))
                names.Fail(a->range, fmt::format("parameter '{}' is listed twice", a->text));
            slots[a->text] = static_cast<std::int32_t>(p.params.size());
            p.params.push_back(a->text);
        }
    }

    std::int32_t Compile(const Expr& e) {
        switch (e.kind) {
            case K::Number:
                return Const(e.number);
            case K::Ident:
                return Ident(e);
            case K::Unary: {
                std::int32_t a = Compile(*e.args[0]);
                if (e.unaryOp == grammar::UnaryOp::Plus) return a;
                return Emit({e.unaryOp == grammar::UnaryOp::Negate ? Op::Neg : Op::Not, 0, a});
            }
            case K::Binary:
                return Binary(e);
            case K::Ternary: {
                std::int32_t c = Compile(*e.args[0]);
                std::int32_t a = Compile(*e.args[1]);
                std::int32_t b = Compile(*e.args[2]);
                return Emit({Op::Cond, 0, c, a, b});
            }
            case K::Call:
                return Call(e);
            case K::Member:
                return Member(e);
            case K::Block:
                names.Unsupported(e.range,
                                  fmt::format("'{}' inside a function is not supported yet "
                                              "(pattern, pigment and transform functions)",
                                              e.text));
            default:
                names.Fail(e.range,
                           "this cannot be used inside a function (only float "
                           "expressions: numbers, parameters, operators and calls)");
        }
    }

    /// Inlines `callee` on the argument slots.
    std::int32_t Inline(const fn::Program& callee, const std::vector<std::int32_t>& argv) {
        std::int32_t np = callee.ParamCount();
        std::int32_t base = static_cast<std::int32_t>(p.ParamCount() + p.code.size());
        auto map = [&](std::int32_t s) {
            return s < np ? argv[static_cast<std::size_t>(s)] : base + (s - np);
        };
        for (const Instr& in : callee.code) {
            Instr out = in;
            switch (in.op) {
                case Op::Const:
                    out.a = static_cast<std::int32_t>(p.constants.size());
                    p.constants.push_back(callee.constants[static_cast<std::size_t>(in.a)]);
                    break;
                case Op::Internal:
                    out.a = static_cast<std::int32_t>(p.args.size());
                    for (int i = 0; i < in.argc; ++i)
                        p.args.push_back(map(callee.args[static_cast<std::size_t>(in.a + i)]));
                    break;
                case Op::PowInt:
                    out.a = map(in.a);
                    break;
                default:
                    out.a = map(in.a);
                    out.b = map(in.b);
                    out.c = map(in.c);
                    out.d = map(in.d);
            }
            p.code.push_back(out);
        }
        return map(callee.result);
    }

    std::int32_t Emit(Instr in) {
        p.code.push_back(in);
        return static_cast<std::int32_t>(p.ParamCount() + p.code.size() - 1);
    }

    std::int32_t Const(double v) {
        p.constants.push_back(v);
        return Emit({Op::Const, 0, static_cast<std::int32_t>(p.constants.size() - 1)});
    }

    fn::Program& p;

  private:
    std::int32_t Ident(const Expr& e) {
        auto it = slots.find(e.text);
        if (it != slots.end()) return it->second;
        Value v = names.Lookup(e);
        switch (v.Kind()) {
            case ValueKind::Float:
                return Const(v.AsFloat());
            case ValueKind::None:
                names.Fail(e.range, fmt::format("undeclared identifier '{}' in a function (the "
                                                "parameters are {})",
                                                e.text, ParamList()));
            case ValueKind::Function:
                names.Fail(e.range, fmt::format("function '{}' is called with arguments: "
                                                "{}(x, y, z)",
                                                e.text, e.text));
            default:
                names.Fail(e.range, fmt::format("'{}' is {}; a function can only use floats "
                                                "(a vector's component: {}.x)",
                                                e.text, Describe(v), e.text));
        }
    }

    std::string ParamList() const {
        std::string s;
        for (const auto& name : p.params) s += (s.empty() ? "" : ", ") + name;
        return s;
    }

    std::int32_t Binary(const Expr& e) {
        using B = grammar::BinaryOp;
        std::int32_t a = Compile(*e.args[0]);
        std::int32_t b = Compile(*e.args[1]);
        Op op = Op::Add;
        switch (e.binaryOp) {
            case B::Add:
                op = Op::Add;
                break;
            case B::Sub:
                op = Op::Sub;
                break;
            case B::Mul:
                if (a == b) return Emit({Op::Sqr, 0, a});
                op = Op::Mul;
                break;
            case B::Div:
                op = Op::Div;
                break;
            case B::Less:
                op = Op::Less;
                break;
            case B::LessEqual:
                op = Op::LessEqual;
                break;
            case B::Greater:
                op = Op::Greater;
                break;
            case B::GreaterEqual:
                op = Op::GreaterEqual;
                break;
            case B::Equal:
                op = Op::Equal;
                break;
            case B::NotEqual:
                op = Op::NotEqual;
                break;
            case B::And:
                op = Op::And;
                break;
            case B::Or:
                op = Op::Or;
                break;
        }
        return Emit({op, 0, a, b});
    }

    /// The constant value of slot `s`, if it is one.
    bool ConstantOf(std::int32_t s, double* v) const {
        std::int32_t k = s - p.ParamCount();
        if (k < 0) return false;
        const Instr& in = p.code[static_cast<std::size_t>(k)];
        if (in.op != Op::Const) return false;
        *v = p.constants[static_cast<std::size_t>(in.a)];
        return true;
    }

    std::int32_t Call(const Expr& e) {
        support::SourceRange at = e.nameRange.IsValid() ? e.nameRange : e.range;
        int n = static_cast<int>(e.args.size());
        if (e.text == "internal")
            names.Fail(at, "internal(N) can only be the whole body of a function");
        if (const BuiltinOp* b = FindBuiltin(e.text)) {
            if (n < b->minArgs || (b->maxArgs >= 0 && n > b->maxArgs))
                names.Fail(at, fmt::format("'{}' takes {} argument{} here, not {}", e.text,
                                           b->minArgs == b->maxArgs
                                               ? std::to_string(b->minArgs)
                                               : fmt::format("{} or more", b->minArgs),
                                           b->minArgs == 1 && b->maxArgs == 1 ? "" : "s", n));
            std::vector<std::int32_t> a;
            for (const auto& arg : e.args) a.push_back(Compile(*arg));
            if (b->op == Op::Min || b->op == Op::Max) {
                std::int32_t r = a[0];
                for (int i = 1; i < n; ++i) r = Emit({b->op, 0, r, a[static_cast<std::size_t>(i)]});
                return r;
            }
            if (b->op == Op::Select3)
                return n == 3 ? Emit({Op::Select3, 0, a[0], a[1], a[2]})
                              : Emit({Op::Select4, 0, a[0], a[1], a[2], a[3]});
            double k;
            if (b->op == Op::Pow && ConstantOf(a[1], &k) && k == std::round(k) &&
                std::abs(k) <= 64) {
                if (k == 2) return Emit({Op::Sqr, 0, a[0]});
                return Emit({Op::PowInt, 0, a[0], static_cast<std::int32_t>(k)});
            }
            return Emit({b->op, 0, a[0], n > 1 ? a[1] : 0});
        }
        if (slots.count(e.text))
            names.Fail(at, fmt::format("'{}' is a parameter, not a function", e.text));
        Value v = names.Lookup(e);
        if (v.Is(ValueKind::None)) names.Fail(at, fmt::format("unknown function '{}'", e.text));
        if (!v.Is(ValueKind::Function))
            names.Fail(at, fmt::format("'{}' is {}, not a function", e.text, Describe(v)));
        const auto& callee = v.Payload<fn::Program>();
        if (n != callee.ParamCount())
            names.Fail(at,
                       fmt::format("function '{}' takes {} argument{}, not {}", e.text,
                                   callee.ParamCount(), callee.ParamCount() == 1 ? "" : "s", n));
        std::vector<std::int32_t> a;
        for (const auto& arg : e.args) a.push_back(Compile(*arg));
        return Inline(callee, a);
    }

    std::int32_t Member(const Expr& e) {
        const Expr& base = *e.args[0];
        if (base.kind != K::Ident || slots.count(base.text))
            names.Unsupported(e.range,
                              "vector functions ('.x' of a function value) are not "
                              "supported yet");
        Value v = names.Lookup(base);
        if (!v.Is(ValueKind::Vector) && !v.Is(ValueKind::Colour))
            names.Fail(e.range, fmt::format("'.{}' needs a vector, '{}' is {}", e.text, base.text,
                                            Describe(v)));
        static const std::unordered_map<std::string_view, int> kIndex = {
            {"x", 0}, {"u", 0},    {"red", 0}, {"y", 1},      {"v", 1},       {"green", 1},
            {"z", 2}, {"blue", 2}, {"t", 3},   {"filter", 3}, {"transmit", 4}};
        auto it = kIndex.find(e.text);
        if (it == kIndex.end() || it->second >= v.Dims())
            names.Fail(e.range, fmt::format("'{}' has no component '{}'", base.text, e.text));
        return Const(v.Num(it->second));
    }

    NameResolver& names;
    std::unordered_map<std::string, std::int32_t> slots;
};

/// `function { internal(N) }`: x, y, z and the internal function's extra parameters.
bool CompileInternal(const Expr& body, fn::Program& p, NameResolver& names) {
    if (body.kind != K::Call || body.text != "internal") return false;
    if (body.args.size() != 1 || body.args[0]->kind != K::Number)
        names.Fail(body.range, "internal() takes the number of a built-in function");
    int number = static_cast<int>(body.args[0]->number);
    const fn::InternalFunction* f = fn::FindInternal(number);
    if (!f) names.Fail(body.range, fmt::format("there is no internal function {}", number));
    if (!f->eval)
        names.Unsupported(body.range, fmt::format("internal function {} ({}) is not supported "
                                                  "yet",
                                                  number, f->name));
    p.params = {"x", "y", "z"};
    for (int i = 3; i < f->arity; ++i) p.params.push_back(fmt::format("p{}", i - 3));
    p.args.clear();
    for (int i = 0; i < f->arity; ++i) p.args.push_back(i);
    p.code.push_back({Op::Internal, static_cast<std::uint8_t>(f->arity), 0, number});
    p.result = f->arity;
    return true;
}

}  // namespace

std::shared_ptr<const fn::Program> CompileFunction(const grammar::Expr& block,
                                                   NameResolver& names) {
    auto p = std::make_shared<fn::Program>();
    const grammar::Expr* body = nullptr;
    for (const grammar::Item& item : block.body) {
        if (item.kind != grammar::Item::Kind::Expr || !item.expr)
            names.Fail(item.range,
                       "a function body is one expression (directives and "
                       "keywords are not allowed here)");
        if (body) names.Fail(item.range, "a function body is one expression; this is a second");
        body = item.expr.get();
    }
    if (!body) names.Fail(block.range, "the function has no body");
    if (CompileInternal(*body, *p, names)) {
        if (!block.args.empty())
            names.Fail(block.args[0]->range,
                       "internal functions take x, y, z and their own "
                       "parameters");
        return p;
    }
    Compiler c(*p, names);
    c.SetParams(block);
    p->result = c.Compile(*body);
    if (p->code.empty())  // `function { x }`: the result is a parameter
        p->result = c.Emit({Op::Add, 0, p->result, c.Const(0.0)});
    return p;
}

// ------------------------------------------------------------------------------ the interpreter's
// side

namespace {

/// Names as the interpreter sees them at the point the function is compiled.
class InterpResolver final : public NameResolver {
  public:
    explicit InterpResolver(Interp& in) : in(in) {}
    Value Lookup(const grammar::Expr& e) override {
        if (e.kind == K::Ident) {
            int c = FindConstant(e.text);
            if (c >= 0) return ConstantValue(c, in);
        }
        // The value the name had where the function was written (the engine binds it).
        const Value* v = Engine::BoundValue(e);
        if (!v) return {};
        if (v->Is(ValueKind::Deferred)) in.UseDeferred(*v, e.text, e.range);
        if (v->Is(ValueKind::Error)) throw EvalError{};
        return *v;
    }
    void ReportError(support::SourceRange at, std::string message) override {
        in.Fail(at, std::move(message));
    }
    void ReportUnsupported(support::SourceRange at, std::string message) override {
        in.FailUnsupported(at, std::move(message));
    }

  private:
    Interp& in;
};

/// function [(params)] { expression }
Value BuildFunction(Interp& in, Stream&, const grammar::Expr& block, const BlockState*) {
    InterpResolver names(in);
    std::shared_ptr<const fn::Program> p = CompileFunction(block, names);
    return Value::Block(ValueKind::Function, std::const_pointer_cast<fn::Program>(p));
}

const KeywordInfo kFunctionKeywords[] = {
    {"function", 0, nullptr, BuildFunction, "function [(a, b, ...)] { expression }",
     "a user function of x, y, z (or the listed parameters), for isosurfaces and calls"},
};

}  // namespace

std::span<const KeywordInfo> FunctionKeywords() { return kFunctionKeywords; }

Value CallFunctionValue(Interp& in, const grammar::Expr& call, const Value& function) {
    const auto& p = function.Payload<fn::Program>();
    support::SourceRange at = call.nameRange.IsValid() ? call.nameRange : call.range;
    if (static_cast<int>(call.args.size()) != p.ParamCount())
        in.Fail(at, fmt::format("function '{}' takes {} argument{}, not {}", call.text,
                                p.ParamCount(), p.ParamCount() == 1 ? "" : "s", call.args.size()));
    std::vector<double> args;
    args.reserve(call.args.size());
    for (const auto& a : call.args)
        args.push_back(in.EvalFloat(*a, fmt::format("an argument of '{}'", call.text)));
    return Value::Float(p.Eval(args.data()));
}

}  // namespace snell::interp
