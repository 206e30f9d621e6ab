#include "interpreter/symbols.h"

#include <algorithm>
#include <cstdint>

namespace snell::interp {

SymbolTable::SymbolTable() { symbols.reserve(256); }

SymbolId SymbolTable::Intern(std::string_view name) {
    auto it = byName.find(std::string(name));
    if (it != byName.end()) return it->second;
    SymbolId id = static_cast<SymbolId>(symbols.size());
    symbols.push_back({std::string(name), {}});
    byName.emplace(std::string(name), id);
    return id;
}

void SymbolTable::Push(SymbolId id, Binding b) {
    symbols[id].stack.push_back(std::move(b));
    if (symbols[id].stack.back().depth > 0) log.push_back(id);
}

void SymbolTable::Assign(SymbolId id, Binding& b, Value value) {
    if (b.hasOrigin) {
        // The parameter aliases a caller's variable: keep both in step. The caller's binding
        // is below this one on a LIFO stack, so it is still there unless it was #undef'd.
        std::vector<Binding>& target = symbols[b.originSymbol].stack;
        if (b.originIndex < target.size() && &target[b.originIndex] != &b) {
            Binding& origin = target[b.originIndex];
            Assign(b.originSymbol, origin, value);
        }
    }
    b.value = std::move(value);
}

void SymbolTable::WriteThrough(SymbolId id) {
    Symbol& s = symbols[id];
    if (s.stack.empty() || !s.stack.back().hasOrigin) return;
    Binding& b = s.stack.back();
    Assign(id, b, b.value);
}

void SymbolTable::Declare(SymbolId id, Value value) {
    Symbol& s = symbols[id];
    if (!s.stack.empty()) {
        Assign(id, s.stack.back(), std::move(value));
        return;
    }
    // No binding anywhere: a new global. The stack is empty, so bottom and top coincide.
    Push(id, {std::move(value), 0});
}

void SymbolTable::Local(SymbolId id, Value value) {
    Symbol& s = symbols[id];
    if (!s.stack.empty() && s.stack.back().depth == depth) {
        Assign(id, s.stack.back(), std::move(value));
        return;
    }
    Push(id, {std::move(value), depth});
}

void SymbolTable::LocalAt(SymbolId id, Value value, int scopeDepth) {
    if (scopeDepth >= depth) return Local(id, std::move(value));
    std::vector<Binding>& stack = symbols[id].stack;
    // Bindings are ordered by depth: the new one goes below those of the inner scopes.
    std::size_t at = stack.size();
    while (at > 0 && stack[at - 1].depth > scopeDepth) --at;
    if (at > 0 && stack[at - 1].depth == scopeDepth) {
        Assign(id, stack[at - 1], std::move(value));
        return;
    }
    stack.insert(stack.begin() + static_cast<std::ptrdiff_t>(at), {std::move(value), scopeDepth});
    if (scopeDepth == 0) return;
    // Its log entry goes at the end of its scope's part of the log; the inner scopes' marks
    // move up by one. Leaving a scope pops its log entries from the end, inner ones first, so
    // the symbol's inner bindings are gone before this one is popped.
    std::size_t pos = scopeMarks[static_cast<std::size_t>(scopeDepth)];
    log.insert(log.begin() + static_cast<std::ptrdiff_t>(pos), id);
    for (std::size_t k = static_cast<std::size_t>(scopeDepth); k < scopeMarks.size(); ++k)
        ++scopeMarks[k];
}

void SymbolTable::BindParameter(SymbolId id, Value value, const SymbolId* origin) {
    Binding b{std::move(value), depth};
    if (origin && !symbols[*origin].stack.empty()) {
        b.hasOrigin = true;
        b.originSymbol = *origin;
        b.originIndex = static_cast<std::uint32_t>(symbols[*origin].stack.size() - 1);
    }
    Push(id, std::move(b));
}

bool SymbolTable::Undef(SymbolId id) {
    Symbol& s = symbols[id];
    if (s.stack.empty()) return false;
    int d = s.stack.back().depth;
    s.stack.pop_back();
    if (d > 0) {
        // Void the matching log entry (the most recent one for this symbol) so leaving its
        // scope does not pop twice; erasing it would shift the marks of inner scopes.
        auto it = std::find(log.rbegin(), log.rend(), id);
        if (it != log.rend()) *it = kVoid;
    }
    return true;
}

void SymbolTable::PushScope() {
    scopeMarks.push_back(log.size());
    ++depth;
}

void SymbolTable::PopScope() {
    std::size_t mark = scopeMarks.back();
    scopeMarks.pop_back();
    while (log.size() > mark) {
        if (log.back() != kVoid) symbols[log.back()].stack.pop_back();
        log.pop_back();
    }
    --depth;
}

std::vector<std::string_view> SymbolTable::VisibleNames() const {
    std::vector<std::string_view> names;
    for (const Symbol& s : symbols)
        if (!s.stack.empty()) names.push_back(s.name);
    return names;
}

}  // namespace snell::interp
