#include "solvers/CaseSetup.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "io/case/TimeDirectory.hpp"

namespace mlpgr::solvers {

namespace fs = std::filesystem;

namespace {

/// Parses a dictionary file; a syntax error goes to diagnostics (nullopt).
std::optional<io::Dictionary> parseInto(const fs::path& file, io::Diagnostics& diagnostics) {
  try {
    return io::Dictionary::fromFile(file);
  } catch (const io::DictionaryParseError& error) {
    diagnostics.error(io::SourcePosition{}, error.what());  // what() has file:line
  } catch (const std::exception& error) {
    diagnostics.error(io::SourcePosition{}, file.string() + ": " + error.what());
  }
  return std::nullopt;
}

/// Declared keys of the schema registered for the file `dict` was read from (by case-relative path).
std::vector<std::string> declaredKeysFor(const io::Dictionary& dict) {
  const std::string file = fs::path(dict.position().file).generic_string();
  for (const io::DictSchema* schema : io::SchemaRegistry::instance().all()) {
    if (schema->file.empty() || !file.ends_with(schema->file)) continue;
    std::vector<std::string> keys;
    for (const auto& key : schema->keys) keys.push_back(key.name);
    return keys;
  }
  return {};
}

/// The keys next to `entryPath` ("a/b/c": the keys of a/b) in `dict`.
std::vector<std::string> siblingKeys(const io::Dictionary& dict, const std::string& entryPath) {
  const io::Dictionary* parent = &dict;
  std::size_t begin = 0;
  for (std::size_t slash = entryPath.find('/'); slash != std::string::npos && parent;
       slash = entryPath.find('/', begin)) {
    parent = parent->findDict(entryPath.substr(begin, slash - begin));
    begin = slash + 1;
  }
  if (!parent) return {};
  std::vector<std::string> keys;
  for (const auto& entry : parent->entries())
    if (entry.used) keys.push_back(entry.key);
  return keys;
}

void readFunctionObjects(CaseSetup& setup, io::Diagnostics& diagnostics) {
  FunctionObjectContext context{setup.caseDir, setup.start->directory.name, setup.start->state.time,
                                &setup.control, setup.module.get()};
  setup.functions = createFunctionObjects(setup.control.functions, context, diagnostics, &setup.settings);
}

}  // namespace

void reportUnusedEntries(const io::Dictionary& dict, io::Diagnostics& diagnostics) {
  std::vector<std::pair<std::string, const io::Entry*>> unused;
  dict.collectUnused(unused, "");
  for (const auto& [path, entry] : unused) {
    const bool topLevel = path.find('/') == std::string::npos;
    std::string message = "entry '" + path + "' is not used by anything";
    const auto candidates = topLevel ? declaredKeysFor(dict) : siblingKeys(dict, path);
    if (const std::string near = io::nearestKey(entry->key, candidates); !near.empty() && near != entry->key)
      message += "; did you mean '" + near + "'?";
    diagnostics.error(entry->position, message);
  }
}

int parseCaseDictionaries(const fs::path& caseDir, io::Diagnostics& diagnostics) {
  int parsed = 0;
  for (const char* folder : {"system", "constant"}) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (const auto& item : fs::directory_iterator(caseDir / folder, ec)) {
      const std::string name = item.path().filename().string();
      if (item.is_regular_file() && !item.path().has_extension() && name.front() != '.' &&
          !name.ends_with("~"))
        files.push_back(item.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files)
      if (parseInto(file, diagnostics)) ++parsed;
  }
  return parsed;
}

std::unique_ptr<CaseSetup> readCase(const fs::path& caseDir, SolverModuleFactory factory,
                                    io::Diagnostics& diagnostics) {
  if (!fs::is_directory(caseDir))
    throw InputError("case directory '" + caseDir.string() + "' does not exist");
  const fs::path controlDictFile = caseDir / "system" / "controlDict";
  if (!fs::exists(controlDictFile)) throw InputError("cannot find " + controlDictFile.string());

  auto setup = std::make_unique<CaseSetup>();
  setup->caseDir = caseDir;
  auto parsed = parseInto(controlDictFile, diagnostics);
  if (!parsed) return setup;
  setup->controlDict = std::move(*parsed);
  setup->control = io::ControlConfig::read(setup->controlDict, diagnostics);
  setup->settings = setup->control.settings;

  const auto startDir = io::selectStartDirectory(caseDir, setup->control, setup->controlDict, diagnostics);
  if (!startDir) return setup;
  setup->start = io::readStartRecord(*startDir, diagnostics);

  setup->module = factory();
  const CaseContext context{caseDir, setup->start->directory.name, setup->start->state.time};
  try {
    setup->module->read(context, diagnostics);
    if (setup->start->uniformTime && !diagnostics.hasErrors())
      setup->module->readState(*setup->start->uniformTime);
  } catch (const InputError& error) {  // keep collecting: the function objects and unused entries
    diagnostics.error(io::SourcePosition{}, error.what());
  } catch (const IoError& error) {
    diagnostics.error(io::SourcePosition{}, error.what());
  }

  readFunctionObjects(*setup, diagnostics);
  reportUnusedEntries(setup->controlDict, diagnostics);
  for (const io::Dictionary* dict : setup->module->dictionaries())
    if (dict) reportUnusedEntries(*dict, diagnostics);
  return setup;
}

std::vector<std::string> formatSettings(const std::vector<io::EffectiveSetting>& settings) {
  std::size_t width = 0;
  for (const auto& s : settings) width = std::max(width, s.key.size());
  std::vector<std::string> lines;
  for (const auto& s : settings) {
    std::string line = "    " + s.key + std::string(width - s.key.size() + 2, ' ') + s.value;
    if (!s.unit.empty() && s.unit != "-") line += " " + s.unit;
    if (s.isDefault) line += "  (default)";
    lines.push_back(line);
  }
  return lines;
}

}  // namespace mlpgr::solvers
