// Key declarations, diagnostics, the schema registry and the markdown dictionary reference.
#include "io/dictionary/KeySchema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/Error.hpp"
#include "io/dictionary/KeyText.hpp"

namespace mlpgr::io {

std::string keyTypeName(KeyType type) {
  switch (type) {
    case KeyType::Scalar: return "scalar";
    case KeyType::Integer: return "integer";
    case KeyType::Bool: return "bool";
    case KeyType::Word: return "word";
    case KeyType::String: return "string";
    case KeyType::Vector: return "vector";
    case KeyType::ScalarList: return "scalarList";
    case KeyType::VectorList: return "vectorList";
    case KeyType::WordList: return "wordList";
    case KeyType::Dict: return "dict";
    case KeyType::DictList: return "dictList";
    case KeyType::Table: return "table";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Builders

KeyDecl scalarKey(std::string name, std::optional<std::string> def, std::string unit, std::string doc,
                  double min, double max, bool minExclusive) {
  KeyDecl d;
  d.name = std::move(name);
  d.type = KeyType::Scalar;
  d.defaultValue = std::move(def);
  d.unit = std::move(unit);
  d.doc = std::move(doc);
  d.min = min;
  d.max = max;
  d.minExclusive = minExclusive;
  return d;
}

KeyDecl integerKey(std::string name, std::optional<std::string> def, std::string doc, double min,
                   double max) {
  KeyDecl d = typedKey(std::move(name), KeyType::Integer, std::move(def), "", std::move(doc));
  d.min = min;
  d.max = max;
  return d;
}

KeyDecl boolKey(std::string name, std::optional<std::string> def, std::string doc) {
  return typedKey(std::move(name), KeyType::Bool, std::move(def), "", std::move(doc));
}

KeyDecl wordKey(std::string name, std::optional<std::string> def, std::vector<std::string> choices,
                std::string doc) {
  KeyDecl d = typedKey(std::move(name), KeyType::Word, std::move(def), "", std::move(doc));
  d.choices = std::move(choices);
  return d;
}

KeyDecl stringKey(std::string name, std::optional<std::string> def, std::string doc) {
  return typedKey(std::move(name), KeyType::String, std::move(def), "", std::move(doc));
}

KeyDecl vectorKey(std::string name, std::optional<std::string> def, std::string unit, std::string doc) {
  return typedKey(std::move(name), KeyType::Vector, std::move(def), std::move(unit), std::move(doc));
}

KeyDecl typedKey(std::string name, KeyType type, std::optional<std::string> def, std::string unit,
                 std::string doc, std::string subSchema) {
  KeyDecl d;
  d.name = std::move(name);
  d.type = type;
  d.defaultValue = std::move(def);
  d.unit = std::move(unit);
  d.doc = std::move(doc);
  d.subSchema = std::move(subSchema);
  return d;
}

const KeyDecl* DictSchema::find(std::string_view key) const {
  for (const KeyDecl& d : keys) {
    if (d.name == key) return &d;
  }
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// Text helpers shared with DictReader.cpp (KeyText.hpp)

std::string formatScalar(double v) { return exactNumberText(v); }

std::string rangeText(const KeyDecl& d) {
  const bool hasMin = std::isfinite(d.min);
  const bool hasMax = std::isfinite(d.max);
  if (hasMin && hasMax) {
    return std::string("in ") + (d.minExclusive ? "(" : "[") + formatScalar(d.min) + ", " +
           formatScalar(d.max) + (d.maxExclusive ? ")" : "]");
  }
  if (hasMin) return std::string(d.minExclusive ? "> " : ">= ") + formatScalar(d.min);
  if (hasMax) return std::string(d.maxExclusive ? "< " : "<= ") + formatScalar(d.max);
  return "";
}

std::string unitText(const KeyDecl& d) { return d.unit.empty() ? "" : " [" + d.unit + "]"; }

std::string joinWords(const std::vector<std::string>& words, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += separator;
    out += words[i];
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Diagnostics

namespace {
/// "file:line: message"; "file: message" for a whole-file problem (line 0); the message as it is when
/// it already starts with the file's name (errors of the file readers name their file themselves).
std::string withPosition(const SourcePosition& pos, const std::string& message) {
  if (pos.file.empty() || message.starts_with(pos.file + ":")) return message;
  return (pos.line > 0 ? pos.str() : pos.file) + ": " + message;
}
}  // namespace

void Diagnostics::error(const SourcePosition& pos, const std::string& message) {
  errors_.push_back({pos, withPosition(pos, message)});
}

void Diagnostics::warning(const SourcePosition& pos, const std::string& message) {
  warnings_.push_back({pos, withPosition(pos, message)});
}

std::string Diagnostics::format() const {
  std::string out;
  for (const Message& m : errors_) out += m.text + "\n";
  return out;
}

void Diagnostics::throwIfErrors() const {
  if (hasErrors()) throw InputError(format());
}

// ---------------------------------------------------------------------------------------------
// Registry

SchemaRegistry& SchemaRegistry::instance() {
  static SchemaRegistry registry;
  return registry;
}

void SchemaRegistry::add(const DictSchema* schema) {
  if (schema == nullptr || std::find(schemas_.begin(), schemas_.end(), schema) != schemas_.end()) return;
  schemas_.push_back(schema);
}

const DictSchema* SchemaRegistry::find(std::string_view name) const {
  for (const DictSchema* s : schemas_) {
    if (s->name == name) return s;
  }
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// Reference

namespace {

std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string code(const std::string& text) { return text.empty() ? "" : "`" + cell(text) + "`"; }

std::string keyRow(const KeyDecl& d) {
  const std::string def = d.required() ? "*required*" : code(*d.defaultValue);
  const std::string range = d.choices.empty() ? rangeText(d) : joinWords(d.choices, ", ");
  std::string doc = d.doc;
  if (!d.subSchema.empty()) doc += (doc.empty() ? "" : " ") + std::string("(see `") + d.subSchema + "`)";
  return "| `" + cell(d.name) + "` | " + keyTypeName(d.type) + " | " + def + " | " + cell(range) + " | " +
         cell(d.unit) + " | " + cell(doc) + " |\n";
}

}  // namespace

std::string dictionaryReferenceMarkdown(const std::vector<const DictSchema*>& schemas) {
  std::string out;
  for (const DictSchema* s : schemas) {
    out += "## " + s->name + "\n\n";
    if (!s->file.empty()) out += "File: `" + s->file + "`\n\n";
    if (!s->doc.empty()) out += s->doc + "\n\n";
    out += "| key | type | default | range/choices | unit | description |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const KeyDecl& d : s->keys) out += keyRow(d);
    out += "\n";
  }
  return out;
}

}  // namespace mlpgr::io
