#include "ReferenceDocument.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "io/dictionary/KeyText.hpp"

namespace mlpgr::dictref {

using io::DictSchema;
using io::KeyDecl;

namespace {

constexpr const char* contentsHeading = "Contents";
constexpr const char* functionObjectsHeading = "Function objects";

/// Rank of a section in the reference: case files by folder, then function objects, then nested.
int rankOf(const Section& s) {
  const std::string& file = s.schema->file;
  if (s.isFunctionObject()) return 4;
  if (file.empty()) return 5;
  if (file == "system/controlDict") return 0;
  if (file.starts_with("system/")) return 1;
  if (file.starts_with("constant/")) return 2;
  return 3;
}

std::vector<const DictSchema*> allSchemas(const SchemaSet& set) {
  std::vector<const DictSchema*> all = set.dictionaries;
  for (const auto& f : set.functionObjects) all.push_back(f.schema);
  return all;
}

const DictSchema* findByName(const SchemaSet& set, const std::string& name) {
  for (const DictSchema* s : allSchemas(set))
    if (s->name == name) return s;
  return nullptr;
}

std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text + ' ') {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      word += c;
    } else if (!word.empty()) {
      words.push_back(word);
      word.clear();
    }
  }
  return words;
}

/// Nested schemas in the order their parents reach them (depth first), each once.
void appendNested(const DictSchema& parent, const SchemaSet& set, std::vector<Section>& out,
                  std::set<const DictSchema*>& placed) {
  for (const KeyDecl& key : parent.keys)
    for (const DictSchema* target : subSchemaTargets(key, set)) {
      if (!target->file.empty() || placed.count(target)) continue;
      bool isFunctionObject = false;
      for (const auto& f : set.functionObjects) isFunctionObject = isFunctionObject || f.schema == target;
      if (isFunctionObject) continue;
      placed.insert(target);
      out.push_back({target, ""});
      appendNested(*target, set, out, placed);
    }
}

// ---- Markdown text ----

std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out;
}

std::string code(const std::string& text) {
  if (text.empty()) return "";
  const std::string fence = text.find('`') == std::string::npos ? "`" : "``";
  return fence + cell(text) + fence;
}

std::string link(const DictSchema& s) { return "[" + s.name + "](#" + anchorOf(s.name) + ")"; }

std::string links(const std::vector<const DictSchema*>& schemas) {
  std::string out;
  for (const DictSchema* s : schemas) out += (out.empty() ? "" : ", ") + link(*s);
  return out;
}

std::string keyRow(const KeyDecl& key, const SchemaSet& set) {
  const std::string def = key.required() ? "*required*" : code(*key.defaultValue);
  const std::string range = key.choices.empty() ? io::rangeText(key) : io::joinWords(key.choices, ", ");
  std::string meaning = cell(key.doc);
  if (!key.subSchema.empty()) {
    const auto targets = subSchemaTargets(key, set);
    const std::string see = targets.empty() ? code(key.subSchema) : links(targets);
    const bool sentenceEnded = meaning.empty() || meaning.back() == '.';
    meaning += std::string(meaning.empty() ? "" : sentenceEnded ? " " : ". ") + "See " + see + ".";
  }
  return "| `" + cell(key.name) + "` | " + io::keyTypeName(key.type) + " | " + def + " | " + cell(range) +
         " | " + cell(key.unit) + " | " + meaning + " |\n";
}

/// Where a nested schema is used: "`key` in [parent](#parent)" for every key that refers to it.
std::string usedIn(const DictSchema& nested, const SchemaSet& set) {
  std::string out;
  for (const DictSchema* parent : allSchemas(set))
    for (const KeyDecl& key : parent->keys) {
      const auto targets = subSchemaTargets(key, set);
      if (std::find(targets.begin(), targets.end(), &nested) == targets.end()) continue;
      out += (out.empty() ? "" : ", ") + code(key.name) + " in " + link(*parent);
    }
  return out;
}

std::string whereText(const Section& s, const SchemaSet& set) {
  if (s.isFunctionObject())
    return "In `system/controlDict`: `functions { NAME { type " + s.functionObjectType + "; ... } }`";
  if (!s.schema->file.empty()) return "File: `" + s.schema->file + "`";
  const std::string used = usedIn(*s.schema, set);
  return used.empty() ? "Sub-dictionary (not referred to by any key)" : "Sub-dictionary: " + used;
}

std::string sectionText(const Section& s, const SchemaSet& set) {
  std::string out = "## " + s.schema->name + "\n\n" + whereText(s, set) + "\n\n";
  if (!s.schema->doc.empty()) out += s.schema->doc + "\n\n";
  out += "| key | type | default | range/choices | unit | meaning |\n";
  out += "|---|---|---|---|---|---|\n";
  for (const KeyDecl& key : s.schema->keys) out += keyRow(key, set);
  return out + "\n";
}

std::string contentsText(const std::vector<Section>& sections) {
  std::string out = std::string("## ") + contentsHeading + "\n\n";
  const char* groups[] = {"Case files", functionObjectsHeading, "Nested dictionaries"};
  int group = -1;
  for (const Section& s : sections) {
    const int g = s.isFunctionObject() ? 1 : s.schema->file.empty() ? 2 : 0;
    if (g != group) {
      out += std::string(group < 0 ? "" : "\n") + groups[g] + ":\n\n";
      group = g;
    }
    std::string what = s.isFunctionObject() ? "`type " + s.functionObjectType + "`" : code(s.schema->file);
    out += "- " + link(*s.schema) + (what.empty() ? "" : " (" + what + ")") + "\n";
  }
  return out + "\n";
}

const char* preamble =
    "<!-- Generated by mlpgrDictionaryReference from the key declarations (DictSchema) of the "
    "code: do not edit. Regenerate: cmake --build build --target dictionary-reference -->\n"
    "# Dictionary reference\n\n"
    "Every dictionary mlpgrFsi reads and every key it accepts, generated from the same declarations "
    "that check the input (so `checkCase` and this page cannot disagree). A key whose default is "
    "*required* must be given; any other key may be left out. A key the program does not declare is "
    "an error (with a \"did you mean\" suggestion). Units: `-` dimensionless, `dx` multiples of the "
    "particle spacing.\n\n"
    "Value syntax: scalar `0.05`; integer `8`; bool `yes`/`no`/`on`/`off`/`true`/`false`; word `UMFPACK`; "
    "string `\"text\"` or a word; vector `(x z)` (a 3-component `(x y z)` drops y); scalarList `(a b c)`; "
    "vectorList `((x z) (x z))`; wordList `(a b)`; table `((t v) (t v))`; dict `{ key value; }`; "
    "dictList `( name { ... } name { ... } )` or `{ name { ... } }`.\n\n";

// ---- comparison ----

struct TextSection {
  std::string heading;  ///< "" for the text before the first "## "
  std::string text;
  int firstLine = 1;
};

std::vector<TextSection> splitSections(const std::string& text) {
  std::vector<TextSection> sections{{"", "", 1}};
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.starts_with("## ")) sections.push_back({line.substr(3), "", number});
    sections.back().text += line + "\n";
  }
  return sections;
}

/// Line number in `current` of the first line where the two section texts differ.
int firstDifferingLine(const TextSection& generated, const TextSection& current) {
  std::istringstream a(generated.text), b(current.text);
  std::string la, lb;
  int line = current.firstLine;
  while (std::getline(b, lb)) {
    if (!std::getline(a, la) || la != lb) return line;
    ++line;
  }
  return line;
}

}  // namespace

std::string anchorOf(const std::string& heading) {
  std::string out;
  for (char c : heading) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '_') out += static_cast<char>(std::tolower(u));
    if (c == ' ') out += '-';
  }
  return out;
}

std::vector<const DictSchema*> subSchemaTargets(const KeyDecl& key, const SchemaSet& set, bool* viaDoc) {
  if (viaDoc) *viaDoc = false;
  const std::string& ref = key.subSchema;
  std::vector<const DictSchema*> targets;
  if (ref.empty()) return targets;
  if (ref == functionObjectReference) {
    for (const auto& f : set.functionObjects) targets.push_back(f.schema);
    return targets;
  }
  if (const DictSchema* exact = findByName(set, ref)) return {exact};
  const std::string prefix = ref + "::";
  for (const DictSchema* s : allSchemas(set))
    if (s->name.starts_with(prefix) && s->name.find("::", prefix.size()) == std::string::npos)
      targets.push_back(s);
  if (!targets.empty()) return targets;
  const std::size_t cut = ref.rfind("::");
  if (cut == std::string::npos) return targets;
  for (const std::string& word : wordsOf(key.doc)) {
    const DictSchema* s = findByName(set, ref.substr(0, cut) + "::" + word);
    if (s && std::find(targets.begin(), targets.end(), s) == targets.end()) targets.push_back(s);
  }
  if (viaDoc) *viaDoc = !targets.empty();
  return targets;
}

std::vector<Section> orderedSections(const SchemaSet& set) {
  std::vector<Section> top;
  for (const DictSchema* s : set.dictionaries) top.push_back({s, ""});
  for (const auto& f : set.functionObjects) top.push_back({f.schema, f.type});
  std::erase_if(top, [](const Section& s) { return rankOf(s) == 5; });
  std::stable_sort(top.begin(), top.end(), [](const Section& a, const Section& b) {
    const auto keyOf = [](const Section& s) {
      return std::make_tuple(rankOf(s), s.schema->file, s.functionObjectType, s.schema->name);
    };
    return keyOf(a) < keyOf(b);
  });
  std::vector<Section> out = top;
  std::set<const DictSchema*> placed;
  for (const Section& s : top) placed.insert(s.schema);
  for (const Section& s : top) appendNested(*s.schema, set, out, placed);
  std::vector<const DictSchema*> orphans;
  for (const DictSchema* s : set.dictionaries)
    if (!placed.count(s)) orphans.push_back(s);
  std::sort(orphans.begin(), orphans.end(), [](auto* a, auto* b) { return a->name < b->name; });
  for (const DictSchema* s : orphans) out.push_back({s, ""});
  return out;
}

Consistency checkConsistency(const SchemaSet& set) {
  Consistency result;
  std::map<std::string, std::string> anchors;  // anchor -> schema name
  for (const DictSchema* s : allSchemas(set)) {
    const auto [it, fresh] = anchors.emplace(anchorOf(s->name), s->name);
    if (!fresh && it->second == s->name) result.errors.push_back("two schemas are named '" + s->name + "'");
    if (!fresh && it->second != s->name)
      result.errors.push_back("schemas '" + it->second + "' and '" + s->name + "' have the same anchor #" +
                              it->first);
    if (s->name == contentsHeading || s->name == functionObjectsHeading)
      result.errors.push_back("a schema is named '" + s->name + "', a heading of the reference itself");
    for (const KeyDecl& key : s->keys) {
      bool viaDoc = false;
      const auto targets = subSchemaTargets(key, set, &viaDoc);
      const std::string where = s->name + "/" + key.name;
      if (!key.subSchema.empty() && targets.empty())
        result.notes.push_back(where + ": nested schema '" + key.subSchema + "' is not declared");
      if (viaDoc)
        result.notes.push_back(where + ": no schema is named '" + key.subSchema + "' or '" + key.subSchema +
                               "::*'; linked the schemas its doc names");
    }
  }
  return result;
}

std::string renderReference(const SchemaSet& set) {
  const auto sections = orderedSections(set);
  std::string out = preamble + contentsText(sections);
  for (const Section& s : sections) out += sectionText(s, set);
  out.pop_back();  // one newline at the end of the file
  return out;
}

std::string firstDifference(const std::string& generated, const std::string& current,
                            const std::string& currentName) {
  if (generated == current) return "";
  const auto wanted = splitSections(generated);
  const auto present = splitSections(current);
  const auto findIn = [](const std::vector<TextSection>& list, const std::string& heading) {
    return std::find_if(list.begin(), list.end(), [&](const TextSection& s) { return s.heading == heading; });
  };
  const auto isDictionary = [](const TextSection& s) {
    return !s.heading.empty() && s.heading != contentsHeading;
  };
  for (const TextSection& w : wanted) {
    if (!isDictionary(w)) continue;
    const auto p = findIn(present, w.heading);
    if (p == present.end()) return "dictionary '" + w.heading + "' is missing from " + currentName;
    if (p->text != w.text)
      return "dictionary '" + w.heading + "' differs (" + currentName + ":" +
             std::to_string(firstDifferingLine(w, *p)) + ")";
  }
  for (const TextSection& p : present)
    if (isDictionary(p) && findIn(wanted, p.heading) == wanted.end())
      return "dictionary '" + p.heading + "' in " + currentName + ":" + std::to_string(p.firstLine) +
             " is no longer declared";
  return "the header, the contents or the order of the dictionaries differ";
}

}  // namespace mlpgr::dictref
