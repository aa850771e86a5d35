// DictReader: typed, validated lookups of one dictionary against its schema.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "io/dictionary/DictionaryParser.hpp"
#include "io/dictionary/KeySchema.hpp"
#include "io/dictionary/KeyText.hpp"

namespace mlpgr::io {

namespace {

using Tokens = std::vector<Value>;

/// The value as read, for messages; long values are shortened.
std::string got(const Tokens& tokens) {
  std::string text;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (i > 0) text += ' ';
    text += tokens[i].toString();
  }
  constexpr std::size_t longest = 60;
  if (text.size() > longest) text = text.substr(0, longest) + "...";
  return text;
}

std::string expected(const std::string& what, const Tokens& tokens) {
  return "expected " + what + ", got '" + got(tokens) + "'";
}

bool inRange(double v, const KeyDecl& d) {
  const bool aboveMin = d.minExclusive ? v > d.min : v >= d.min;
  const bool belowMax = d.maxExclusive ? v < d.max : v <= d.max;
  return aboveMin && belowMax;
}

/// "a scalar > 0 [s]": the type, the range and the unit.
std::string constrained(const std::string& what, const KeyDecl& d) {
  const std::string range = rangeText(d);
  return what + (range.empty() ? "" : " " + range) + unitText(d);
}

const Value* single(const Tokens& t) { return t.size() == 1 ? &t.front() : nullptr; }

const std::vector<Value>* listOf(const Tokens& t) {
  const Value* v = single(t);
  return v != nullptr && v->isList() ? &v->items() : nullptr;
}

bool toVector(const Value& v, Vec2& out) {
  if (!v.isList()) return false;
  const auto& items = v.items();
  if (items.size() != 2 && items.size() != 3) return false;
  if (!std::all_of(items.begin(), items.end(), [](const Value& i) { return i.isNumber(); })) return false;
  out = Vec2(items.front().asNumber(), items.back().asNumber());  // (x z) or (x y z) without y
  return true;
}

bool toBool(const std::string& word, bool& out) {
  std::string w = word;
  std::transform(w.begin(), w.end(), w.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (w == "on" || w == "yes" || w == "true") {
    out = true;
    return true;
  }
  if (w == "off" || w == "no" || w == "false") {
    out = false;
    return true;
  }
  return false;
}

}  // namespace

DictReader::DictReader(const Dictionary& dict, const DictSchema& schema, Diagnostics& diagnostics)
    : dict_(dict), schema_(schema), diagnostics_(diagnostics) {}

const KeyDecl& DictReader::decl(std::string_view key) const {
  const KeyDecl* d = schema_.find(key);
  if (d == nullptr) {
    throw std::logic_error("DictReader: key '" + std::string(key) + "' is not declared in schema " +
                           schema_.name);
  }
  return *d;
}

const Entry* DictReader::lookup(const KeyDecl& d) {
  const Entry* e = dict_.findEntry(d.name);
  if (e != nullptr) {
    e->used = true;
    return e;
  }
  if (d.required()) {
    diagnostics_.error(dict_.position(), "missing required key '" + d.name + "' in " + schema_.name + " (" +
                                             keyTypeName(d.type) + unitText(d) +
                                             (d.doc.empty() ? "" : ": " + d.doc) + ")");
  }
  return nullptr;
}

void DictReader::record(const KeyDecl& d, std::string value, bool isDefault) {
  EffectiveSetting setting{d.name, std::move(value), isDefault, d.unit};
  for (EffectiveSetting& s : settings_) {
    if (s.key == d.name) {
      s = std::move(setting);
      return;
    }
  }
  settings_.push_back(std::move(setting));
}

template <class T, class Convert>
T DictReader::read(std::string_view key, KeyType type, T zero, Convert convert) {
  const KeyDecl& d = decl(key);
  if (d.type != type) {
    throw std::logic_error("DictReader: key '" + d.name + "' is declared as " + keyTypeName(d.type) +
                           ", read as " + keyTypeName(type));
  }
  if (const Entry* e = lookup(d)) {
    T value = zero;
    const std::string why = convert(e->tokens, value);
    if (why.empty()) {
      record(d, e->valueString(), false);
      return value;
    }
    diagnostics_.error(e->position, "key '" + d.name + "': " + why);
  }
  if (!d.defaultValue) return zero;
  T value = zero;
  const Tokens tokens = DictionaryParser::parseValue(*d.defaultValue, "<default of " + d.name + ">");
  const std::string why = convert(tokens, value);
  if (!why.empty())
    throw std::logic_error("schema " + schema_.name + ": default of key '" + d.name + "': " + why);
  record(d, *d.defaultValue, true);
  return value;
}

double DictReader::scalar(std::string_view key) {
  return read<double>(key, KeyType::Scalar, 0.0, [&](const Tokens& t, double& out) -> std::string {
    const Value* v = single(t);
    if (v == nullptr || !v->isNumber()) return expected("a scalar", t);
    out = v->asNumber();
    if (!inRange(out, decl(key))) return expected(constrained("a scalar", decl(key)), t);
    return "";
  });
}

long long DictReader::integer(std::string_view key) {
  return read<long long>(key, KeyType::Integer, 0, [&](const Tokens& t, long long& out) -> std::string {
    const Value* v = single(t);
    constexpr double largest = 9007199254740992.0;  // 2^53: every whole double below is exact
    if (v == nullptr || !v->isNumber() || std::floor(v->asNumber()) != v->asNumber() ||
        std::fabs(v->asNumber()) > largest) {
      return expected("an integer", t);
    }
    out = static_cast<long long>(v->asNumber());
    if (!inRange(v->asNumber(), decl(key))) return expected(constrained("an integer", decl(key)), t);
    return "";
  });
}

bool DictReader::flag(std::string_view key) {
  return read<bool>(key, KeyType::Bool, false, [&](const Tokens& t, bool& out) -> std::string {
    const Value* v = single(t);
    if (v == nullptr || !v->isWord() || !toBool(v->text(), out)) {
      return expected("a bool (on/off, yes/no, true/false)", t);
    }
    return "";
  });
}

std::string DictReader::word(std::string_view key) {
  return read<std::string>(key, KeyType::Word, "", [&](const Tokens& t, std::string& out) -> std::string {
    const Value* v = single(t);
    if (v == nullptr || !v->isWord()) return expected("a word", t);
    out = v->text();
    const auto& choices = decl(key).choices;
    if (choices.empty() || std::find(choices.begin(), choices.end(), out) != choices.end()) return "";
    std::string why = "'" + out + "' is not a valid choice; expected one of " + joinWords(choices, ", ");
    const std::string near = nearestKey(out, choices);
    if (!near.empty()) why += "; did you mean '" + near + "'?";
    return why;
  });
}

std::string DictReader::string(std::string_view key) {
  return read<std::string>(key, KeyType::String, "", [&](const Tokens& t, std::string& out) -> std::string {
    const Value* v = single(t);
    if (v == nullptr || !(v->isString() || v->isWord())) return expected("a string", t);
    out = v->text();
    return "";
  });
}

Vec2 DictReader::vector(std::string_view key) {
  return read<Vec2>(key, KeyType::Vector, Vec2::Zero(), [&](const Tokens& t, Vec2& out) -> std::string {
    const Value* v = single(t);
    if (v == nullptr || !toVector(*v, out)) return expected("a vector (x z) or (x y z)", t);
    return "";
  });
}

std::vector<double> DictReader::scalarList(std::string_view key) {
  using List = std::vector<double>;
  return read<List>(key, KeyType::ScalarList, List{}, [&](const Tokens& t, List& out) -> std::string {
    const auto* items = listOf(t);
    if (items == nullptr) return expected("a list of scalars (a b ...)", t);
    for (const Value& item : *items) {
      if (!item.isNumber()) return expected("a list of scalars (a b ...)", t);
      if (!inRange(item.asNumber(), decl(key)))
        return expected(constrained("a list of scalars", decl(key)), t);
      out.push_back(item.asNumber());
    }
    return "";
  });
}

std::vector<Vec2> DictReader::vectorList(std::string_view key) {
  using List = std::vector<Vec2>;
  return read<List>(key, KeyType::VectorList, List{}, [&](const Tokens& t, List& out) -> std::string {
    const auto* items = listOf(t);
    if (items == nullptr) return expected("a list of vectors ((x z) ...)", t);
    for (const Value& item : *items) {
      Vec2 v = Vec2::Zero();
      if (!toVector(item, v)) return expected("a list of vectors ((x z) ...)", t);
      out.push_back(v);
    }
    return "";
  });
}

std::vector<std::string> DictReader::wordList(std::string_view key) {
  using List = std::vector<std::string>;
  return read<List>(key, KeyType::WordList, List{}, [&](const Tokens& t, List& out) -> std::string {
    const auto* items = listOf(t);
    if (items == nullptr) return expected("a list of words (a b ...)", t);
    for (const Value& item : *items) {
      if (!item.isWord() && !item.isString()) return expected("a list of words (a b ...)", t);
      out.push_back(item.text());
    }
    return "";
  });
}

std::vector<std::vector<double>> DictReader::table(std::string_view key) {
  using Table = std::vector<std::vector<double>>;
  return read<Table>(key, KeyType::Table, Table{}, [&](const Tokens& t, Table& out) -> std::string {
    const auto* rows = listOf(t);
    const std::string what = "a table of rows of numbers ((a b ...) (a b ...) ...)";
    if (rows == nullptr) return expected(what, t);
    for (const Value& row : *rows) {
      if (!row.isList()) return expected(what, t);
      std::vector<double> values;
      for (const Value& item : row.items()) {
        if (!item.isNumber()) return expected(what, t);
        values.push_back(item.asNumber());
      }
      if (!out.empty() && values.size() != out.front().size()) {
        return "expected every row of the table to have " + std::to_string(out.front().size()) +
               " numbers like the first, but row " + std::to_string(out.size() + 1) + " has " +
               std::to_string(values.size());
      }
      out.push_back(std::move(values));
    }
    return "";
  });
}

const Dictionary* DictReader::dict(std::string_view key) {
  const KeyDecl& d = decl(key);
  if (d.type != KeyType::Dict)
    throw std::logic_error("DictReader: key '" + d.name + "' is not declared as dict");
  const Entry* e = lookup(d);
  if (e == nullptr) {
    if (d.defaultValue) record(d, *d.defaultValue, true);
    return nullptr;
  }
  if (!e->isDict()) {
    diagnostics_.error(e->position, "key '" + d.name + "': " + expected("a dictionary { ... }", e->tokens));
    return nullptr;
  }
  record(d, "{...}", false);
  return &e->tokens.front().asDict();
}

std::vector<std::pair<std::string, const Dictionary*>> DictReader::dictList(std::string_view key) {
  const KeyDecl& d = decl(key);
  if (d.type != KeyType::DictList)
    throw std::logic_error("DictReader: key '" + d.name + "' is not declared as dictList");
  std::vector<std::pair<std::string, const Dictionary*>> out;
  const Entry* e = lookup(d);
  if (e == nullptr) {
    if (d.defaultValue) record(d, *d.defaultValue, true);
    return out;
  }
  const std::string what = "a list of dictionaries (name { ... } ...)";
  if (e->isDict()) {
    for (const Entry& sub : e->tokens.front().asDict().entries()) {
      sub.used = true;
      if (!sub.isDict()) {
        diagnostics_.error(sub.position, "key '" + d.name + "': expected only sub-dictionaries, but '" +
                                             sub.key + "' is '" + sub.valueString() + "'");
        continue;
      }
      out.emplace_back(sub.key, &sub.tokens.front().asDict());
    }
  } else if (const auto* items = listOf(e->tokens)) {
    for (std::size_t i = 0; i < items->size(); ++i) {
      const Value& item = (*items)[i];
      const bool named = item.isWord() && i + 1 < items->size() && (*items)[i + 1].isDict();
      if (named) continue;  // the name is picked up with the dictionary that follows
      if (!item.isDict()) {
        diagnostics_.error(e->position, "key '" + d.name + "': " + expected(what, e->tokens));
        return {};
      }
      const bool hasName = i > 0 && (*items)[i - 1].isWord();
      out.emplace_back(hasName ? (*items)[i - 1].text() : std::to_string(out.size()), &item.asDict());
    }
  } else {
    diagnostics_.error(e->position, "key '" + d.name + "': " + expected(what, e->tokens));
    return out;
  }
  record(d, "(" + std::to_string(out.size()) + " dictionaries)", false);
  return out;
}

bool DictReader::found(std::string_view key) const { return dict_.found(key); }

SourcePosition DictReader::positionOf(std::string_view key) const {
  const Entry* e = dict_.findEntry(key);
  return e != nullptr ? e->position : dict_.position();
}

void DictReader::error(std::string_view key, const std::string& message) {
  diagnostics_.error(positionOf(key), "key '" + std::string(key) + "': " + message);
}

void DictReader::finish() {
  std::vector<std::string> names;
  names.reserve(schema_.keys.size());
  for (const KeyDecl& d : schema_.keys) names.push_back(d.name);
  for (const Entry& e : dict_.entries()) {
    if (schema_.find(e.key) != nullptr) continue;
    std::string message = "unknown key '" + e.key + "' in " + schema_.name;
    const std::string near = nearestKey(e.key, names);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    diagnostics_.error(e.position, message);
    e.used = true;
    if (e.isDict()) e.tokens.front().asDict().markAllUsed();
  }
}

std::shared_ptr<Dictionary> loadDictionaryIfPresent(const std::filesystem::path& file,
                                                    Diagnostics& diagnostics) {
  if (!std::filesystem::exists(file)) return std::make_shared<Dictionary>(file.filename().string());
  try {
    return std::make_shared<Dictionary>(Dictionary::fromFile(file));
  } catch (const DictionaryParseError& e) {
    diagnostics.error(e.position(), e.what());
  }
  return std::make_shared<Dictionary>(file.filename().string());
}

void appendSettings(std::vector<EffectiveSetting>& out, const DictReader& reader, const std::string& prefix) {
  for (auto setting : reader.settings()) {
    setting.key = prefix + setting.key;
    out.push_back(std::move(setting));
  }
}

}  // namespace mlpgr::io
