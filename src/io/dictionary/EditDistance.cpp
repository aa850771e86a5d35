#include "io/dictionary/EditDistance.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::io {

int damerauLevenshtein(std::string_view a, std::string_view b, bool ignoreCase) {
  const auto same = [ignoreCase](char x, char y) {
    if (!ignoreCase) return x == y;
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  };
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // d[i][j] = distance between the first i characters of a and the first j of b, row-major.
  std::vector<int> d((n + 1) * (m + 1));
  const auto at = [&](std::size_t i, std::size_t j) -> int& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = same(a[i - 1], b[j - 1]) ? 0 : 1;
      int best = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1])) {
        best = std::min(best, at(i - 2, j - 2) + 1);
      }
      at(i, j) = best;
    }
  }
  return at(n, m);
}

std::string nearestKey(std::string_view key, const std::vector<std::string>& candidates) {
  // Accept distance <= max(2, len/3) (case-insensitive), but never a candidate that shares nothing
  // with the key (distance equal to the longer length). Ties go to the smaller case-sensitive
  // distance, then to the earlier candidate.
  const int limit = std::max(2, static_cast<int>(key.size()) / 3);
  std::string best;
  int bestDistance = limit + 1;
  int bestExact = 0;
  for (const std::string& c : candidates) {
    const int distance = damerauLevenshtein(key, c, true);
    const int longer = static_cast<int>(std::max(key.size(), c.size()));
    if (distance > limit || distance >= longer) continue;
    const int exact = damerauLevenshtein(key, c, false);
    if (distance < bestDistance || (distance == bestDistance && exact < bestExact)) {
      best = c;
      bestDistance = distance;
      bestExact = exact;
    }
  }
  return best;
}

}  // namespace mlpgr::io
