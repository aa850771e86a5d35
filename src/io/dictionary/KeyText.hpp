#pragma once
// Small text helpers shared by KeySchema.cpp and DictReader.cpp (internal to io/dictionary).
#include <string>
#include <vector>

#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::io {

/// Shortest text that reads back as the same double ("0.05", "1e-06").
std::string formatScalar(double v);
/// "> 0", ">= 0", "< 1", "<= 1", "in [0, 1]", "in (0, 1]" or "" when unbounded.
std::string rangeText(const KeyDecl& d);
/// " [s]" or "" when the key has no unit.
std::string unitText(const KeyDecl& d);
std::string joinWords(const std::vector<std::string>& words, const std::string& separator);

}  // namespace mlpgr::io
