// mlpgrDictionaryReference: prints the Markdown reference of every dictionary and key the
// programs read (doc/dictionaries.md), writes it atomically (-o FILE) or checks that FILE is
// up to date (-check FILE: exit 1 naming the first dictionary that differs).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "ReferenceDocument.hpp"
#include "core/AtomicFile.hpp"

#ifndef MLPGR_REGENERATE_COMMAND
#define MLPGR_REGENERATE_COMMAND "cmake --build build --target dictionary-reference"
#endif

namespace {

using mlpgr::dictref::SchemaSet;

constexpr int exitOutOfDate = 1;
constexpr int exitUsage = 2;

struct Options {
  std::string output;  ///< -o FILE
  std::string check;   ///< -check FILE
  bool list = false;   ///< -list
  bool help = false;
};

void printUsage(std::ostream& out) {
  out << "Usage: mlpgrDictionaryReference [-o FILE | -check FILE | -list] [-help]\n"
         "Markdown reference of every dictionary and key of mlpgrFsi (doc/dictionaries.md).\n"
         "  (no option)   print the reference to stdout\n"
         "  -o FILE       write it to FILE (atomically)\n"
         "  -check FILE   exit 1 if FILE differs from the reference, naming the first dictionary\n"
         "  -list         list the schemas in reference order, and whether io::SchemaRegistry has them\n";
}

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-help" || arg == "--help") {
      options.help = true;
    } else if (arg == "-list") {
      options.list = true;
    } else if ((arg == "-o" || arg == "-check") && i + 1 < argc) {
      (arg == "-o" ? options.output : options.check) = argv[++i];
    } else {
      std::cerr << "mlpgrDictionaryReference: unknown or incomplete option '" << arg << "'\n";
      return false;
    }
  }
  if (!options.output.empty() && !options.check.empty()) {
    std::cerr << "mlpgrDictionaryReference: give -o or -check, not both\n";
    return false;
  }
  return true;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Reports the errors (and the notes, if asked) of the declarations; false if there are errors.
bool reportConsistency(const SchemaSet& set, bool withNotes) {
  const auto consistency = mlpgr::dictref::checkConsistency(set);
  if (withNotes)
    for (const auto& note : consistency.notes)
      std::cerr << "mlpgrDictionaryReference: note: " << note << "\n";
  for (const auto& error : consistency.errors)
    std::cerr << "mlpgrDictionaryReference: error: " << error << "\n";
  return consistency.errors.empty();
}

/// One line per schema: name, file or function object type, and whether it is in io::SchemaRegistry
/// (checkCase looks up "did you mean" candidates of a file's top-level keys there).
void list(const SchemaSet& set) {
  const auto& registry = mlpgr::io::SchemaRegistry::instance().all();
  for (const auto& s : mlpgr::dictref::orderedSections(set)) {
    const bool registered = std::find(registry.begin(), registry.end(), s.schema) != registry.end();
    const std::string where = s.isFunctionObject() ? "type " + s.functionObjectType : s.schema->file;
    std::cout << s.schema->name << "  [" << where << "]  "
              << (registered ? "registered" : "not in io::SchemaRegistry") << "\n";
  }
}

int check(const std::string& file, const std::string& reference) {
  if (!std::filesystem::exists(file)) {
    std::cerr << "mlpgrDictionaryReference: " << file
              << " does not exist; create it with: " << MLPGR_REGENERATE_COMMAND << "\n";
    return exitOutOfDate;
  }
  const std::string difference = mlpgr::dictref::firstDifference(reference, readFile(file), file);
  if (difference.empty()) {
    std::cout << file << " is up to date\n";
    return 0;
  }
  std::cerr << "mlpgrDictionaryReference: " << file << " is out of date: " << difference
            << ".\nThe reference no longer matches the dictionary declarations; regenerate it with:\n    "
            << MLPGR_REGENERATE_COMMAND << "\nand commit it with the change.\n";
  return exitOutOfDate;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) {
    printUsage(std::cerr);
    return exitUsage;
  }
  if (options.help) {
    printUsage(std::cout);
    return 0;
  }
  try {
    const SchemaSet set = mlpgr::dictref::collectSchemas();
    if (!reportConsistency(set, options.check.empty())) return exitUsage;
    const std::string reference = mlpgr::dictref::renderReference(set);
    if (!options.check.empty()) return check(options.check, reference);
    if (options.list) {
      list(set);
      return 0;
    }
    if (options.output.empty()) {
      std::cout << reference;
      return 0;
    }
    mlpgr::writeFileAtomic(options.output, reference);
    std::cout << "wrote " << options.output << "\n";
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "mlpgrDictionaryReference: " << error.what() << "\n";
    return exitUsage;
  }
}
