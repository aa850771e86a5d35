// libFuzzer target for the dictionary parser and reader. Any input must either parse or throw
// DictionaryParseError / InputError / IoError; a parsed dictionary must write back with toString()
// to text that parses again and writes back identically. Anything else (crash, sanitizer report,
// other exception, round-trip mismatch) is a bug.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "core/Error.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/dictionary/KeySchema.hpp"

namespace {

using namespace mlpgr::io;

// Relative #include paths resolve into a folder that does not exist.
const std::string fileName = "/nonexistent-mlpgr-fuzz/input";

const DictSchema& fuzzSchema() {
  static const DictSchema schema{
      "fuzzDict",
      "",
      "",
      {scalarKey("a", "1", "m", "", 0.0, 10.0, true), integerKey("b", "2", "", 0, 100),
       boolKey("c", "on", ""), wordKey("d", "x", {"x", "yy", "zzz"}, ""), stringKey("e", "\"s\"", ""),
       vectorKey("f", "(0 0)", "m", ""), typedKey("g", KeyType::ScalarList, "()", "", ""),
       typedKey("h", KeyType::VectorList, "()", "", ""), typedKey("i", KeyType::WordList, "()", "", ""),
       typedKey("j", KeyType::Table, "()", "", ""), typedKey("k", KeyType::Dict, "{}", "", ""),
       typedKey("l", KeyType::DictList, "()", "", "")}};
  return schema;
}

void readWithSchema(const Dictionary& d) {
  Diagnostics diagnostics;
  DictReader r(d, fuzzSchema(), diagnostics);
  r.scalar("a");
  r.integer("b");
  r.flag("c");
  r.word("d");
  r.string("e");
  r.vector("f");
  r.scalarList("g");
  r.vectorList("h");
  r.wordList("i");
  r.table("j");
  r.dict("k");
  for (const auto& [name, sub] : r.dictList("l")) sub->toString();
  r.finish();
  diagnostics.format();
  d.unusedEntries();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::string written;
  try {
    const Dictionary d = Dictionary::fromString(text, fileName);
    written = d.toString();
    readWithSchema(d);
  } catch (const DictionaryParseError&) {
    return 0;
  } catch (const mlpgr::InputError&) {
    return 0;
  } catch (const mlpgr::IoError&) {
    return 0;
  }
  // Round trip: must not throw, must reproduce the same text.
  const Dictionary again = Dictionary::fromString(written, fileName);
  if (again.toString() != written) __builtin_trap();
  return 0;
}
