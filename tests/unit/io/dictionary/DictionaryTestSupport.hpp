#pragma once
// Helpers shared by the dictionary tests: corpus location, file reading and a structural
// comparison of two dictionaries (keys, token kinds, texts and numbers; positions ignored).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/dictionary/Dictionary.hpp"

namespace mlpgr::io::test {

inline std::filesystem::path corpusDir() {
  return std::filesystem::path(MLPGR_SOURCE_DIR) / "tests" / "unit" / "io" / "dictionary" / "corpus";
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Regular files directly in `dir` (not sub-folders), sorted, optionally skipping a suffix.
inline std::vector<std::filesystem::path> filesIn(const std::filesystem::path& dir,
                                                  const std::string& skipSuffix = "") {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (!skipSuffix.empty() && name.size() >= skipSuffix.size() &&
        name.compare(name.size() - skipSuffix.size(), skipSuffix.size(), skipSuffix) == 0) {
      continue;
    }
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool sameDictionary(const Dictionary& a, const Dictionary& b, std::string& why, const std::string& path = "");

inline bool sameValue(const Value& a, const Value& b, std::string& why, const std::string& path) {
  if (a.kind() != b.kind()) {
    why = path + ": kinds differ: " + a.toString() + " vs " + b.toString();
    return false;
  }
  switch (a.kind()) {
    case Value::Kind::Number:
      if (a.asNumber() != b.asNumber()) why = path + ": numbers differ";
      return a.asNumber() == b.asNumber();
    case Value::Kind::Word:
    case Value::Kind::String:
      if (a.text() != b.text()) why = path + ": texts differ: " + a.text() + " vs " + b.text();
      return a.text() == b.text();
    case Value::Kind::List:
      if (a.items().size() != b.items().size()) {
        why = path + ": list sizes differ";
        return false;
      }
      for (std::size_t i = 0; i < a.items().size(); ++i) {
        if (!sameValue(a.items()[i], b.items()[i], why, path + "[" + std::to_string(i) + "]")) return false;
      }
      return true;
    case Value::Kind::Dict: return sameDictionary(a.asDict(), b.asDict(), why, path + "/");
  }
  return false;
}

inline bool sameDictionary(const Dictionary& a, const Dictionary& b, std::string& why,
                           const std::string& path) {
  if (a.keys() != b.keys()) {
    why = path + ": keys differ";
    return false;
  }
  for (const Entry& ea : a.entries()) {
    const Entry* eb = b.findEntry(ea.key);
    if (ea.tokens.size() != eb->tokens.size()) {
      why = path + ea.key + ": token counts differ";
      return false;
    }
    for (std::size_t i = 0; i < ea.tokens.size(); ++i) {
      if (!sameValue(ea.tokens[i], eb->tokens[i], why, path + ea.key)) return false;
    }
  }
  if ((a.header() == nullptr) != (b.header() == nullptr)) {
    why = path + ": one has a FoamFile header, the other not";
    return false;
  }
  return a.header() == nullptr || sameDictionary(*a.header(), *b.header(), why, path + "FoamFile/");
}

}  // namespace mlpgr::io::test
