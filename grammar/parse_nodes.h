#pragma once

#include "grammar/ast.h"

#include <memory>
#include <vector>

namespace snell::grammar {

/// A semantic value under construction plus what the parser must know about the subtree to
/// keep hostile input bounded: its physical depth (so destructors, printers and the interpreter
/// never recurse deeper than ParseLimits::maxDepth) and how many vectors nest inside it (those
/// are the only brackets the lexer cannot count, since `<` is also less-than).
template <typename T>
struct Node {
    T value{};
    int depth = 0;
    int vectors = 0;
    /// Set once a too-deep subtree was replaced, so enclosing nodes do not report it again.
    bool poisoned = false;

    /// Takes the depth figures of a child.
    template <typename U>
    void Absorb(const Node<U>& child) {
        if (child.depth > depth) depth = child.depth;
        if (child.vectors > vectors) vectors = child.vectors;
        poisoned = poisoned || child.poisoned;
    }
};

using ExprNode = Node<ExprPtr>;
// Items are large; bison's variant zeroes and moves its whole buffer on every shift, so they
// travel through the parser stack behind a pointer.
using ItemPtr = std::unique_ptr<Item>;
using ItemNode = Node<ItemPtr>;
using BodyNode = Node<Body>;
using ExprList = Node<std::vector<ExprPtr>>;
using ColourList = Node<std::vector<ColourItem>>;
using BranchList = Node<std::vector<Branch>>;
using ParamList = std::vector<MacroParam>;

}  // namespace snell::grammar
