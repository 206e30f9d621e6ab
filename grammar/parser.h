#pragma once

#include <memory>
#include <string>

#include "grammar/ast.h"
#include "support/diagnostics.h"
#include "support/source.h"

namespace snell::grammar {

/// Limits that keep hostile input (deep nesting, huge files) from exhausting the stack.
struct ParseLimits {
    int maxNesting = 256;  ///< blocks, parentheses, vectors, directives nested in each other
    /// Physical depth of the tree (long operator chains such as `- - - x` or `1+1+...+1` count
    /// too). The parser guarantees that no tree is deeper, so code walking it recursively (the
    /// interpreter, the printers, destructors) needs stack for this many levels only.
    int maxDepth = 2048;
};

/// Lexes and parses one file. Syntax errors are reported to `diags` with recovery (several per
/// run); the returned tree holds every item that parsed. Never throws, never returns null.
std::unique_ptr<File> Parse(const support::SourceManager& sources, support::FileId file,
                            support::Diagnostics& diags, const ParseLimits& limits = {});

/// Readable indented dump of the tree (`snell dump-ast`), one node per line, with line:col.
std::string DumpAst(const File& file, const support::SourceManager& sources);
/// The same as JSON (`snell dump-ast --json`).
std::string DumpAstJson(const File& file, const support::SourceManager& sources);

/// True for reserved words that are not expressions (block and modifier keywords such as
/// `sphere`, `translate`, `no_shadow`); the lexer turns them into keyword tokens.
bool IsReservedKeyword(std::string_view word);

}  // namespace snell::grammar
