// Arrays: `array[d1][d2] { ... }`, indexing `A[i][j]`, `#declare A[i] = ...`, `#ifdef (A[i])`.
#include "interpreter/builder.h"
#include "interpreter/evaluator.h"

#include <fmt/format.h>

#include <cmath>

namespace snell::interp {

namespace {

/// POV-Ray truncates a float index; a negative or too large one is an error at its range.
int IndexValue(Interp& in, const grammar::Expr& e, int size, std::size_t dim) {
    double v = in.EvalFloat(e, "an array index");
    double i = std::trunc(v);
    if (i < 0 || i >= size)
        in.Fail(e.range, fmt::format("index {} is outside the array (dimension {} has {} "
                                     "element{}: 0 to {})",
                                     v, dim + 1, size, size == 1 ? "" : "s", size - 1));
    return static_cast<int>(i);
}

/// Fills `out` from an initialiser body: values for the last dimension, `{ ... }` lists for
/// the others.
void Initialise(Interp& in, const grammar::Body& body, const std::vector<int>& dims,
                std::size_t dim, std::vector<Value>& out, support::SourceRange at) {
    int count = 0;
    for (const grammar::Item& item : body) {
        if (item.kind != grammar::Item::Kind::Expr)
            in.Fail(item.range, "only values may appear in an array initialiser");
        const grammar::Expr& e = *item.expr;
        if (count == dims[dim])
            in.Fail(e.range, fmt::format("too many initialisers: dimension {} has {} elements",
                                         dim + 1, dims[dim]));
        if (dim + 1 < dims.size()) {
            if (e.kind != grammar::Expr::Kind::List)
                in.Fail(e.range, fmt::format("expected {{ ... }} for the elements of dimension {}",
                                             dim + 2));
            Initialise(in, e.body, dims, dim + 1, out, e.range);
        } else {
            if (e.kind == grammar::Expr::Kind::List)
                in.Fail(e.range, "too many nested { }: the array has no more dimensions");
            Value v = in.Eval(e);
            if (v.Is(ValueKind::Error)) throw EvalError{};
            out.push_back(std::move(v));
        }
        ++count;
    }
    if (count != dims[dim])
        in.Fail(at, fmt::format("too few initialisers: dimension {} has {} elements, {} given",
                                dim + 1, dims[dim], count));
}

/// The base of an index chain `A[i][j]` and its index expressions, outermost first.
const grammar::Expr& Chain(const grammar::Expr& e, std::vector<const grammar::Expr*>& indices) {
    if (e.kind != grammar::Expr::Kind::Index) return e;
    const grammar::Expr& base = Chain(*e.args[0], indices);
    indices.push_back(e.args[1].get());
    return base;
}

/// Flat offset of `indices` (possibly fewer than the dimensions) and the element count they
/// select.
std::size_t Offset(Interp& in, const ArrayValue& a,
                   const std::vector<const grammar::Expr*>& indices, std::size_t* span,
                   support::SourceRange at) {
    if (indices.size() > a.dims.size())
        in.Fail(at, fmt::format("too many indices: the array has {} dimension{}", a.dims.size(),
                                a.dims.size() == 1 ? "" : "s"));
    std::size_t offset = 0, stride = a.elements.size();
    for (std::size_t d = 0; d < indices.size(); ++d) {
        stride /= static_cast<std::size_t>(a.dims[d]);
        offset += static_cast<std::size_t>(IndexValue(in, *indices[d], a.dims[d], d)) * stride;
    }
    *span = stride;
    return offset;
}

}  // namespace

Value Interp::EvalArray(const grammar::Expr& e) {
    auto a = std::make_shared<ArrayValue>();
    std::size_t total = 1;
    for (const grammar::ExprPtr& d : e.args) {
        double v = EvalFloat(*d, "an array dimension");
        if (!(v >= 1) || v > 1e8)
            Fail(d->range, fmt::format("an array dimension must be at least 1, not {}", v));
        a->dims.push_back(static_cast<int>(v));
        total *= static_cast<std::size_t>(v);
        CountBytes(total * sizeof(Value));  // the memory budget bounds arrays too
    }
    if (a->dims.empty()) Fail(e.range, "an array needs at least one dimension");
    if (e.body.empty()) {
        a->elements.resize(total);
    } else {
        a->elements.reserve(total);
        Initialise(*this, e.body, a->dims, 0, a->elements, e.range);
    }
    return Value::Block(ValueKind::Array, std::move(a));
}

Value Interp::EvalIndex(const grammar::Expr& e) {
    std::vector<const grammar::Expr*> indices;
    const grammar::Expr& base = Chain(e, indices);
    Value v = Eval(base);
    if (v.Is(ValueKind::Error)) throw EvalError{};
    if (!v.Is(ValueKind::Array))
        Fail(base.range, fmt::format("only arrays can be indexed, not {}", Describe(v)));
    const ArrayValue& a = v.Payload<ArrayValue>();
    std::size_t span;
    std::size_t offset = Offset(*this, a, indices, &span, e.range);
    if (indices.size() < a.dims.size()) {
        // A[i] of a 2-D array: the row, as an array of its own.
        auto row = std::make_shared<ArrayValue>();
        row->dims.assign(a.dims.begin() + static_cast<std::ptrdiff_t>(indices.size()),
                         a.dims.end());
        row->elements.assign(a.elements.begin() + static_cast<std::ptrdiff_t>(offset),
                             a.elements.begin() + static_cast<std::ptrdiff_t>(offset + span));
        return Value::Block(ValueKind::Array, std::move(row));
    }
    const Value& element = a.elements[offset];
    if (element.Is(ValueKind::None)) Fail(e.range, "this array element has not been given a value");
    return element;
}

void Interp::AssignElement(std::string_view name, support::SourceRange nameAt,
                           const std::vector<grammar::ExprPtr>& exprs, Value value) {
    SymbolId id = symbols.Intern(name);
    Value* target = symbols.LookupMutable(id);
    if (!target) Fail(nameAt, fmt::format("undeclared identifier '{}'", name));
    if (!target->Is(ValueKind::Array))
        Fail(nameAt, fmt::format("'{}' is {}, not an array", name, Describe(*target)));
    // Copy on write: another name (or a macro argument) may share this array.
    if (!target->Unique()) {
        auto copy = std::make_shared<ArrayValue>(target->Payload<ArrayValue>());
        *target = Value::Block(ValueKind::Array, std::move(copy));
    }
    auto& a = const_cast<ArrayValue&>(target->Payload<ArrayValue>());
    std::vector<const grammar::Expr*> indices;
    for (const grammar::ExprPtr& i : exprs) indices.push_back(i.get());
    std::size_t span;
    std::size_t offset = Offset(*this, a, indices, &span, nameAt);
    if (indices.size() != a.dims.size())
        Fail(nameAt,
             fmt::format("'{}' needs {} indices to assign an element", name, a.dims.size()));
    a.elements[offset] = std::move(value);
    symbols.WriteThrough(id);
}

bool Interp::ElementDefined(std::string_view name, support::SourceRange at,
                            const std::vector<grammar::ExprPtr>& exprs) {
    const Value* v = symbols.Lookup(symbols.Intern(name));
    if (!v || !v->Is(ValueKind::Array)) return false;
    const ArrayValue& a = v->Payload<ArrayValue>();
    std::vector<const grammar::Expr*> indices;
    for (const grammar::ExprPtr& i : exprs) indices.push_back(i.get());
    std::size_t span;
    std::size_t offset = Offset(*this, a, indices, &span, at);
    return indices.size() < a.dims.size() || !a.elements[offset].Is(ValueKind::None);
}

}  // namespace snell::interp
