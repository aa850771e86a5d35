#pragma once
// Everything read from a case before the time loop, shared by the solver applications and
// checkCase: system/controlDict, the start time directory and its uniform/time, the module's
// dictionaries and state, the function objects; then the check that every entry was used.
#include <filesystem>
#include <memory>
#include <vector>

#include "io/case/CaseStart.hpp"
#include "io/case/ControlDict.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/dictionary/KeySchema.hpp"
#include "solvers/FunctionObject.hpp"
#include "solvers/SolverModule.hpp"

namespace mlpgr::solvers {

struct CaseSetup {
  std::filesystem::path caseDir;
  io::Dictionary controlDict;
  io::ControlConfig control;
  std::optional<io::StartRecord> start;
  std::unique_ptr<SolverModule> module;
  std::vector<std::unique_ptr<FunctionObject>> functions;
  /// Effective settings of controlDict and the function objects (defaults marked).
  std::vector<io::EffectiveSetting> settings;
};

/// Reads the case in `caseDir` with the module made by `factory`. Every problem goes to
/// `diagnostics` (reading goes on after an error so that all are found at once); the returned
/// setup is complete only when `diagnostics.hasErrors()` is false. Throws only for problems that
/// stop reading altogether (a missing case directory or controlDict: InputError).
std::unique_ptr<CaseSetup> readCase(const std::filesystem::path& caseDir, SolverModuleFactory factory,
                                    io::Diagnostics& diagnostics);

/// Parses every dictionary file directly under `<caseDir>/system` and `<caseDir>/constant`
/// (regular files without an extension); syntax errors go to `diagnostics`. Returns the number parsed.
int parseCaseDictionaries(const std::filesystem::path& caseDir, io::Diagnostics& diagnostics);

/// Reports every entry of `dict` nothing used, with file:line and the nearest declared or used key.
void reportUnusedEntries(const io::Dictionary& dict, io::Diagnostics& diagnostics);

/// The effective settings as aligned lines ("    key  value unit  (default)").
std::vector<std::string> formatSettings(const std::vector<io::EffectiveSetting>& settings);

}  // namespace mlpgr::solvers
