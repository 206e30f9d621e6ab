#pragma once

#include "function/program.h"

#include "grammar/ast.h"
#include "interpreter/value.h"
#include "support/source.h"

#include <exception>
#include <memory>
#include <string>

/// The compiler of POV-Ray's function language: a `function [(params)] { expr }` block of the
/// AST to an fn::Program (function/program.h). This is the one entry point; the interpreter
/// supplies a NameResolver for what the parameters do not name.
namespace snell::interp {

/// How the compiler sees the rest of the scene: identifiers that are not parameters are
/// compile-time constants (declared floats and vectors, built-in constants such as pi) or
/// other functions, which are inlined.
class NameResolver {
  public:
    virtual ~NameResolver() = default;
    /// The value of a non-parameter identifier or called name (`e` is an Ident or a Call),
    /// or None when it is undeclared. Floats, vectors and functions are usable.
    virtual Value Lookup(const grammar::Expr& e) = 0;
    /// Reports an error at `at`; must throw.
    virtual void ReportError(support::SourceRange at, std::string message) = 0;
    /// Reports a POV-Ray construct snell does not support yet (deferred inside a #declare);
    /// must throw.
    virtual void ReportUnsupported(support::SourceRange at, std::string message) = 0;

    [[noreturn]] void Fail(support::SourceRange at, std::string message) {
        ReportError(at, std::move(message));
        std::terminate();
    }
    [[noreturn]] void Unsupported(support::SourceRange at, std::string message) {
        ReportUnsupported(at, std::move(message));
        std::terminate();
    }
};

/// Compiles `block` (Kind::Block, text "function"; args = the parameters, default x, y, z).
std::shared_ptr<const fn::Program> CompileFunction(const grammar::Expr& block, NameResolver& names);

class Interp;
/// `F(a, b, c)` in a scene expression, F a declared function: evaluates the arguments as
/// floats and runs the program. The one place the interpreter calls a function value.
Value CallFunctionValue(Interp& in, const grammar::Expr& call, const Value& function);

}  // namespace snell::interp
