#pragma once

#include "grammar/ast.h"
#include "interpreter/value.h"

#include <span>
#include <string_view>
#include <vector>

/// POV-Ray 3.7's built-in constants (pi, x, on, clock...) and functions (sin, vcross, str...).
/// Names resolve once per AST node; a call checks arity and argument types and reports errors
/// at the offending argument.
namespace snell::interp {

class Interp;

/// Index of a built-in constant, or -1.
int FindConstant(std::string_view name);
Value ConstantValue(int index, const Interp& in);

/// Index of a built-in function, or -1.
int FindFunction(std::string_view name);
/// Calls function `index` with arguments evaluated from `call.args`.
Value CallFunction(int index, Interp& in, const grammar::Expr& call);

/// All built-in names (for "did you mean" hints and `snell help`).
std::vector<std::string_view> BuiltinNames();

/// POV-Ray's str(): `width` pads with spaces (zeros when negative), `precision` < 0 means 6.
std::string FormatNumber(double value, int width, int precision);

}  // namespace snell::interp
