// Edit distance, nearest-key suggestions, diagnostics, the schema registry and the markdown reference.
#include <gtest/gtest.h>

#include <limits>

#include "core/Error.hpp"
#include "io/dictionary/EditDistance.hpp"
#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::io {
namespace {

// Reference distances counted by hand.
TEST(EditDistance, KnownDistances) {
  EXPECT_EQ(damerauLevenshtein("", "abc", false), 3);
  EXPECT_EQ(damerauLevenshtein("kitten", "sitting", false), 3);
  EXPECT_EQ(damerauLevenshtein("abcd", "acbd", false), 1);  // one transposition
  EXPECT_EQ(damerauLevenshtein("writeIntervl", "writeInterval", false), 1);
  EXPECT_EQ(damerauLevenshtein("timestep", "timeStep", false), 1);
  EXPECT_EQ(damerauLevenshtein("timestep", "timeStep", true), 0);
  EXPECT_EQ(damerauLevenshtein("ca", "abc", false), 3);  // optimal string alignment (true DL gives 2)
}

TEST(NearestKey, Suggestions) {
  const std::vector<std::string> keys = {"deltaT", "endTime", "writeInterval", "writeControl", "maxCo"};
  EXPECT_EQ(nearestKey("wirteInterval", keys), "writeInterval");
  EXPECT_EQ(nearestKey("WRITECONTROL", keys), "writeControl");
  EXPECT_EQ(nearestKey("dt", keys), "");
  EXPECT_EQ(nearestKey("maxC0", keys), "maxCo");
  EXPECT_EQ(nearestKey("x", {"y"}), "");  // nothing in common
  // Limit max(2, len/3): a 9-letter key accepts 3 edits, not 4.
  EXPECT_EQ(nearestKey("abcdefghi", {"abcdefxyz"}), "abcdefxyz");
  EXPECT_EQ(nearestKey("abcdefghi", {"abcdewxyz"}), "");
  // Ties go to the smaller case-sensitive distance.
  EXPECT_EQ(nearestKey("runtime", {"RUNTIME", "runTime"}), "runTime");
}

TEST(Diagnostics, CollectsAndThrows) {
  Diagnostics diag;
  EXPECT_NO_THROW(diag.throwIfErrors());
  diag.warning({"f", 2}, "odd");
  EXPECT_FALSE(diag.hasErrors());
  diag.error({"f", 3}, "bad");
  diag.error({}, "no position");
  EXPECT_EQ(diag.warnings().front().text, "f:2: odd");
  EXPECT_EQ(diag.format(), "f:3: bad\nno position\n");
  try {
    diag.throwIfErrors();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f:3: bad\nno position\n");
  }
}

// A whole-file problem (line 0) is "file: message"; a message that already names its file keeps that
// name once (the particle-file reader's errors start with the path).
TEST(Diagnostics, WholeFileMessagesNameTheFileOnce) {
  Diagnostics diag;
  diag.error({"0/particles.vtp", 0}, "the case has no fluid particles");
  diag.error({"0/particles.vtp", 0}, "0/particles.vtp: particle field 'p' is missing");
  diag.error({"0/particles.vtp", 4}, "0/particles.vtpx is not the same file");
  EXPECT_EQ(diag.format(),
            "0/particles.vtp: the case has no fluid particles\n"
            "0/particles.vtp: particle field 'p' is missing\n"
            "0/particles.vtp:4: 0/particles.vtpx is not the same file\n");
}

TEST(SchemaRegistry, AddAndFind) {
  static const DictSchema a{"registryTestA", "", "", {}};
  SchemaRegistry& registry = SchemaRegistry::instance();
  const std::size_t before = registry.all().size();
  registry.add(&a);
  registry.add(&a);
  EXPECT_EQ(registry.all().size(), before + 1);
  EXPECT_EQ(registry.find("registryTestA"), &a);
  EXPECT_EQ(registry.find("registryTestMissing"), nullptr);
  EXPECT_EQ(&SchemaRegistry::instance(), &registry);
}

TEST(DictionaryReference, MarkdownTable) {
  const DictSchema s{"controlDict",
                     "system/controlDict",
                     "Run control.",
                     {scalarKey("deltaT", std::nullopt, "s", "Time step", 0.0,
                                std::numeric_limits<double>::infinity(), true),
                      wordKey("writeControl", "timeStep", {"timeStep", "runTime"}, "When to write"),
                      integerKey("n", "2", "Count a|b", 1, 10),
                      typedKey("solver", KeyType::Dict, std::nullopt, "", "Solver", "solverDict")}};
  EXPECT_EQ(dictionaryReferenceMarkdown({&s}),
            "## controlDict\n\n"
            "File: `system/controlDict`\n\n"
            "Run control.\n\n"
            "| key | type | default | range/choices | unit | description |\n"
            "|---|---|---|---|---|---|\n"
            "| `deltaT` | scalar | *required* | > 0 | s | Time step |\n"
            "| `writeControl` | word | `timeStep` | timeStep, runTime |  | When to write |\n"
            "| `n` | integer | `2` | in [1, 10] |  | Count a\\|b |\n"
            "| `solver` | dict | *required* |  |  | Solver (see `solverDict`) |\n\n");
}

TEST(KeyTypes, Names) {
  EXPECT_EQ(keyTypeName(KeyType::Scalar), "scalar");
  EXPECT_EQ(keyTypeName(KeyType::VectorList), "vectorList");
  EXPECT_EQ(keyTypeName(KeyType::Table), "table");
  EXPECT_TRUE(scalarKey("a", std::nullopt, "m", "").required());
  EXPECT_FALSE(boolKey("b", "on", "").required());
}

}  // namespace
}  // namespace mlpgr::io
