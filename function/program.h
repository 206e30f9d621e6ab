#pragma once

#include "function/interval.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

/// The compiled form of a POV-Ray `function { }`: a flat list of instructions over numbered
/// slots (the parameters first, then one slot per instruction), evaluated by one loop in
/// double or in interval arithmetic. Calls of other user functions are inlined when compiled
/// (POV-Ray's functions are pure and cannot recurse), so a program is self-contained and
/// immutable once built; the renderer evaluates it from many threads at once.
namespace snell::fn {

enum class Op : std::uint8_t {
    Const,  ///< slot = constants[a]
    Add,
    Sub,
    Mul,
    Div,
    Neg,
    Sqr,
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
    Equal,
    NotEqual,
    And,
    Or,
    Not,
    Select3,  ///< a < 0 ? b : c
    Select4,  ///< a < 0 ? b : a == 0 ? c : d
    Cond,     ///< a != 0 ? b : c (the ?: operator)
    Min,
    Max,
    Abs,
    Sqrt,
    Exp,
    Log,
    Log10,
    Pow,
    PowInt,  ///< PowInt: a^b, b an integer constant
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Asinh,
    Acosh,
    Atanh,
    Floor,
    Ceil,
    Int,
    Mod,
    Degrees,
    Radians,
    Internal,  ///< internal function `b` (functions.inc) on the slots args[a .. a + argc)
};

struct Instr {
    Op op = Op::Const;
    std::uint8_t argc = 0;
    std::int32_t a = 0, b = 0, c = 0, d = 0;
};

/// One of POV-Ray's internal functions (functions.inc's `function { internal(N) }`).
struct InternalFunction {
    int number;        ///< POV-Ray's number
    const char* name;  ///< functions.inc's name
    int arity;         ///< x, y, z and the extra parameters
    double (*eval)(const double* args);
    /// Sound interval extension; null where none is known (the VM then returns the whole line
    /// unless every argument is a point).
    Interval (*evalInterval)(const Interval* args);
};

/// The internal function with POV-Ray's number `number`, or null.
const InternalFunction* FindInternal(int number);

class Program : public std::enable_shared_from_this<Program> {
  public:
    /// Parameter names (x, y, z by default).
    std::vector<std::string> params;
    std::vector<Instr> code;
    std::vector<double> constants;
    std::vector<std::int32_t> args;  ///< argument slot lists of Internal instructions
    /// The slot holding the result.
    std::int32_t result = 0;

    int ParamCount() const { return static_cast<int>(params.size()); }
    int SlotCount() const { return ParamCount() + static_cast<int>(code.size()); }

    /// f(args) in double; `args` has ParamCount() values.
    double Eval(const double* args) const;
    /// An enclosure of f over the box `args`.
    Interval Eval(const Interval* args) const;
    /// Convenience for the usual (x, y, z) functions; missing parameters are 0.
    double Eval3(double x, double y, double z) const;
    Interval Eval3(const Interval& x, const Interval& y, const Interval& z) const;

    /// The function as a POV-Ray expression (for export-pov and the dumpers). Internal
    /// functions print by their functions.inc names.
    std::string ToPov() const;
};

/// Counts evaluations for statistics (per thread; the isosurface reads and resets it).
struct EvalCounter {
    std::uint64_t point = 0, interval = 0;
};
EvalCounter& ThreadEvalCounter();

}  // namespace snell::fn
