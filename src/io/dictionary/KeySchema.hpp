#pragma once
// Key declarations: each module declares its keys once (type, default, range or choices, unit,
// one line of documentation). The same declaration validates input, prints effective settings,
// feeds checkCase and the generated dictionary reference.
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/Types.hpp"
#include "io/dictionary/Dictionary.hpp"

namespace mlpgr::io {

enum class KeyType {
  Scalar,      ///< one number
  Integer,     ///< one whole number
  Bool,        ///< on/off/yes/no/true/false
  Word,        ///< one word (often with choices)
  String,      ///< a quoted string or a word
  Vector,      ///< (x z) or (x y z); 3-component input drops y
  ScalarList,  ///< (a b c ...)
  VectorList,  ///< ((x z) (x z) ...)
  WordList,    ///< (w1 w2 ...)
  Dict,        ///< a sub-dictionary read with its own schema
  DictList,    ///< a list of sub-dictionaries, or a dictionary of named sub-dictionaries
  Table        ///< list of rows of numbers: ((t v) (t v) ...)
};

/// Text name of a key type as shown in messages and the reference ("scalar", "vector", ...).
std::string keyTypeName(KeyType type);

struct KeyDecl {
  std::string name;
  KeyType type = KeyType::Scalar;
  /// Default in dictionary syntax ("0.05", "(0 -9.81)", "on"); empty optional = required key.
  std::optional<std::string> defaultValue;
  std::string unit;  ///< "m", "s", "m/s", "-" (dimensionless) or "" (not a quantity)
  std::string doc;   ///< one line
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool minExclusive = false;
  bool maxExclusive = false;
  std::vector<std::string> choices;  ///< for Word keys: the valid words
  /// Name of the nested schema for Dict / DictList keys (documentation cross-reference).
  std::string subSchema;

  bool required() const { return !defaultValue.has_value(); }
};

/// Builder-style helpers for declaring keys compactly in a module's schema() function.
KeyDecl scalarKey(std::string name, std::optional<std::string> def, std::string unit, std::string doc,
                  double min = -std::numeric_limits<double>::infinity(),
                  double max = std::numeric_limits<double>::infinity(), bool minExclusive = false);
KeyDecl integerKey(std::string name, std::optional<std::string> def, std::string doc, double min, double max);
KeyDecl boolKey(std::string name, std::optional<std::string> def, std::string doc);
KeyDecl wordKey(std::string name, std::optional<std::string> def, std::vector<std::string> choices,
                std::string doc);
KeyDecl stringKey(std::string name, std::optional<std::string> def, std::string doc);
KeyDecl vectorKey(std::string name, std::optional<std::string> def, std::string unit, std::string doc);
KeyDecl typedKey(std::string name, KeyType type, std::optional<std::string> def, std::string unit,
                 std::string doc, std::string subSchema = "");

/// The declared keys of one dictionary (or one kind of sub-dictionary).
struct DictSchema {
  std::string name;  ///< e.g. "controlDict", "seedParticlesDict::box"
  std::string file;  ///< case-relative path, e.g. "system/controlDict" ("" for nested schemas)
  std::string doc;
  std::vector<KeyDecl> keys;
  const KeyDecl* find(std::string_view key) const;
};

/// All problems found while reading a case, reported together (checkCase) or thrown (solver).
class Diagnostics {
 public:
  struct Message {
    SourcePosition position;
    std::string text;  ///< full message including "file:line: "
  };
  void error(const SourcePosition& pos, const std::string& message);
  void warning(const SourcePosition& pos, const std::string& message);
  bool hasErrors() const { return !errors_.empty(); }
  const std::vector<Message>& errors() const { return errors_; }
  const std::vector<Message>& warnings() const { return warnings_; }
  /// All errors, one per line.
  std::string format() const;
  /// Throws InputError with format() if there are errors.
  void throwIfErrors() const;

 private:
  std::vector<Message> errors_;
  std::vector<Message> warnings_;
};

/// Nearest candidate by edit distance (Damerau-Levenshtein), or "" when nothing is close enough.
std::string nearestKey(std::string_view key, const std::vector<std::string>& candidates);

/// One setting as it took effect: key, value text, and whether the default was used.
struct EffectiveSetting {
  std::string key;
  std::string value;
  bool isDefault = false;
  std::string unit;
};

/// Typed reading of one dictionary against its schema. Errors go to Diagnostics (the reader goes
/// on with the default so that all problems are found at once); asking for an undeclared key is
/// a programming error (std::logic_error). finish() reports entries the schema does not declare.
class DictReader {
 public:
  DictReader(const Dictionary& dict, const DictSchema& schema, Diagnostics& diagnostics);

  double scalar(std::string_view key);
  long long integer(std::string_view key);
  bool flag(std::string_view key);
  std::string word(std::string_view key);
  std::string string(std::string_view key);
  Vec2 vector(std::string_view key);
  std::vector<double> scalarList(std::string_view key);
  std::vector<Vec2> vectorList(std::string_view key);
  std::vector<std::string> wordList(std::string_view key);
  std::vector<std::vector<double>> table(std::string_view key);
  /// A sub-dictionary; nullptr (and an error if required) when absent.
  const Dictionary* dict(std::string_view key);
  /// Named sub-dictionaries: from `key { a {..} b {..} }` (names a, b) or `key ( a {..} b {..} );`
  /// or `key ( {..} {..} );` (names "0", "1", ...). Empty when absent and optional.
  std::vector<std::pair<std::string, const Dictionary*>> dictList(std::string_view key);

  bool found(std::string_view key) const;
  /// Position of the entry if present, else of the dictionary.
  SourcePosition positionOf(std::string_view key) const;
  /// Report an error about a key's value (for checks a module makes beyond type and range).
  void error(std::string_view key, const std::string& message);

  /// Reports every entry the schema does not declare ("did you mean ...?"); marks them used so a
  /// later global unused-entry check does not report them twice.
  void finish();

  const std::vector<EffectiveSetting>& settings() const { return settings_; }
  const Dictionary& dictionary() const { return dict_; }
  const DictSchema& schema() const { return schema_; }
  Diagnostics& diagnostics() { return diagnostics_; }

 private:
  const KeyDecl& decl(std::string_view key) const;
  const Entry* lookup(const KeyDecl& d);
  /// Looks `key` up, converts it with `convert(tokens, out) -> error text or ""`, reports errors and
  /// falls back to the default (or `zero` for a required key). Defined and used in DictReader.cpp.
  template <class T, class Convert>
  T read(std::string_view key, KeyType type, T zero, Convert convert);
  void record(const KeyDecl& d, std::string value, bool isDefault);
  const Dictionary& dict_;
  const DictSchema& schema_;
  Diagnostics& diagnostics_;
  std::vector<EffectiveSetting> settings_;
};

/// Registry of every schema in the program, for checkCase and the dictionary reference.
class SchemaRegistry {
 public:
  static SchemaRegistry& instance();
  void add(const DictSchema* schema);
  const std::vector<const DictSchema*>& all() const { return schemas_; }
  const DictSchema* find(std::string_view name) const;

 private:
  std::vector<const DictSchema*> schemas_;
};

/// The dictionary in `file`, or an empty one named after the file when it does not exist or does not
/// parse (the parse error goes to `diagnostics`). Shared so that a module can keep it alive for the
/// unused-entry check.
std::shared_ptr<Dictionary> loadDictionaryIfPresent(const std::filesystem::path& file,
                                                    Diagnostics& diagnostics);

/// Appends the reader's effective settings to `out`, keys prefixed by `prefix` ("mlpgrSchemes/").
void appendSettings(std::vector<EffectiveSetting>& out, const DictReader& reader, const std::string& prefix);

/// Markdown reference of the given schemas: every dictionary, key, type, default, range, unit, doc.
std::string dictionaryReferenceMarkdown(const std::vector<const DictSchema*>& schemas);

}  // namespace mlpgr::io
