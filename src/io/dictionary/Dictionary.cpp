// Dictionary, Value and Entry: storage, lookup, used-entry tracking and writing back to text.
// Parsing lives in DictionaryParser.cpp.
#include "io/dictionary/Dictionary.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "io/dictionary/DictionaryParser.hpp"

namespace mlpgr::io {

std::string SourcePosition::str() const { return file + ":" + std::to_string(line); }

DictionaryParseError::DictionaryParseError(SourcePosition pos, const std::string& message)
    : std::runtime_error(pos.str() + ": " + message), position_(std::move(pos)) {}

// ---------------------------------------------------------------------------------------------
// Value

Value Value::number(double v, std::string text, SourcePosition pos) {
  Value value;
  value.kind_ = Kind::Number;
  value.number_ = v;
  value.text_ = std::move(text);
  value.position_ = std::move(pos);
  return value;
}

Value Value::word(std::string w, SourcePosition pos) {
  Value value;
  value.kind_ = Kind::Word;
  value.text_ = std::move(w);
  value.position_ = std::move(pos);
  return value;
}

Value Value::string(std::string s, SourcePosition pos) {
  Value value;
  value.kind_ = Kind::String;
  value.text_ = std::move(s);
  value.position_ = std::move(pos);
  return value;
}

Value Value::list(std::vector<Value> items, SourcePosition pos) {
  Value value;
  value.kind_ = Kind::List;
  value.items_ = std::move(items);
  value.position_ = std::move(pos);
  return value;
}

Value Value::dict(std::shared_ptr<Dictionary> d, SourcePosition pos) {
  if (!d) throw std::logic_error("Value::dict: null dictionary");
  Value value;
  value.kind_ = Kind::Dict;
  value.dict_ = std::move(d);
  value.position_ = std::move(pos);
  return value;
}

double Value::asNumber() const {
  if (kind_ != Kind::Number) throw std::logic_error("Value::asNumber on a non-number '" + toString() + "'");
  return number_;
}

const std::string& Value::text() const {
  if (kind_ == Kind::List || kind_ == Kind::Dict)
    throw std::logic_error("Value::text on a list or dictionary");
  return text_;
}

const std::vector<Value>& Value::items() const {
  if (kind_ != Kind::List) throw std::logic_error("Value::items on a non-list '" + toString() + "'");
  return items_;
}

const Dictionary& Value::asDict() const {
  if (kind_ != Kind::Dict) throw std::logic_error("Value::asDict on a non-dictionary '" + toString() + "'");
  return *dict_;
}

Dictionary& Value::asDict() {
  if (kind_ != Kind::Dict) throw std::logic_error("Value::asDict on a non-dictionary '" + toString() + "'");
  return *dict_;
}

Value Value::deepCopy() const {
  Value copy;
  copy.kind_ = kind_;
  copy.number_ = number_;
  copy.text_ = text_;
  copy.position_ = position_;
  if (kind_ == Kind::List) {
    copy.items_.reserve(items_.size());
    for (const Value& item : items_) copy.items_.push_back(item.deepCopy());
  } else if (kind_ == Kind::Dict) {
    auto d = std::make_shared<Dictionary>(dict_->name(), dict_->position());
    for (const Entry& e : dict_->entries()) {
      Entry c{e.key, e.position, {}, false};
      for (const Value& t : e.tokens) c.tokens.push_back(t.deepCopy());
      d->set(std::move(c));
    }
    copy.dict_ = std::move(d);
  }
  return copy;
}

std::size_t Value::nodeCount() const {
  std::size_t n = 1;
  if (kind_ == Kind::List) {
    for (const Value& item : items_) n += item.nodeCount();
  } else if (kind_ == Kind::Dict) {
    for (const Entry& e : dict_->entries()) {
      for (const Value& t : e.tokens) n += t.nodeCount();
    }
  }
  return n;
}

int Value::depth() const {
  int d = 0;
  if (kind_ == Kind::List) {
    for (const Value& item : items_) d = std::max(d, item.depth());
    return d + 1;
  }
  if (kind_ == Kind::Dict) {
    for (const Entry& e : dict_->entries()) {
      for (const Value& t : e.tokens) d = std::max(d, t.depth());
    }
    return d + 1;
  }
  return 0;
}

namespace {

std::string formatNumber(double v) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

/// A key that re-reads as the same single word token (otherwise it is written quoted).
bool isPlainKey(const std::string& key) {
  if (key.empty() || key[0] == '$' || key[0] == '#') return false;
  for (std::size_t i = 0; i < key.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(key[i]);
    if (c <= 0x20 || c == 0x7f) return false;
    if (c == '"' || c == ';' || c == '{' || c == '}' || c == '(' || c == ')') return false;
    if (c == '/' && i + 1 < key.size() && (key[i + 1] == '/' || key[i + 1] == '*')) return false;
  }
  return true;
}

std::string keyText(const std::string& key) { return isPlainKey(key) ? key : quoted(key); }

void writeInline(const Dictionary& dict, std::string& out) {
  for (const Entry& e : dict.entries()) {
    out += keyText(e.key);
    if (e.isDict()) {
      out += " " + e.tokens.front().toString() + " ";
    } else {
      out += " " + e.valueString() + "; ";
    }
  }
}

}  // namespace

std::string Value::toString() const {
  switch (kind_) {
    case Kind::Number: return text_.empty() ? formatNumber(number_) : text_;
    case Kind::Word: return text_;
    case Kind::String: return quoted(text_);
    case Kind::List: {
      std::string out = "(";
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i > 0) out += ' ';
        out += items_[i].toString();
      }
      return out + ")";
    }
    case Kind::Dict: {
      std::string out = "{ ";
      writeInline(*dict_, out);
      return out + "}";
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Entry

std::string Entry::valueString() const {
  std::string out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (i > 0) out += ' ';
    out += tokens[i].toString();
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Dictionary

Dictionary::Dictionary(std::string name, SourcePosition pos)
    : name_(std::move(name)), position_(std::move(pos)) {}

Dictionary Dictionary::fromFile(const std::filesystem::path& path) {
  return DictionaryParser::parseFile(path);
}

Dictionary Dictionary::fromString(std::string_view text, const std::string& fileName) {
  return DictionaryParser::parseString(text, fileName);
}

bool Dictionary::found(std::string_view key) const { return findEntry(key) != nullptr; }

const Entry* Dictionary::findEntry(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

Entry* Dictionary::findEntry(std::string_view key) {
  for (Entry& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

const Dictionary* Dictionary::findDict(std::string_view key) const {
  const Entry* e = findEntry(key);
  if (e == nullptr || !e->isDict()) return nullptr;
  return &e->tokens.front().asDict();
}

std::vector<std::string> Dictionary::keys() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const Entry& e : entries_) out.push_back(e.key);
  return out;
}

void Dictionary::set(Entry entry) {
  if (Entry* existing = findEntry(entry.key)) {
    *existing = std::move(entry);
  } else {
    entries_.push_back(std::move(entry));
  }
}

void Dictionary::setValue(const std::string& key, const std::string& valueText) {
  Entry entry;
  entry.key = key;
  entry.tokens = DictionaryParser::parseValue(valueText, "<setValue " + key + ">");
  entry.position = entry.tokens.empty() ? position_ : entry.tokens.front().position();
  set(std::move(entry));
}

bool Dictionary::remove(std::string_view key) {
  auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (it == entries_.end()) return false;
  entries_.erase(it);
  return true;
}

namespace {

void collectUnusedInValue(const Value& v, std::vector<std::pair<std::string, const Entry*>>& out,
                          const std::string& prefix) {
  if (v.isDict()) {
    v.asDict().collectUnused(out, prefix + "/");
    return;
  }
  if (!v.isList()) return;
  // Dictionaries in a list are named like DictReader::dictList names them: the word before, or
  // their index among the dictionaries of the list.
  const auto& items = v.items();
  std::size_t dictIndex = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].isDict()) {
      const bool named = i > 0 && items[i - 1].isWord();
      const std::string name = named ? items[i - 1].text() : std::to_string(dictIndex);
      ++dictIndex;
      items[i].asDict().collectUnused(out, prefix + "/" + name + "/");
    } else if (items[i].isList()) {
      collectUnusedInValue(items[i], out, prefix + "/" + std::to_string(i));
    }
  }
}

void markValueUsed(const Value& v) {
  if (v.isDict()) {
    v.asDict().markAllUsed();
  } else if (v.isList()) {
    for (const Value& item : v.items()) markValueUsed(item);
  }
}

}  // namespace

void Dictionary::collectUnused(std::vector<std::pair<std::string, const Entry*>>& out,
                               const std::string& prefix) const {
  for (const Entry& e : entries_) {
    if (!e.used) {
      out.emplace_back(prefix + e.key, &e);
      continue;
    }
    for (const Value& t : e.tokens) collectUnusedInValue(t, out, prefix + e.key);
  }
}

std::vector<const Entry*> Dictionary::unusedEntries() const {
  std::vector<std::pair<std::string, const Entry*>> named;
  collectUnused(named, "");
  std::vector<const Entry*> out;
  out.reserve(named.size());
  for (const auto& [path, entry] : named) out.push_back(entry);
  return out;
}

void Dictionary::markAllUsed() const {
  for (const Entry& e : entries_) {
    e.used = true;
    for (const Value& t : e.tokens) markValueUsed(t);
  }
}

std::string Dictionary::toString(int indent) const {
  const std::string pad(static_cast<std::size_t>(std::max(indent, 0)), ' ');
  std::string out;
  auto writeDict = [&](const std::string& key, const Dictionary& d) {
    out += pad + keyText(key) + "\n" + pad + "{\n" + d.toString(indent + 4) + pad + "}\n";
  };
  if (header_) writeDict("FoamFile", *header_);
  for (const Entry& e : entries_) {
    if (e.isDict()) {
      writeDict(e.key, e.tokens.front().asDict());
      continue;
    }
    std::string key = keyText(e.key);
    if (key.size() < 15) key.resize(15, ' ');
    out += pad + key + " " + e.valueString() + ";\n";
  }
  return out;
}

std::string exactNumberText(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string exactNumberListText(const std::vector<double>& values) {
  std::string text = "(";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? " " : "") + exactNumberText(values[i]);
  return text + ")";
}

}  // namespace mlpgr::io
