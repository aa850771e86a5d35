// Parser tests: every syntax element, positions, substitution, includes, round trip. Expected
// values are written out by hand from the input text (the independent reference).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "DictionaryTestSupport.hpp"
#include "core/Error.hpp"
#include "io/dictionary/Dictionary.hpp"

namespace mlpgr::io {
namespace {

using test::corpusDir;

const Entry& entry(const Dictionary& d, const std::string& key) {
  const Entry* e = d.findEntry(key);
  if (e == nullptr) throw std::runtime_error("no entry " + key);
  return *e;
}

std::string valueOf(const Dictionary& d, const std::string& key) { return entry(d, key).valueString(); }

TEST(DictionaryParser, HeaderIsKeptApartFromEntries) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "controlDict");
  ASSERT_NE(d.header(), nullptr);
  EXPECT_EQ(valueOf(*d.header(), "object"), "controlDict");
  EXPECT_FALSE(d.found("FoamFile"));
  EXPECT_EQ(d.name(), "controlDict");
  EXPECT_EQ(d.keys().front(), "application");
  EXPECT_EQ(d.keys().size(), 11u);
}

TEST(DictionaryParser, ScalarsWordsStringsAndPositions) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "controlDict");
  const Entry& dt = entry(d, "deltaT");
  ASSERT_EQ(dt.tokens.size(), 1u);
  EXPECT_TRUE(dt.tokens[0].isNumber());
  EXPECT_EQ(dt.tokens[0].asNumber(), 1e-4);  // exact: both sides are the correctly rounded 1e-4
  EXPECT_EQ(dt.tokens[0].text(), "1e-4");
  EXPECT_EQ(dt.position.line, 16);
  EXPECT_EQ(dt.tokens[0].position().line, 16);
  EXPECT_EQ(entry(d, "writeControl").tokens[0].text(), "adjustableRunTime");
  EXPECT_TRUE(entry(d, "adjustTimeStep").tokens[0].isWord());
  const Entry& title = entry(d, "title");
  ASSERT_TRUE(title.tokens[0].isString());
  EXPECT_EQ(title.tokens[0].text(), "Dam break \"small\" tank");
  const std::string file = (corpusDir() / "good" / "controlDict").string();
  EXPECT_EQ(entry(d, "gravity").position.str(), file + ":21");
}

TEST(DictionaryParser, NumbersWithExponentsAndNonNumbers) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "numbers.dict");
  EXPECT_EQ(entry(d, "integer").tokens[0].asNumber(), 42.0);
  EXPECT_EQ(entry(d, "negative").tokens[0].asNumber(), -17.0);
  EXPECT_EQ(entry(d, "exponent").tokens[0].asNumber(), 1e-5);
  EXPECT_EQ(entry(d, "bigExponent").tokens[0].asNumber(), -2500.0);
  EXPECT_EQ(entry(d, "leadingDot").tokens[0].asNumber(), 0.5);
  EXPECT_EQ(entry(d, "trailingDot").tokens[0].asNumber(), 7.0);
  EXPECT_EQ(entry(d, "plus").tokens[0].asNumber(), 3.0);
  for (const Value& v : entry(d, "notNumbers").tokens[0].items()) EXPECT_TRUE(v.isWord()) << v.text();
  for (const Value& v : entry(d, "booleans").tokens[0].items()) EXPECT_TRUE(v.isWord()) << v.text();
}

TEST(DictionaryParser, ListsVectorsAndDictionariesInLists) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "lists.dict");
  EXPECT_EQ(valueOf(d, "numbers"), "(1 -2.5E+3 .5 1e-5 +4 7.)");
  EXPECT_EQ(valueOf(d, "words"), "(uniform a.b timeStep div(phi,U) x<y> m/s)");
  const auto& words = entry(d, "words").tokens[0].items();
  ASSERT_EQ(words.size(), 6u);
  EXPECT_EQ(words[3].text(), "div(phi,U)");
  EXPECT_EQ(valueOf(d, "nested"), "((1 (2 (3))) ())");
  EXPECT_TRUE(entry(d, "empty").tokens[0].items().empty());
  EXPECT_EQ(valueOf(d, "mixed"), "(1 word \"quoted string\" (0 1))");
  EXPECT_EQ(valueOf(d, "multi"), "uniform (0 0 0)");
  EXPECT_EQ(entry(d, "multi").tokens.size(), 2u);

  const auto& regions = entry(d, "regions").tokens[0].items();
  ASSERT_EQ(regions.size(), 5u);  // box {..} circle {..} {..}
  EXPECT_TRUE(regions[0].isWord());
  ASSERT_TRUE(regions[1].isDict());
  EXPECT_EQ(regions[1].asDict().name(), "box");
  EXPECT_EQ(valueOf(regions[1].asDict(), "max"), "(1 0.5)");
  EXPECT_EQ(regions[1].position().line, 11);
  EXPECT_EQ(valueOf(regions[3].asDict(), "radius"), "0.25");
  EXPECT_EQ(regions[4].asDict().name(), "");
}

TEST(DictionaryParser, CommentsStringsEscapesAndDuplicates) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "comments.dict");
  EXPECT_EQ(valueOf(d, "a"), "1");
  EXPECT_EQ(valueOf(d, "b"), "2");
  EXPECT_EQ(entry(d, "b").position.line, 5);
  EXPECT_EQ(entry(d, "c").tokens[0].text(), "string with // not a comment");
  EXPECT_EQ(entry(d, "d").tokens[0].text(), "escapes: \" \\ \n \t end");
  EXPECT_EQ(entry(d, "e").tokens[0].text(), "multi\nline");
  EXPECT_EQ(entry(d, "f").tokens[0].text(), "word");
  EXPECT_EQ(entry(d, "f").position.line, 10);
  // Later duplicate replaces the earlier one, keeping a single entry.
  EXPECT_EQ(valueOf(d, "duplicate"), "2");
  EXPECT_EQ(entry(d, "duplicate").position.line, 13);
  const std::vector<std::string> keys = d.keys();
  EXPECT_EQ(std::count(keys.begin(), keys.end(), "duplicate"), 1);
  ASSERT_NE(d.findDict("g"), nullptr);
  EXPECT_EQ(valueOf(*d.findDict("g"), "h"), "1");
}

TEST(DictionaryParser, VariableSubstitution) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "substitution.dict");
  const Dictionary& water = *d.findDict("water");
  EXPECT_EQ(valueOf(water, "density"), "1000");
  EXPECT_EQ(entry(water, "density").tokens[0].asNumber(), 1000.0);
  EXPECT_EQ(valueOf(water, "gravity"), "(0 -9.81)");
  const Dictionary& inner = *water.findDict("inner");
  EXPECT_EQ(valueOf(inner, "fromParent"), "1000");
  EXPECT_EQ(valueOf(inner, "fromRoot"), "1000");
  EXPECT_EQ(valueOf(d, "copied"), "1e-6");
  EXPECT_EQ(valueOf(d, "spliced"), "(1 1000 2)");
  const Dictionary& derived = *d.findDict("derived");
  EXPECT_EQ(derived.keys(), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(valueOf(derived, "a"), "1");
  EXPECT_EQ(valueOf(derived, "b"), "three");
  EXPECT_EQ(valueOf(derived, "c"), "three");  // $b sees the replaced value of this scope
  ASSERT_NE(d.findDict("whole"), nullptr);
  EXPECT_EQ(d.findDict("whole")->name(), "whole");
  EXPECT_EQ(valueOf(*d.findDict("whole"), "b"), "two");
  EXPECT_EQ(valueOf(d, "braced"), "1000");
}

TEST(DictionaryParser, SubstitutedEntriesCountAsUsed) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "substitution.dict");
  std::vector<std::pair<std::string, const Entry*>> unused;
  d.collectUnused(unused, "");
  std::vector<std::string> paths;
  for (const auto& [path, e] : unused) paths.push_back(path);
  // rho, g, base, water/density, water/inner/viscosity were read by a $variable.
  EXPECT_EQ(paths, (std::vector<std::string>{"water", "copied", "spliced", "derived", "whole", "braced"}));
}

TEST(DictionaryParser, SubstitutedCopiesAreIndependent) {
  Dictionary d = Dictionary::fromString("a { x 1; } b $a;");
  d.findEntry("b")->tokens[0].asDict().setValue("x", "2");
  EXPECT_EQ(valueOf(*d.findDict("a"), "x"), "1");
  EXPECT_EQ(valueOf(*d.findDict("b"), "x"), "2");
}

TEST(DictionaryParser, IncludesRelativeToIncludingFile) {
  const Dictionary d = Dictionary::fromFile(corpusDir() / "good" / "include.dict");
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"before", "sharedValue", "fromMore", "nested", "after"}));
  EXPECT_EQ(d.header(), nullptr);  // the included file's FoamFile header is dropped
  EXPECT_EQ(valueOf(d, "fromMore"), "\"more\"");
  EXPECT_EQ(valueOf(*d.findDict("nested"), "innerKey"), "(1 2)");
  EXPECT_EQ(valueOf(*d.findDict("nested"), "local"), "42");
  EXPECT_EQ(valueOf(d, "after"), "42");
  const SourcePosition& shared = entry(d, "sharedValue").position;
  EXPECT_EQ(shared.file, (corpusDir() / "good" / "include" / "common.inc").string());
  EXPECT_EQ(shared.line, 6);
  EXPECT_EQ(entry(d, "fromMore").position.file, (corpusDir() / "good" / "include" / "more.inc").string());
}

TEST(DictionaryParser, IncludeFromStringUsesFileNameFolder) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "dictionaryIncludeTest";
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "part.inc") << "x 5;\n";
  const Dictionary d = Dictionary::fromString("#include \"sub/part.inc\"\ny $x;\n", (dir / "main").string());
  EXPECT_EQ(valueOf(d, "y"), "5");
  std::filesystem::remove_all(dir);
}

TEST(DictionaryParser, ErrorsCarryPosition) {
  try {
    Dictionary::fromString("a 1;\nb $nope;\n", "case/system/x");
    FAIL() << "expected DictionaryParseError";
  } catch (const DictionaryParseError& e) {
    EXPECT_STREQ(e.what(), "case/system/x:2: undefined variable '$nope'");
    EXPECT_EQ(e.position().file, "case/system/x");
    EXPECT_EQ(e.position().line, 2);
  }
}

TEST(DictionaryParser, MissingFileIsIoError) {
  EXPECT_THROW(Dictionary::fromFile(corpusDir() / "does-not-exist"), IoError);
}

TEST(DictionaryParser, SetValueRemoveAndFind) {
  Dictionary d("test");
  d.setValue("a", "(0 1.5)");
  d.setValue("b", "{ c 1; }");
  d.setValue("a", "3");
  EXPECT_EQ(d.keys(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(valueOf(d, "a"), "3");
  ASSERT_NE(d.findDict("b"), nullptr);
  EXPECT_EQ(d.findDict("a"), nullptr);
  EXPECT_TRUE(d.remove("a"));
  EXPECT_FALSE(d.remove("a"));
  EXPECT_FALSE(d.found("a"));
  EXPECT_THROW(d.setValue("x", "(1 2"), DictionaryParseError);
}

TEST(DictionaryParser, UnusedEntriesAreReportedWithPaths) {
  const Dictionary d = Dictionary::fromString(
      "FoamFile { object x; }\na 1;\nb { c 2; d 3; }\nlist ( first { e 4; } { f 5; } );\n");
  d.findEntry("b")->used = true;
  d.findDict("b")->findEntry("c")->used = true;
  d.findEntry("list")->used = true;
  std::vector<std::pair<std::string, const Entry*>> unused;
  d.collectUnused(unused, "");
  std::vector<std::string> paths;
  for (const auto& [path, e] : unused) paths.push_back(path);
  EXPECT_EQ(paths, (std::vector<std::string>{"a", "b/d", "list/first/e", "list/1/f"}));
  EXPECT_EQ(d.unusedEntries().size(), 4u);
  d.markAllUsed();
  EXPECT_TRUE(d.unusedEntries().empty());
}

TEST(DictionaryParser, ToStringWritesParsableText) {
  const Dictionary d = Dictionary::fromString("a 1;\n\"key with space\" \"v\\\"q\";\nb { c (1 2); }\n");
  EXPECT_EQ(d.toString(),
            "a               1;\n"
            "\"key with space\" \"v\\\"q\";\n"
            "b\n{\n    c               (1 2);\n}\n");
  EXPECT_EQ(entry(d, "b").tokens[0].toString(), "{ c (1 2); }");
}

// Round trip over the good corpus: toString -> parse gives the same keys, kinds, texts and
// numbers, and writing again gives the same text.
TEST(DictionaryParser, RoundTripOfGoodCorpus) {
  for (const auto& path : test::filesIn(corpusDir() / "good")) {
    SCOPED_TRACE(path.string());
    const Dictionary original = Dictionary::fromFile(path);
    const std::string text = original.toString();
    const Dictionary again = Dictionary::fromString(text, "roundTrip");
    std::string why;
    EXPECT_TRUE(test::sameDictionary(original, again, why)) << why;
    EXPECT_EQ(again.toString(), text);
  }
}

TEST(DictionaryParser, DepthLimit) {
  const std::string ok = std::string(64, '(') + std::string(64, ')');
  EXPECT_NO_THROW(Dictionary::fromString("a " + ok + ";"));
  const std::string deep = std::string(65, '(') + std::string(65, ')');
  EXPECT_THROW(Dictionary::fromString("a " + deep + ";"), DictionaryParseError);
  std::string braces;
  for (int i = 0; i < 100000; ++i) braces += "a {";  // would overflow the stack without the limit
  EXPECT_THROW(Dictionary::fromString(braces), DictionaryParseError);
}

}  // namespace
}  // namespace mlpgr::io
