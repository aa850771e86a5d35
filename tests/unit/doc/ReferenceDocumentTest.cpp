// The dictionary reference generator on hand-made schemas: the order of the sections, the anchors,
// the links of nested schemas, and the naming of the first out-of-date dictionary.
#include <gtest/gtest.h>

#include <algorithm>

#include "ReferenceDocument.hpp"

namespace mlpgr::dictref {
namespace {

using io::DictSchema;
using io::KeyType;

struct Fixture {
  DictSchema props{"physicalProperties",
                   "constant/physicalProperties",
                   "",
                   {io::scalarKey("rho", "1000", "kg/m^3", "density")}};
  DictSchema control{
      "controlDict",
      "system/controlDict",
      "Run control.",
      {io::scalarKey("endTime", std::nullopt, "s", "end", 0.0),
       io::typedKey("functions", KeyType::Dict, "{}", "", "function objects", "functionObject")}};
  DictSchema schemes{
      "mlpgrSchemes",
      "system/mlpgrSchemes",
      "",
      {io::typedKey("freeSurface", KeyType::Dict, "{}", "", "surface", "mlpgrSchemes::freeSurface"),
       io::typedKey("fluid", KeyType::DictList, std::nullopt, "", "regions: box or polygon",
                    "mlpgrSchemes::fluid")}};
  DictSchema freeSurface{"mlpgrSchemes::freeSurface", "", "", {io::scalarKey("radius", "2", "dx", "r")}};
  DictSchema box{"mlpgrSchemes::box", "", "", {}};
  DictSchema polygon{"mlpgrSchemes::polygon", "", "", {}};
  DictSchema orphan{"aaa::orphan", "", "", {}};
  DictSchema gauges{"functionObject::gauges", "", "", {io::wordKey("type", std::nullopt, {}, "type")}};
  SchemaSet set;
  Fixture() {
    for (const DictSchema* s : {&orphan, &box, &props, &freeSurface, &schemes, &control, &polygon})
      set.add(s);
    set.addFunctionObject("gauges", &gauges);
  }
};

std::vector<std::string> names(const std::vector<Section>& sections) {
  std::vector<std::string> out;
  for (const Section& s : sections) out.push_back(s.schema->name);
  return out;
}

TEST(DictionaryReference, AnchorsAreGitHubHeadingIds) {
  EXPECT_EQ(anchorOf("seedParticlesDict::surface::cosineHump"), "seedparticlesdictsurfacecosinehump");
  EXPECT_EQ(anchorOf("Function objects"), "function-objects");
  EXPECT_EQ(anchorOf("a_b-c"), "a_b-c");
}

TEST(DictionaryReference, OrderIsControlDictSystemConstantFunctionObjectsThenNested) {
  Fixture f;
  // Nested schemas follow the order their parents reach them; unreferenced ones come last.
  const std::vector<std::string> expected{"controlDict",
                                          "mlpgrSchemes",
                                          "physicalProperties",
                                          "functionObject::gauges",
                                          "mlpgrSchemes::freeSurface",
                                          "mlpgrSchemes::box",
                                          "mlpgrSchemes::polygon",
                                          "aaa::orphan"};
  EXPECT_EQ(names(orderedSections(f.set)), expected);
}

TEST(DictionaryReference, NestedSchemasAreLinkedBothWays) {
  Fixture f;
  const std::string doc = renderReference(f.set);
  EXPECT_NE(doc.find("| `freeSurface` | dict | `{}` |  |  | surface. See "
                     "[mlpgrSchemes::freeSurface](#mlpgrschemesfreesurface). |"),
            std::string::npos)
      << doc;
  EXPECT_NE(doc.find("See [functionObject::gauges](#functionobjectgauges)."), std::string::npos) << doc;
  EXPECT_NE(
      doc.find("See [mlpgrSchemes::box](#mlpgrschemesbox), [mlpgrSchemes::polygon](#mlpgrschemespolygon)."),
      std::string::npos)
      << doc;
  EXPECT_NE(doc.find("Sub-dictionary: `freeSurface` in [mlpgrSchemes](#mlpgrschemes)"), std::string::npos)
      << doc;
  EXPECT_NE(doc.find("In `system/controlDict`: `functions { NAME { type gauges; ... } }`"),
            std::string::npos);
  EXPECT_NE(doc.find("- [controlDict](#controldict) (`system/controlDict`)"), std::string::npos) << doc;
  EXPECT_NE(doc.find("| `endTime` | scalar | *required* | >= 0 | s | end |"), std::string::npos) << doc;
}

TEST(DictionaryReference, ConsistencyNamesDocResolvedAndMissingReferences) {
  Fixture f;
  DictSchema broken{
      "broken", "system/broken", "", {io::typedKey("x", KeyType::Dict, "{}", "", "", "nowhere")}};
  f.set.add(&broken);
  const auto c = checkConsistency(f.set);
  EXPECT_TRUE(c.errors.empty());
  const std::vector<std::string> expected{
      "mlpgrSchemes/fluid: no schema is named 'mlpgrSchemes::fluid' or 'mlpgrSchemes::fluid::*'; linked the "
      "schemas its doc names",
      "broken/x: nested schema 'nowhere' is not declared"};
  EXPECT_EQ(c.notes, expected);
  DictSchema twin{"controlDict", "", "", {}};
  f.set.add(&twin);
  EXPECT_EQ(checkConsistency(f.set).errors, std::vector<std::string>{"two schemas are named 'controlDict'"});
}

TEST(DictionaryReference, FirstDifferenceNamesTheDictionary) {
  Fixture f;
  const std::string doc = renderReference(f.set);
  EXPECT_EQ(firstDifference(doc, doc, "ref.md"), "");
  std::string changed = doc;
  const std::size_t at = changed.find("| `radius` | scalar | `2`");
  ASSERT_NE(at, std::string::npos);
  changed.replace(at, 25, "| `radius` | scalar | `3`");
  const int line = 1 + static_cast<int>(std::count(doc.begin(), doc.begin() + static_cast<long>(at), '\n'));
  EXPECT_EQ(firstDifference(doc, changed, "ref.md"),
            "dictionary 'mlpgrSchemes::freeSurface' differs (ref.md:" + std::to_string(line) + ")");
  const std::size_t section = doc.find("## aaa::orphan");
  EXPECT_EQ(firstDifference(doc, doc.substr(0, section), "ref.md"),
            "dictionary 'aaa::orphan' is missing from ref.md");
  const long sectionLine = 1 + std::count(doc.begin(), doc.begin() + static_cast<long>(section), '\n');
  EXPECT_EQ(firstDifference(doc.substr(0, section), doc, "ref.md"),
            "dictionary 'aaa::orphan' in ref.md:" + std::to_string(sectionLine) + " is no longer declared");
}

}  // namespace
}  // namespace mlpgr::dictref
