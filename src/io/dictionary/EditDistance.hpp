#pragma once
// Edit distance between short strings (keys, choices) for "did you mean ...?" suggestions.
#include <string_view>

namespace mlpgr::io {

/// Damerau-Levenshtein distance in its optimal-string-alignment form: insertions, deletions,
/// substitutions and transpositions of adjacent characters each cost 1 (no substring is edited twice).
/// With ignoreCase, ASCII letters compare case-insensitively.
int damerauLevenshtein(std::string_view a, std::string_view b, bool ignoreCase);

}  // namespace mlpgr::io
