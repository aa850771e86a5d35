#pragma once
// An OpenFOAM-syntax dictionary: FoamFile header, `key value;` entries, nested `{}` dictionaries,
// `( )` lists, `//` and `/* */` comments, `$var` / `$dict/var` substitution, `#include "file"`.
// Every entry remembers its file and line and whether anything read it.
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace mlpgr::io {

/// Where a token or entry was read: file name as given to the parser and 1-based line.
struct SourcePosition {
  std::string file;
  int line = 0;
  /// "file:line"
  std::string str() const;
};

class Dictionary;

/// One token or list of tokens of an entry value.
class Value {
 public:
  enum class Kind { Number, Word, String, List, Dict };

  static Value number(double v, std::string text, SourcePosition pos);
  static Value word(std::string w, SourcePosition pos);
  static Value string(std::string s, SourcePosition pos);
  static Value list(std::vector<Value> items, SourcePosition pos);
  static Value dict(std::shared_ptr<Dictionary> d, SourcePosition pos);

  Kind kind() const { return kind_; }
  const SourcePosition& position() const { return position_; }
  bool isNumber() const { return kind_ == Kind::Number; }
  bool isWord() const { return kind_ == Kind::Word; }
  bool isString() const { return kind_ == Kind::String; }
  bool isList() const { return kind_ == Kind::List; }
  bool isDict() const { return kind_ == Kind::Dict; }

  double asNumber() const;                  ///< precondition isNumber()
  const std::string& text() const;          ///< Word/String text, or the number as written
  const std::vector<Value>& items() const;  ///< precondition isList()
  const Dictionary& asDict() const;         ///< precondition isDict()
  Dictionary& asDict();                     ///< precondition isDict()

  /// The value written back in dictionary syntax, e.g. `(0 1.5)`, `"a b"`, `{ a 1; }`.
  std::string toString() const;

  /// A copy that shares no sub-dictionary with this value (copies of Value otherwise share them).
  Value deepCopy() const;
  /// Number of values in this value counting itself, list items and sub-dictionary tokens.
  std::size_t nodeCount() const;
  /// Nesting depth: 0 for a number/word/string, 1 + deepest item for a list or dictionary.
  int depth() const;

 private:
  Kind kind_ = Kind::Word;
  double number_ = 0.0;
  std::string text_;
  std::vector<Value> items_;
  std::shared_ptr<Dictionary> dict_;
  SourcePosition position_;
};

/// One `key value...;` entry or `key { ... }` sub-dictionary.
struct Entry {
  std::string key;
  SourcePosition position;
  /// The tokens between the key and `;` (after $-substitution); a single Dict token for `key {}`.
  std::vector<Value> tokens;
  mutable bool used = false;

  bool isDict() const { return tokens.size() == 1 && tokens.front().isDict(); }
  /// The value tokens joined back into dictionary syntax.
  std::string valueString() const;
};

/// Syntax error in a dictionary file: message already carries "file:line: ...".
class DictionaryParseError : public std::runtime_error {
 public:
  DictionaryParseError(SourcePosition pos, const std::string& message);
  const SourcePosition& position() const { return position_; }

 private:
  SourcePosition position_;
};

/// An ordered OpenFOAM dictionary. Later duplicate keys replace earlier ones (as in OpenFOAM).
class Dictionary {
 public:
  Dictionary() = default;
  explicit Dictionary(std::string name, SourcePosition pos = {});

  /// Parses a file. `#include` paths are relative to the including file.
  /// Throws DictionaryParseError on syntax errors, IoError if the file cannot be read.
  static Dictionary fromFile(const std::filesystem::path& path);
  /// Parses text; `fileName` is used in positions and to resolve `#include` (relative to its folder).
  static Dictionary fromString(std::string_view text, const std::string& fileName = "<string>");

  const std::string& name() const { return name_; }
  const SourcePosition& position() const { return position_; }

  bool found(std::string_view key) const;
  /// nullptr when absent. Does not mark the entry used.
  const Entry* findEntry(std::string_view key) const;
  Entry* findEntry(std::string_view key);
  /// The sub-dictionary `key`, or nullptr. Does not mark used.
  const Dictionary* findDict(std::string_view key) const;
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<std::string> keys() const;

  /// Adds or replaces an entry (used by the parser and by programs building dictionaries).
  void set(Entry entry);
  void setValue(const std::string& key, const std::string& valueText);  ///< parses valueText
  bool remove(std::string_view key);

  /// The FoamFile header sub-dictionary, if the file had one (not part of entries()).
  const Dictionary* header() const { return header_.get(); }

  /// Entries (recursively, "a/b" paths) that nothing marked used; the FoamFile header is exempt.
  std::vector<const Entry*> unusedEntries() const;
  void collectUnused(std::vector<std::pair<std::string, const Entry*>>& out, const std::string& prefix) const;
  void markAllUsed() const;

  /// The whole dictionary in dictionary syntax (writable back to a file, parses to the same).
  std::string toString(int indent = 0) const;

 private:
  std::string name_;
  SourcePosition position_;
  std::vector<Entry> entries_;
  std::shared_ptr<Dictionary> header_;
  friend class DictionaryParser;
};

/// Shortest text that reads back as exactly the same double ("0.05", "1e-06", "0.30000000000000004"):
/// for state written into a time directory and read again on restart.
std::string exactNumberText(double value);
/// "(a b c)" of exactNumberText() values: a list entry for Dictionary::setValue.
std::string exactNumberListText(const std::vector<double>& values);

}  // namespace mlpgr::io
