// Corpus tests: every good file parses; every bad file fails with exactly the message in its
// `.expected` file; every input the fuzzer found parses or fails cleanly (no crash).
#include <gtest/gtest.h>

#include "DictionaryTestSupport.hpp"
#include "io/dictionary/Dictionary.hpp"

namespace mlpgr::io {
namespace {

using test::corpusDir;

/// The message with the absolute corpus folder removed, so `.expected` files hold "bad/x:3: ...".
std::string relativeMessage(std::string message) {
  const std::string prefix = corpusDir().lexically_normal().string() + "/";
  for (std::size_t at = message.find(prefix); at != std::string::npos; at = message.find(prefix)) {
    message.erase(at, prefix.size());
  }
  return message;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

TEST(DictionaryCorpus, GoodFilesParse) {
  const auto files = test::filesIn(corpusDir() / "good");
  ASSERT_GE(files.size(), 7u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    EXPECT_NO_THROW(Dictionary::fromFile(path));
  }
}

TEST(DictionaryCorpus, BadFilesFailWithExactMessage) {
  const auto files = test::filesIn(corpusDir() / "bad", ".expected");
  ASSERT_GE(files.size(), 20u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const auto expectedPath = std::filesystem::path(path.string() + ".expected");
    ASSERT_TRUE(std::filesystem::exists(expectedPath)) << "no .expected file";
    const std::string expected = trimmed(test::readText(expectedPath));
    try {
      Dictionary::fromFile(path.lexically_normal());
      ADD_FAILURE() << "parsed without error";
    } catch (const DictionaryParseError& e) {
      EXPECT_EQ(relativeMessage(e.what()), expected);
    }
  }
}

// Inputs found by tests/fuzz/dictionaryFuzz: each must parse or throw DictionaryParseError, and a
// successful parse must survive the toString round trip unchanged.
TEST(DictionaryCorpus, FuzzFindingsParseOrFailCleanly) {
  const auto files = test::filesIn(corpusDir() / "fuzz");
  ASSERT_GE(files.size(), 3u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    const std::string text = test::readText(path);
    try {
      const Dictionary d = Dictionary::fromString(text, "/nonexistent-fuzz-dir/input");
      const std::string written = d.toString();
      const Dictionary again = Dictionary::fromString(written, "/nonexistent-fuzz-dir/input");
      EXPECT_EQ(again.toString(), written);
    } catch (const DictionaryParseError&) {
      SUCCEED();
    }
  }
}

}  // namespace
}  // namespace mlpgr::io
