#pragma once
// The Markdown dictionary reference (doc/dictionaries.md): one section per schema, ordered by case
// file (system/controlDict, system/..., constant/..., other files, function objects, nested
// schemas), a table of contents, anchors, and links from Dict/DictList keys to their nested schemas.
// Also the comparison that tells which dictionary of an existing reference is out of date.
#include <string>
#include <vector>

#include "SchemaSources.hpp"

namespace mlpgr::dictref {

/// One section of the reference: a schema, and its type word if it is a function object.
struct Section {
  const io::DictSchema* schema = nullptr;
  std::string functionObjectType;  ///< "" unless a function object
  bool isFunctionObject() const { return !functionObjectType.empty(); }
};

/// The `subSchema` a controlDict `functions` key names: it stands for every function object type.
inline constexpr const char* functionObjectReference = "functionObject";

/// Anchor of a Markdown heading as GitHub makes it: lower case, letters, digits, '-' and '_'
/// kept, spaces to '-', everything else dropped ("seedParticlesDict::box" -> "seedparticlesdictbox").
std::string anchorOf(const std::string& heading);

/// The sections in reference order.
std::vector<Section> orderedSections(const SchemaSet& set);

/// The schemas a Dict/DictList key's subSchema stands for: the schema of that name; else the
/// schemas named "<subSchema>::<word>" (a group of alternatives); else the schemas named
/// "<parent>::<word>" for words of the key's doc (e.g. "box, polygon or belowSurface"); else none.
/// `viaDoc` is set when the last rule was needed.
std::vector<const io::DictSchema*> subSchemaTargets(const io::KeyDecl& key, const SchemaSet& set,
                                                    bool* viaDoc = nullptr);

/// Problems worth fixing in the declarations: two schemas of one name or anchor (errors), and
/// subSchema references that name no schema or resolve only through the key's doc (notes).
struct Consistency {
  std::vector<std::string> errors;
  std::vector<std::string> notes;
};
Consistency checkConsistency(const SchemaSet& set);

/// The whole reference document.
std::string renderReference(const SchemaSet& set);

/// "" when `current` (text of `currentName`) equals `generated`; else one line naming the first
/// dictionary that differs, is missing or is no longer declared (with the line in `currentName`).
std::string firstDifference(const std::string& generated, const std::string& current,
                            const std::string& currentName);

}  // namespace mlpgr::dictref
