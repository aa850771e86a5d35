// DictReader tests: typed lookups, defaults, validation messages (exact text), unknown keys,
// effective settings. The expected messages are written out by hand from the message format.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "core/Error.hpp"
#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::io {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

const DictSchema& controlSchema() {
  static const DictSchema schema{
      "controlDict",
      "system/controlDict",
      "Run control: time span, time step and output.",
      {scalarKey("deltaT", std::nullopt, "s", "Time step", 0.0, inf, true),
       scalarKey("endTime", std::nullopt, "s", "End time", 0.0),
       wordKey("writeControl", "timeStep", {"timeStep", "runTime", "adjustableRunTime"}, "When to write"),
       scalarKey("writeInterval", "1", "-", "Steps or seconds between writes", 0.0, inf, true),
       boolKey("adjustTimeStep", "no", "Adapt deltaT to maxCo"),
       integerKey("purgeWrite", "0", "Keep only the last N time folders", 0, 1000),
       vectorKey("gravity", "(0 -9.81)", "m/s^2", "Gravity"),
       stringKey("title", "\"untitled\"", "Case title"),
       typedKey("probes", KeyType::VectorList, "()", "m", "Probe locations"),
       typedKey("levels", KeyType::ScalarList, "(0)", "m", "Gauge levels"),
       typedKey("fields", KeyType::WordList, "(p U)", "", "Fields to write"),
       typedKey("motion", KeyType::Table, "((0 0))", "", "Paddle motion (t x)"),
       typedKey("solver", KeyType::Dict, "{}", "", "Solver settings", "solverDict"),
       typedKey("bodies", KeyType::DictList, "()", "", "Bodies", "bodyDict")}};
  for (KeyDecl& d : const_cast<DictSchema&>(schema).keys) {
    if (d.name == "levels") d.min = 0.0;
  }
  return schema;
}

struct ReadAll {
  Diagnostics diagnostics;
  double deltaT = 0, endTime = 0, writeInterval = 0;
  std::string writeControl, title;
  bool adjust = false;
  long long purge = 0;
  Vec2 gravity = Vec2::Zero();
  std::vector<EffectiveSetting> settings;

  explicit ReadAll(const std::string& text) {
    const Dictionary d = Dictionary::fromString(text, "system/controlDict");
    DictReader r(d, controlSchema(), diagnostics);
    deltaT = r.scalar("deltaT");
    endTime = r.scalar("endTime");
    writeControl = r.word("writeControl");
    writeInterval = r.scalar("writeInterval");
    adjust = r.flag("adjustTimeStep");
    purge = r.integer("purgeWrite");
    gravity = r.vector("gravity");
    title = r.string("title");
    r.finish();
    settings = r.settings();
  }
  std::vector<std::string> errors() const {
    std::vector<std::string> out;
    for (const auto& m : diagnostics.errors()) out.push_back(m.text);
    return out;
  }
};

TEST(DictReader, ReadsValuesAndRecordsSettings) {
  ReadAll r(
      "deltaT 0.001;\nendTime 2;\nwriteControl runTime;\nadjustTimeStep on;\ngravity (0 0 -9.81);\n"
      "title \"dam break\";\npurgeWrite 3;\n");
  EXPECT_TRUE(r.errors().empty()) << r.diagnostics.format();
  EXPECT_EQ(r.deltaT, 0.001);
  EXPECT_EQ(r.endTime, 2.0);
  EXPECT_EQ(r.writeControl, "runTime");
  EXPECT_EQ(r.writeInterval, 1.0);  // default
  EXPECT_TRUE(r.adjust);
  EXPECT_EQ(r.purge, 3);
  EXPECT_EQ(r.gravity, Vec2(0, -9.81));  // (x y z) keeps x and z
  EXPECT_EQ(r.title, "dam break");
  ASSERT_EQ(r.settings.size(), 8u);
  EXPECT_EQ(r.settings[0].key, "deltaT");
  EXPECT_EQ(r.settings[0].value, "0.001");
  EXPECT_FALSE(r.settings[0].isDefault);
  EXPECT_EQ(r.settings[0].unit, "s");
  EXPECT_EQ(r.settings[3].key, "writeInterval");
  EXPECT_EQ(r.settings[3].value, "1");
  EXPECT_TRUE(r.settings[3].isDefault);
}

// The message corpus: input text -> every error in the order found.
struct MessageCase {
  std::string text;
  std::vector<std::string> errors;
};

TEST(DictReader, ErrorMessagesAreExact) {
  const std::string ok = "deltaT 0.1;\nendTime 1;\n";
  const std::vector<MessageCase> cases = {
      {"endTime 1;\n\n\n\n\n\n\n\n\n\n\ndeltaT -0.01;\n",
       {"system/controlDict:12: key 'deltaT': expected a scalar > 0 [s], got '-0.01'"}},
      {ok + "\n\n\n\nwriteControl timestep;\n",
       {"system/controlDict:7: key 'writeControl': 'timestep' is not a valid choice; expected one of "
        "timeStep, "
        "runTime, adjustableRunTime; did you mean 'timeStep'?"}},
      {ok + "\n\n\n\n\n\nwriteIntervl 0.1;\n",
       {"system/controlDict:9: unknown key 'writeIntervl' in controlDict; did you mean 'writeInterval'?"}},
      {"deltaT 0.1;\n\nendTime abc;\n",
       {"system/controlDict:3: key 'endTime': expected a scalar, got 'abc'"}},
      {"endTime 1;\n",
       {"system/controlDict:1: missing required key 'deltaT' in controlDict (scalar [s]: Time step)"}},
      {ok + "writeControl banana;\n",
       {"system/controlDict:3: key 'writeControl': 'banana' is not a valid choice; expected one of timeStep, "
        "runTime, adjustableRunTime"}},
      {ok + "writeControl (timeStep);\n",
       {"system/controlDict:3: key 'writeControl': expected a word, got '(timeStep)'"}},
      {ok + "adjustTimeStep maybe;\n",
       {"system/controlDict:3: key 'adjustTimeStep': expected a bool (on/off, yes/no, true/false), got "
        "'maybe'"}},
      {ok + "purgeWrite 2.5;\n", {"system/controlDict:3: key 'purgeWrite': expected an integer, got '2.5'"}},
      {ok + "purgeWrite 2000;\n",
       {"system/controlDict:3: key 'purgeWrite': expected an integer in [0, 1000], got '2000'"}},
      {ok + "gravity (0 -9.81 0 1);\n",
       {"system/controlDict:3: key 'gravity': expected a vector (x z) or (x y z), got '(0 -9.81 0 1)'"}},
      {ok + "gravity 9.81;\n",
       {"system/controlDict:3: key 'gravity': expected a vector (x z) or (x y z), got '9.81'"}},
      {ok + "title (a b);\n", {"system/controlDict:3: key 'title': expected a string, got '(a b)'"}},
      {ok + "writeInterval 0;\n",
       {"system/controlDict:3: key 'writeInterval': expected a scalar > 0 [-], got '0'"}},
      {ok + "deltaT 1 2;\n", {"system/controlDict:3: key 'deltaT': expected a scalar, got '1 2'"}},
      {ok + "zzz 1;\n", {"system/controlDict:3: unknown key 'zzz' in controlDict"}},
      // All problems at once, in reading order; unknown keys last (finish()).
      {"dletaT 1;\nendTime -1;\nwriteControl runtime;\n",
       {"system/controlDict:1: missing required key 'deltaT' in controlDict (scalar [s]: Time step)",
        "system/controlDict:2: key 'endTime': expected a scalar >= 0 [s], got '-1'",
        "system/controlDict:3: key 'writeControl': 'runtime' is not a valid choice; expected one of "
        "timeStep, "
        "runTime, adjustableRunTime; did you mean 'runTime'?",
        "system/controlDict:1: unknown key 'dletaT' in controlDict; did you mean 'deltaT'?"}},
  };
  for (const MessageCase& c : cases) {
    SCOPED_TRACE(c.text);
    ReadAll r(c.text);
    EXPECT_EQ(r.errors(), c.errors);
  }
}

TEST(DictReader, BadValueFallsBackToDefaultOrZero) {
  ReadAll r("deltaT -1;\nendTime 3;\nwriteControl nonsense;\nwriteInterval -5;\ngravity bad;\n");
  EXPECT_EQ(r.deltaT, 0.0);  // required: zero value
  EXPECT_EQ(r.writeControl, "timeStep");
  EXPECT_EQ(r.writeInterval, 1.0);
  EXPECT_EQ(r.gravity, Vec2(0, -9.81));
  EXPECT_EQ(r.errors().size(), 4u);
  EXPECT_THROW(r.diagnostics.throwIfErrors(), InputError);
}

TEST(DictReader, ListsTablesAndDictionaries) {
  const Dictionary d = Dictionary::fromString(
      "probes ((0 0) (1 2 3));\nlevels (0 0.5 1);\nfields (p \"U\" alpha);\nmotion ((0 0) (0.1 0.02) (0.2 "
      "0.035));\n"
      "solver { tolerance 1e-8; }\nbodies ( plate { E 1e9; } { E 2e9; } );\n",
      "system/x");
  Diagnostics diag;
  DictReader r(d, controlSchema(), diag);
  const auto probes = r.vectorList("probes");
  ASSERT_EQ(probes.size(), 2u);
  EXPECT_EQ(probes[1], Vec2(1, 3));
  EXPECT_EQ(r.scalarList("levels"), (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(r.wordList("fields"), (std::vector<std::string>{"p", "U", "alpha"}));
  const auto table = r.table("motion");
  ASSERT_EQ(table.size(), 3u);
  EXPECT_EQ(table[2], (std::vector<double>{0.2, 0.035}));
  const Dictionary* solver = r.dict("solver");
  ASSERT_NE(solver, nullptr);
  EXPECT_TRUE(solver->found("tolerance"));
  const auto bodies = r.dictList("bodies");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].first, "plate");
  EXPECT_EQ(bodies[1].first, "1");
  EXPECT_TRUE(bodies[1].second->found("E"));
  EXPECT_FALSE(diag.hasErrors()) << diag.format();
}

TEST(DictReader, DictListFromDictionaryOfDictionariesAndAbsent) {
  const Dictionary d = Dictionary::fromString("bodies { a { x 1; } b { x 2; } }\n", "f");
  Diagnostics diag;
  DictReader r(d, controlSchema(), diag);
  const auto bodies = r.dictList("bodies");
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies[0].first, "a");
  EXPECT_EQ(bodies[1].first, "b");
  EXPECT_EQ(r.dict("solver"), nullptr);  // optional and absent
  EXPECT_TRUE(r.vectorList("probes").empty());
  EXPECT_EQ(r.scalarList("levels"), (std::vector<double>{0}));
  EXPECT_FALSE(diag.hasErrors()) << diag.format();
}

TEST(DictReader, ListAndTableMessages) {
  const Dictionary d = Dictionary::fromString(
      "levels (0 -1);\nmotion ((0 0) (1));\nprobes (1 2);\nsolver 3;\nbodies (1 2);\nfields (a (b));\n", "f");
  Diagnostics diag;
  DictReader r(d, controlSchema(), diag);
  EXPECT_EQ(r.scalarList("levels"), (std::vector<double>{0}));  // default
  r.table("motion");
  r.vectorList("probes");
  EXPECT_EQ(r.dict("solver"), nullptr);
  EXPECT_TRUE(r.dictList("bodies").empty());
  r.wordList("fields");
  std::vector<std::string> errors;
  for (const auto& m : diag.errors()) errors.push_back(m.text);
  EXPECT_EQ(errors,
            (std::vector<std::string>{
                "f:1: key 'levels': expected a list of scalars >= 0 [m], got '(0 -1)'",
                "f:2: key 'motion': expected every row of the table to have 2 numbers like the first, but "
                "row 2 has 1",
                "f:3: key 'probes': expected a list of vectors ((x z) ...), got '(1 2)'",
                "f:4: key 'solver': expected a dictionary { ... }, got '3'",
                "f:5: key 'bodies': expected a list of dictionaries (name { ... } ...), got '(1 2)'",
                "f:6: key 'fields': expected a list of words (a b ...), got '(a (b))'"}));
}

TEST(DictReader, ProgrammingErrorsAreLogicErrors) {
  const Dictionary d = Dictionary::fromString("deltaT 1;", "f");
  Diagnostics diag;
  DictReader r(d, controlSchema(), diag);
  EXPECT_THROW(r.scalar("notDeclared"), std::logic_error);
  EXPECT_THROW(r.word("deltaT"), std::logic_error);
}

TEST(DictReader, FinishMarksUnknownEntriesUsedAndErrorHelper) {
  const Dictionary d = Dictionary::fromString("deltaT 1;\nendTime 2;\nextra { a 1; }\n", "f");
  Diagnostics diag;
  DictReader r(d, controlSchema(), diag);
  r.scalar("deltaT");
  EXPECT_EQ(d.unusedEntries().size(), 2u);  // endTime, extra
  r.scalar("endTime");
  r.finish();
  EXPECT_TRUE(d.unusedEntries().empty());
  EXPECT_EQ(r.positionOf("endTime").line, 2);
  EXPECT_EQ(r.positionOf("writeControl").line, 1);  // absent: the dictionary's position
  r.error("endTime", "must exceed startTime");
  ASSERT_EQ(diag.errors().size(), 2u);
  EXPECT_EQ(diag.errors()[1].text, "f:2: key 'endTime': must exceed startTime");
  EXPECT_EQ(diag.format(),
            "f:3: unknown key 'extra' in controlDict\nf:2: key 'endTime': must exceed startTime\n");
}

TEST(DictReader, BooleansAndIntegers) {
  const std::vector<std::pair<std::string, bool>> words = {{"on", true},   {"off", false}, {"yes", true},
                                                           {"no", false},  {"true", true}, {"false", false},
                                                           {"True", true}, {"OFF", false}};
  for (const auto& [w, expected] : words) {
    const Dictionary d = Dictionary::fromString("adjustTimeStep " + w + ";", "f");
    Diagnostics diag;
    DictReader r(d, controlSchema(), diag);
    EXPECT_EQ(r.flag("adjustTimeStep"), expected) << w;
    EXPECT_FALSE(diag.hasErrors());
  }
  const Dictionary d = Dictionary::fromString("purgeWrite 1e2;", "f");
  Diagnostics diag;
  DictReader r(d, controlSchema(), diag);
  EXPECT_EQ(r.integer("purgeWrite"), 100);  // 1e2 is a whole number
}

}  // namespace
}  // namespace mlpgr::io
