#include "interpreter/evaluator.h"

#include "interpreter/builder.h"
#include "interpreter/builtins.h"
#include "interpreter/engine.h"
#include "interpreter/function_compiler.h"
#include "interpreter/registry.h"
#include "support/spelling.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace snell::interp {

namespace {

constexpr int kMaxMacroNotes = 8;
constexpr double kEpsilon = 1e-10;  // POV-Ray's parser EPSILON

const char* OpText(grammar::BinaryOp op) {
    using B = grammar::BinaryOp;
    switch (op) {
        case B::Add:
            return "+";
        case B::Sub:
            return "-";
        case B::Mul:
            return "*";
        case B::Div:
            return "/";
        case B::Less:
            return "<";
        case B::LessEqual:
            return "<=";
        case B::Greater:
            return ">";
        case B::GreaterEqual:
            return ">=";
        case B::Equal:
            return "=";
        case B::NotEqual:
            return "!=";
        case B::And:
            return "&";
        case B::Or:
            return "|";
    }
    return "?";
}

std::string DescribeValue(const Value& v) { return Describe(v); }

}  // namespace

Interp::Interp(support::SourceManager& sources, support::Diagnostics& diags, const Options& options)
    : sources(sources), diags(diags), options(options), registry(Registry::Get()) {
    macroStack.reserve(64);
    engine = std::make_unique<Engine>(*this);
}

Interp::~Interp() = default;

// ------------------------------------------------------------------------------ diagnostics

void Interp::AddMacroNotes(support::Diagnostic& d) const {
    // Innermost first; runs of the same call site (recursion) collapse into one note.
    int shown = 0;
    for (std::size_t i = macroStack.size(); i-- > 0;) {
        std::size_t run = 1;
        while (i >= run && macroStack[i - run].macro == macroStack[i].macro &&
               macroStack[i - run].callSite == macroStack[i].callSite)
            ++run;
        if (shown == kMaxMacroNotes) {
            d.Note({}, fmt::format("({} more macro calls not shown)", i + 1));
            break;
        }
        std::string text = fmt::format("in macro '{}' called from here", macroStack[i].macro->name);
        if (run > 1) text += fmt::format(" ({} nested calls)", run);
        d.Note(macroStack[i].callSite, std::move(text));
        ++shown;
        i -= run - 1;
    }
}

void Interp::AddSuggestion(support::Diagnostic& d, std::string_view word,
                           const std::vector<std::string_view>& candidates) {
    std::string best = support::ClosestMatch(word, candidates);
    if (!best.empty()) d.Note({}, fmt::format("did you mean '{}'?", best));
}

void Interp::Error(support::Diagnostic d) {
    AddMacroNotes(d);
    if (deferral && d.severity == support::Severity::Error) deferral->otherErrors = true;
    diags.Report(std::move(d));
    if (diags.ShouldStop()) throw EvalFatal{};
}

void Interp::FailUnsupported(support::SourceRange range, std::string message) {
    support::Diagnostic d{support::Severity::Error, range, std::move(message), {}};
    if (!deferral) Fail(std::move(d));
    AddMacroNotes(d);
    deferral->diagnostics.push_back(std::move(d));
    throw EvalError{};
}

void Interp::UseDeferred(const Value& v, std::string_view name, support::SourceRange use) {
    auto& deferred = const_cast<DeferredValue&>(v.Payload<DeferredValue>());
    if (!deferred.reported || deferral) {
        for (support::Diagnostic d : deferred.diagnostics) {
            d.Note(use, fmt::format("reported here, where '{}' is used", name));
            if (deferral) {
                deferral->diagnostics.push_back(std::move(d));
            } else {
                diags.Report(std::move(d));
                if (diags.ShouldStop()) throw EvalFatal{};
            }
        }
        if (!deferral) deferred.reported = true;
    }
    throw EvalError{};
}

void Interp::Error(support::SourceRange range, std::string message) {
    Error(support::Diagnostic{support::Severity::Error, range, std::move(message), {}});
}

void Interp::Fail(support::Diagnostic d) {
    Error(std::move(d));
    throw EvalError{};
}

void Interp::Fail(support::SourceRange range, std::string message) {
    Fail(support::Diagnostic{support::Severity::Error, range, std::move(message), {}});
}

void Interp::Warn(support::Diagnostic d) {
    auto key = std::make_tuple(d.range.file, d.range.begin, d.message);
    if (!warned.insert(std::move(key)).second) return;
    AddMacroNotes(d);
    diags.Report(std::move(d));
}

void Interp::Warn(support::SourceRange range, std::string message) {
    Warn(support::Diagnostic{support::Severity::Warning, range, std::move(message), {}});
}

void Interp::BudgetExceeded(std::string message) {
    support::Diagnostic d{support::Severity::Error, currentItem, std::move(message), {}};
    AddMacroNotes(d);
    diags.Report(std::move(d));
    throw EvalFatal{};
}

void Interp::StepsExceeded() {
    BudgetExceeded(
        fmt::format("evaluation exceeded {} steps (raise with --max-steps)", options.budget.steps));
}

void Interp::UseExtension(std::string_view name) {
    auto& ext = scene.features.extensions;
    if (std::find(ext.begin(), ext.end(), name) == ext.end()) ext.emplace_back(name);
    scene.features.usesExtensions = true;
}

// ------------------------------------------------------------------------------ budget

namespace {
constexpr std::uint64_t kBytesPerObject = sizeof(scene::Object) + 32;

std::string Bytes(std::uint64_t b) {
    if (b >= (1ull << 30) && b % (1ull << 30) == 0) return fmt::format("{} GiB", b >> 30);
    if (b >= (1ull << 20)) return fmt::format("{} MiB", b >> 20);
    return fmt::format("{} bytes", b);
}
}  // namespace

void Interp::CountObjects(std::uint64_t n, support::SourceRange where) {
    objects += n;
    if (objects > options.budget.objects || objects * kBytesPerObject > options.budget.memoryBytes)
        currentItem = where;
    if (objects > options.budget.objects)
        BudgetExceeded(
            fmt::format("evaluation created more than {} objects (raise with "
                        "--max-objects)",
                        options.budget.objects));
    if (objects * kBytesPerObject > options.budget.memoryBytes)
        BudgetExceeded(
            fmt::format("evaluation needs more than {} of memory (raise with "
                        "--max-memory)",
                        Bytes(options.budget.memoryBytes)));
}

void Interp::CountBytes(std::size_t bytes) {
    // Strings are bounded one at a time: a loop that keeps doubling a string stops here
    // before the allocation, whatever else is alive.
    if (objects * kBytesPerObject + bytes > options.budget.memoryBytes)
        BudgetExceeded(
            fmt::format("evaluation needs more than {} of memory (raise with "
                        "--max-memory)",
                        Bytes(options.budget.memoryBytes)));
}

void Interp::CheckNativeStack(support::SourceRange where) {
    if (!stackBase) return;
    const char* here = static_cast<const char*>(__builtin_frame_address(0));
    if (static_cast<std::size_t>(stackBase - here) > stackLimit) {
        currentItem = where;
        BudgetExceeded(
            fmt::format("evaluation nested too deeply: blocks, expressions and "
                        "macro calls inside each other used more than {} of stack",
                        Bytes(stackLimit)));
    }
}

// ------------------------------------------------------------------------------ names

std::vector<std::string_view> Interp::IdentifierCandidates() const {
    std::vector<std::string_view> names = symbols.VisibleNames();
    std::vector<std::string_view> builtins = BuiltinNames();
    names.insert(names.end(), builtins.begin(), builtins.end());
    return names;
}

// ------------------------------------------------------------------------------ expressions

double Interp::EvalFloat(const grammar::Expr& e, std::string_view what) {
    Value v = Eval(e);
    if (v.Is(ValueKind::Error)) throw EvalError{};
    if (!v.Is(ValueKind::Float))
        Fail(e.range, fmt::format("{} must be a float, not {}", what, DescribeValue(v)));
    return v.AsFloat();
}

void Interp::CheckDeprecated(SymbolId id, support::SourceRange use) {
    if (deprecated.empty()) return;
    auto it = deprecated.find(id);
    if (it == deprecated.end()) return;
    Deprecation& d = it->second;
    if (d.once && d.warned) return;
    d.warned = true;
    std::string text = fmt::format("'{}' is deprecated", symbols.Name(id));
    if (!d.message.empty()) text += ": " + d.message;
    Warn(use, std::move(text));
}

Value Interp::EvalIdent(const grammar::Expr& e) {
    if (const Value* v = Engine::BoundValue(e)) {
        if (v->Is(ValueKind::Error)) throw EvalError{};
        if (v->Is(ValueKind::Deferred)) UseDeferred(*v, e.text, e.range);
        if (v->Is(ValueKind::Macro))
            Fail(e.range,
                 fmt::format("macro '{}' is called with parentheses: {}(...)", e.text, e.text));
        return *v;
    }
    int c = FindConstant(e.text);
    if (c >= 0) return ConstantValue(c, *this);
    support::Diagnostic d{support::Severity::Error, e.range,
                          fmt::format("undeclared identifier '{}'", e.text), {}};
    AddSuggestion(d, e.text, IdentifierCandidates());
    Fail(std::move(d));
}

Value Interp::EvalVector(const grammar::Expr& e) {
    std::size_t n = e.args.size();
    double c[12];
    if (n == 12) {
        // `matrix <...>`: the only 12-number vector of the language.
        for (std::size_t i = 0; i < n; ++i) c[i] = EvalFloat(*e.args[i], "a matrix entry");
        auto m = std::make_shared<std::array<double, 12>>();
        std::copy(c, c + 12, m->begin());
        return Value::Block(ValueKind::Matrix, std::move(m));
    }
    if (n > 5) return EvalLongVector(*this, e);  // poly coefficients (build_implicit.cpp)
    if (n < 2 || n > 5)
        Fail(e.range, fmt::format("a vector has 2 to 5 components, this one has {}", n));
    for (std::size_t i = 0; i < n; ++i) {
        Value v = Eval(*e.args[i]);
        if (v.Is(ValueKind::Error)) throw EvalError{};
        if (!v.Is(ValueKind::Float))
            Fail(e.args[i]->range,
                 fmt::format("a vector component must be a float, not {}", DescribeValue(v)));
        c[i] = v.AsFloat();
    }
    return Value::Vector(c, static_cast<int>(n));
}

namespace {

/// Result of arithmetic on two numeric values, promoting as POV-Ray: a float spreads over
/// every component, a shorter vector is padded with zeros, anything with a colour is a colour.
bool Promote(const Value& a, const Value& b, double* ca, double* cb, int* dims, bool* colour) {
    *colour = a.Is(ValueKind::Colour) || b.Is(ValueKind::Colour);
    int da = a.Is(ValueKind::Float) ? 1 : a.Dims();
    int db = b.Is(ValueKind::Float) ? 1 : b.Dims();
    *dims = *colour ? 5 : std::max(da, db);
    for (int i = 0; i < *dims; ++i) {
        ca[i] = a.Is(ValueKind::Float) ? a.AsFloat() : (i < da ? a.Num(i) : 0.0);
        cb[i] = b.Is(ValueKind::Float) ? b.AsFloat() : (i < db ? b.Num(i) : 0.0);
    }
    return true;
}

}  // namespace

Value Interp::Eval(const grammar::Expr& e) {
    using K = grammar::Expr::Kind;
    CountStep();
    switch (e.kind) {
        case K::Number:
            if (!std::isfinite(e.number)) Fail(e.range, "number is too large to represent");
            return Value::Float(e.number);
        case K::String:
            CountBytes(e.text.size());
            return Value::String(e.text);
        case K::Ident:
            return EvalIdent(e);
        case K::Vector:
            return EvalVector(e);
        case K::Call:
            return EvalCall(e);
        case K::Member:
            return EvalMember(e);
        case K::Colour:
            return EvalColour(e);
        case K::Block:
            return BuildBlock(e, nullptr);
        case K::Ternary: {
            bool c = Truthy(EvalFloat(*e.args[0], "the condition of '?:'"));
            return Eval(*e.args[c ? 1 : 2]);
        }
        case K::Unary: {
            Value v = Eval(*e.args[0]);
            if (v.Is(ValueKind::Error)) throw EvalError{};
            if (e.unaryOp == grammar::UnaryOp::Not) {
                if (!v.Is(ValueKind::Float))
                    Fail(e.args[0]->range,
                         fmt::format("'!' needs a float, not {}", DescribeValue(v)));
                return Value::Float(Truthy(v.AsFloat()) ? 0.0 : 1.0);
            }
            if (!v.IsNumeric())
                Fail(e.args[0]->range,
                     fmt::format("'{}' needs a number, not {}",
                                 e.unaryOp == grammar::UnaryOp::Negate ? "-" : "+",
                                 DescribeValue(v)));
            if (e.unaryOp == grammar::UnaryOp::Plus) return v;
            if (v.Is(ValueKind::Float)) return Value::Float(-v.AsFloat());
            double c[5];
            for (int i = 0; i < v.Dims(); ++i) c[i] = -v.Num(i);
            return v.Is(ValueKind::Colour) ? Value::Colour5(c) : Value::Vector(c, v.Dims());
        }
        case K::Binary:
            break;
        case K::Index:
            return EvalIndex(e);
        case K::Array:
            return EvalArray(e);
        case K::List:
            Fail(e.range, "a { } list only appears inside an array initialiser");
        case K::Entry:
            Fail(e.range, "a [ ] entry only appears in a map, which snell does not support");
    }

    using B = grammar::BinaryOp;
    // Logical operators short-circuit (POV-Ray evaluates both sides; the results agree
    // wherever POV-Ray accepts the expression).
    if (e.binaryOp == B::And || e.binaryOp == B::Or) {
        bool l =
            Truthy(EvalFloat(*e.args[0], fmt::format("the left side of '{}'", OpText(e.binaryOp))));
        if (e.binaryOp == B::And && !l) return Value::Float(0.0);
        if (e.binaryOp == B::Or && l) return Value::Float(1.0);
        bool r = Truthy(
            EvalFloat(*e.args[1], fmt::format("the right side of '{}'", OpText(e.binaryOp))));
        return Value::Float(r ? 1.0 : 0.0);
    }
    Value a = Eval(*e.args[0]);
    Value b = Eval(*e.args[1]);
    if (a.Is(ValueKind::Error) || b.Is(ValueKind::Error)) throw EvalError{};
    switch (e.binaryOp) {
        case B::Less:
        case B::LessEqual:
        case B::Greater:
        case B::GreaterEqual:
        case B::Equal:
        case B::NotEqual: {
            for (int side = 0; side < 2; ++side) {
                const Value& v = side ? b : a;
                if (!v.Is(ValueKind::Float))
                    Fail(e.args[side]->range, fmt::format("'{}' compares floats, not {}",
                                                          OpText(e.binaryOp), DescribeValue(v)));
            }
            double x = a.AsFloat(), y = b.AsFloat();
            bool r = false;
            switch (e.binaryOp) {
                case B::Less:
                    r = x < y;
                    break;
                case B::LessEqual:
                    r = x <= y;
                    break;
                case B::Greater:
                    r = x > y;
                    break;
                case B::GreaterEqual:
                    r = x >= y;
                    break;
                // POV-Ray compares for equality within its EPSILON.
                case B::Equal:
                    r = std::fabs(x - y) < kEpsilon;
                    break;
                case B::NotEqual:
                    r = std::fabs(x - y) >= kEpsilon;
                    break;
                default:
                    break;
            }
            return Value::Float(r ? 1.0 : 0.0);
        }
        default:
            break;
    }
    for (int side = 0; side < 2; ++side) {
        const Value& v = side ? b : a;
        if (!v.IsNumeric())
            Fail(e.args[side]->range,
                 fmt::format("'{}' needs numbers, not {}", OpText(e.binaryOp), DescribeValue(v)));
    }
    if (a.Is(ValueKind::Float) && b.Is(ValueKind::Float)) {
        double x = a.AsFloat(), y = b.AsFloat(), r = 0;
        switch (e.binaryOp) {
            case B::Add:
                r = x + y;
                break;
            case B::Sub:
                r = x - y;
                break;
            case B::Mul:
                r = x * y;
                break;
            case B::Div:
                if (y == 0) Fail(e.args[1]->range, "division by zero");
                r = x / y;
                break;
            default:
                break;
        }
        if (!std::isfinite(r)) Fail(e.range, "the result is too large to represent");
        return Value::Float(r);
    }
    double ca[5], cb[5], cr[5];
    int dims;
    bool colour;
    Promote(a, b, ca, cb, &dims, &colour);
    for (int i = 0; i < dims; ++i) {
        switch (e.binaryOp) {
            case B::Add:
                cr[i] = ca[i] + cb[i];
                break;
            case B::Sub:
                cr[i] = ca[i] - cb[i];
                break;
            case B::Mul:
                cr[i] = ca[i] * cb[i];
                break;
            case B::Div:
                if (cb[i] == 0)
                    Fail(e.args[1]->range, fmt::format("division by zero (component {})", i + 1));
                cr[i] = ca[i] / cb[i];
                break;
            default:
                break;
        }
        if (!std::isfinite(cr[i])) Fail(e.range, "the result is too large to represent");
    }
    return colour ? Value::Colour5(cr) : Value::Vector(cr, dims);
}

Value Interp::EvalMember(const grammar::Expr& e) {
    Value v = Eval(*e.args[0]);
    if (v.Is(ValueKind::Error)) throw EvalError{};
    std::string_view m = e.text;
    if (!v.Is(ValueKind::Vector) && !v.Is(ValueKind::Colour))
        Fail(e.args[0]->range,
             fmt::format("'.{}' needs a vector or colour, not {}", m, DescribeValue(v)));
    int index = -1;
    if (m == "x" || m == "u" || m == "red")
        index = 0;
    else if (m == "y" || m == "v" || m == "green")
        index = 1;
    else if (m == "z" || m == "blue")
        index = 2;
    else if (m == "t" || m == "filter")
        index = 3;
    else if (m == "transmit")
        index = 4;
    else if (m == "gray" || m == "grey") {
        return Value::Float(0.297 * v.Num(0) + 0.589 * v.Num(1) +
                            (v.Dims() > 2 ? 0.114 * v.Num(2) : 0));
    }
    if (index < 0) Fail(e.range, fmt::format("unknown component '.{}'", m));
    if (index >= v.Dims())
        Fail(e.range, fmt::format("'.{}' needs {} components, {} has {}", m, index + 1,
                                  DescribeValue(v), v.Dims()));
    return Value::Float(v.Num(index));
}

Value Interp::EvalColour(const grammar::Expr& e) {
    using P = grammar::ColourPart;
    double c[5] = {0, 0, 0, 0, 0};
    for (const grammar::ColourItem& item : e.colour) {
        Value v = Eval(*item.value);
        if (v.Is(ValueKind::Error)) throw EvalError{};
        support::SourceRange at = item.value->range;
        auto set = [&](int first, int count, const char* keyword) {
            // rgb/rgbf/rgbt/rgbft: a float fills the named components, a vector supplies them.
            if (v.Is(ValueKind::Float)) {
                for (int i = 0; i < count; ++i) c[first + i] = v.AsFloat();
                return;
            }
            if (!v.Is(ValueKind::Vector) && !v.Is(ValueKind::Colour))
                Fail(at, fmt::format("'{}' needs a float or vector, not {}", keyword,
                                     DescribeValue(v)));
            if (v.Dims() < count)
                Fail(at, fmt::format("'{}' needs {} components, the vector has {}", keyword, count,
                                     v.Dims()));
            if (v.Dims() > count)
                Warn(at, fmt::format("'{}' uses {} components; the rest of this {}-component "
                                     "vector is ignored",
                                     keyword, count, v.Dims()));
            for (int i = 0; i < count; ++i) c[first + i] = v.Num(i);
        };
        auto one = [&](int index, const char* keyword) {
            if (!v.Is(ValueKind::Float))
                Fail(at, fmt::format("'{}' needs a float, not {}", keyword, DescribeValue(v)));
            c[index] = v.AsFloat();
        };
        switch (item.part) {
            case P::Base:
                if (v.Is(ValueKind::Float)) {
                    std::fill(c, c + 5, v.AsFloat());  // POV-Ray: `color 0.5` sets all five
                } else if (v.Is(ValueKind::Vector) || v.Is(ValueKind::Colour)) {
                    std::fill(c, c + 5, 0.0);
                    for (int i = 0; i < v.Dims(); ++i) c[i] = v.Num(i);
                } else {
                    Fail(at, fmt::format("expected a colour, found {}", DescribeValue(v)));
                }
                break;
            case P::Rgb:
                set(0, 3, "rgb");
                break;
            case P::Rgbf: {
                double t = c[4];
                set(0, 4, "rgbf");
                c[4] = t;
                break;
            }
            case P::Rgbt: {
                // rgbt <r, g, b, t>: the fourth component is transmit.
                double f = c[3];
                set(0, 4, "rgbt");
                c[4] = c[3];
                c[3] = f;
                break;
            }
            case P::Rgbft:
                set(0, 5, "rgbft");
                break;
            case P::Red:
                one(0, "red");
                break;
            case P::Green:
                one(1, "green");
                break;
            case P::Blue:
                one(2, "blue");
                break;
            case P::Filter:
                one(3, "filter");
                break;
            case P::Transmit:
                one(4, "transmit");
                break;
        }
    }
    return Value::Colour5(c);
}

Value Interp::EvalCall(const grammar::Expr& e) {
    support::SourceRange nameAt = e.nameRange.IsValid() ? e.nameRange : e.range;
    const Value* v = Engine::BoundValue(e);
    if (!v) {
        int f = FindFunction(e.text);
        if (f >= 0) return CallFunction(f, *this, e);
        support::Diagnostic d{support::Severity::Error, nameAt,
                              fmt::format("unknown function or macro '{}'", e.text), {}};
        AddSuggestion(d, e.text, IdentifierCandidates());
        Fail(std::move(d));
    }
    if (v->Is(ValueKind::Function)) return CallFunctionValue(*this, e, *v);
    if (v->Is(ValueKind::Error)) throw EvalError{};
    if (v->Is(ValueKind::Deferred)) UseDeferred(*v, e.text, e.range);
    Fail(nameAt, fmt::format("'{}' is {}, not a macro", e.text, DescribeValue(*v)));
}

}  // namespace snell::interp
