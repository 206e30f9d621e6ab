#pragma once

#include "interpreter/value.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace snell::interp {

using SymbolId = std::uint32_t;

/// Identifiers and their bindings, with POV-Ray's dynamic scoping: a stack of scopes (the
/// global one, then one per running macro and per include file), where a name resolves to the
/// innermost binding of any running scope, so a macro sees its caller's #locals.
///
/// Implemented with shallow binding: every symbol keeps its own stack of bindings and the
/// visible one is on top, so a lookup is one index, whatever the call depth. Leaving a scope
/// pops the bindings it created, recorded in one shared log (no allocation per call).
///
/// POV-Ray's rules, checked against povray 3.7:
///   #local X   binds X in the current scope (overwrites it if X already lives there);
///   #declare X assigns the visible binding of X wherever it lives, else creates a global;
///   macro parameters passed a plain identifier write assignments through to it (POV-Ray
///   passes identifiers by reference; here the value is copied in and written back).
class SymbolTable {
  public:
    SymbolTable();

    SymbolId Intern(std::string_view name);
    const std::string& Name(SymbolId id) const { return symbols[id].name; }

    /// The visible value, or null when the name is not defined.
    const Value* Lookup(SymbolId id) const {
        const Symbol& s = symbols[id];
        return s.stack.empty() ? nullptr : &s.stack.back().value;
    }
    bool IsDefined(SymbolId id) const { return !symbols[id].stack.empty(); }
    /// The visible value for changing in place (array elements), or null.
    Value* LookupMutable(SymbolId id) {
        Symbol& s = symbols[id];
        return s.stack.empty() ? nullptr : &s.stack.back().value;
    }
    /// After the visible value was changed in place (LookupMutable): a macro parameter that
    /// aliases a caller's variable passes the change on (POV-Ray passes arrays by reference:
    /// arrays.inc's Sort_Array sorts the caller's array).
    void WriteThrough(SymbolId id);

    void Declare(SymbolId id, Value value);
    void Local(SymbolId id, Value value);
    /// #local into the scope that was current at `scopeDepth` (<= Depth()): POV-Ray binds a
    /// #local where the directive began, even when its value came from a macro whose body
    /// (still running when the closing ';' is read) opened a scope of its own.
    void LocalAt(SymbolId id, Value value, int scopeDepth);
    /// Binds a macro parameter in the current (new) scope. `origin` is the caller's symbol
    /// when the argument was a plain identifier (assignments are written back to it).
    void BindParameter(SymbolId id, Value value, const SymbolId* origin);
    /// Removes the visible binding; false when there was none.
    bool Undef(SymbolId id);

    void PushScope();
    void PopScope();
    int Depth() const { return depth; }

    /// Names with a visible binding (for "did you mean" hints).
    std::vector<std::string_view> VisibleNames() const;

  private:
    struct Binding {
        Value value;
        int depth = 0;
        // By-reference write-back target: caller's symbol and index in its binding stack.
        SymbolId originSymbol = 0;
        std::uint32_t originIndex = 0;
        bool hasOrigin = false;
    };
    struct Symbol {
        std::string name;
        std::vector<Binding> stack;
    };

    static constexpr SymbolId kVoid = 0xFFFFFFFFu;  ///< a log entry removed by #undef

    void Assign(SymbolId id, Binding& b, Value value);
    void Push(SymbolId id, Binding b);

    std::vector<Symbol> symbols;
    std::unordered_map<std::string, SymbolId> byName;
    std::vector<SymbolId> log;            ///< symbols bound in non-global scopes, in order
    std::vector<std::size_t> scopeMarks;  ///< log size when each open scope began
    int depth = 0;
};

}  // namespace snell::interp
