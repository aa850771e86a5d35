#pragma once
// The OpenFOAM-syntax dictionary parser (internal to io/dictionary; use Dictionary::fromFile/fromString).
// Recursive descent over a small lexer; $-substitution is resolved while parsing, #include splices
// another file into the current dictionary. Nesting is limited to 64 levels of `{`/`(` so that
// hostile input cannot overflow the stack.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/dictionary/Dictionary.hpp"

namespace mlpgr::io {

class DictLexer;
struct DictToken;

class DictionaryParser {
 public:
  /// Deepest allowed nesting of dictionaries and lists.
  static constexpr int maxDepth = 64;
  /// Deepest allowed chain of #include files.
  static constexpr int maxIncludeDepth = 32;
  /// Most values that $-substitution may copy in one parse (stops exponential blow-up).
  static constexpr std::size_t maxSplicedValues = 250000;
  /// Largest file #include or fromFile reads [bytes].
  static constexpr std::uintmax_t maxFileBytes = 64u << 20;

  static Dictionary parseFile(const std::filesystem::path& path);
  static Dictionary parseString(std::string_view text, const std::string& fileName);
  /// The tokens of one entry value given as text (no `;`), e.g. "(0 1)" or "{ a 1; }".
  static std::vector<Value> parseValue(std::string_view text, const std::string& fileName);

 private:
  enum class Level { MainTop, IncludedTop, Nested };

  void parseEntries(DictLexer& lexer, Dictionary& dict, Level level, const SourcePosition* openedAt);
  void parseEntry(DictLexer& lexer, Dictionary& dict, Level level, const DictToken& keyToken);
  void parseValueTokens(DictLexer& lexer, const DictToken& token, std::vector<Value>& out);
  Value parseList(DictLexer& lexer, const DictToken& open);
  Value parseDictValue(DictLexer& lexer, const DictToken& open, const std::string& name,
                       const SourcePosition& pos);
  void directive(DictLexer& lexer, const DictToken& token, Dictionary& dict);
  void include(DictLexer& lexer, const DictToken& token, Dictionary& dict, bool optional);
  void mergeVariable(DictLexer& lexer, const DictToken& token, Dictionary& dict, Level level);
  const Entry& resolve(const DictToken& variable) const;
  std::vector<Value> copyForSplice(const Entry& source, const DictToken& variable);
  void addEntry(Dictionary& dict, Entry entry, Level level);
  void enter(const SourcePosition& pos);
  void leave() { --depth_; }

  std::vector<Dictionary*> scopes_;
  std::vector<std::filesystem::path> includeStack_;  ///< canonical paths of the files being read
  std::vector<std::string> includeNames_;            ///< the same, as shown in messages
  int depth_ = 0;
  std::size_t splicedValues_ = 0;
};

}  // namespace mlpgr::io
