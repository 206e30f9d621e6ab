#pragma once

#include <span>
#include <string_view>

namespace snell::grammar {

/// Every reserved (non-expression) keyword, sorted; the table behind IsReservedKeyword(). The
/// interpreter uses it for "did you mean" hints on misspelt block names.
std::span<const std::string_view> ReservedKeywords();

/// The directive words that may follow `#` (`declare`, `if`, ... `end`), sorted.
std::span<const std::string_view> DirectiveWords();

}  // namespace snell::grammar
