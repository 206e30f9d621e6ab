#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace snell::support {

/// Levenshtein distance with adjacent transpositions (optimal string alignment).
std::size_t EditDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word` if it is close enough to be a plausible typo (distance at
/// most a third of the word's length, at least 1); empty string otherwise.
std::string ClosestMatch(std::string_view word, const std::vector<std::string_view>& candidates);

}  // namespace snell::support
