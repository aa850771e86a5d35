#pragma once
// Function objects: small observers the run loop calls after every step (execute) and at write
// times (write), configured in system/controlDict `functions { name { type T; ... } }`. Types are
// registered by name in FunctionObjectRegistry (as OpenFOAM's run-time selection tables).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/case/ControlDict.hpp"
#include "io/dictionary/Dictionary.hpp"
#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::solvers {

class SolverModule;

/// What a function object sees of one finished step. Times [s], wall times [s].
struct StepInfo {
  double time = 0.0;
  double deltaT = 0.0;
  long long timeIndex = 0;
  double courantNumber = 0.0;    ///< [-]
  double stepWallSeconds = 0.0;  ///< wall time of the step
  double wallSeconds = 0.0;      ///< wall time since the loop started
  std::size_t particleCount = 0;
};

/// Where a function object lives: the case, the start of the run, the run control, the module.
struct FunctionObjectContext {
  std::filesystem::path caseDir;
  std::string startTimeName = "0";
  double startTime = 0.0;
  const io::ControlConfig* control = nullptr;
  const SolverModule* module = nullptr;
};

class FunctionObject {
 public:
  virtual ~FunctionObject() = default;
  /// The instance name (key of its sub-dictionary in `functions`).
  virtual std::string name() const = 0;
  /// After every step.
  virtual void execute(const StepInfo& step) = 0;
  /// At every write time, after the time directory `timeName` was written.
  virtual void write(const std::string& timeName) = 0;
  /// At the end of the run (also after a stop on a signal).
  virtual void end() {}
};

/// One registered function object type: its schema (which must declare `type`) and a factory
/// reading the instance's dictionary through `reader` (errors into the reader's diagnostics).
struct FunctionObjectType {
  std::string type;
  const io::DictSchema* schema = nullptr;
  std::function<std::unique_ptr<FunctionObject>(const std::string& name, io::DictReader& reader,
                                                const FunctionObjectContext& context)>
      create;
};

/// The `type` key every function object schema declares.
io::KeyDecl functionObjectTypeKey();

/// All known function object types (the built-in ones are registered on first use).
class FunctionObjectRegistry {
 public:
  static FunctionObjectRegistry& instance();
  /// Adds or replaces a type.
  void add(FunctionObjectType type);
  const FunctionObjectType* find(std::string_view type) const;
  std::vector<std::string> types() const;

 private:
  std::vector<FunctionObjectType> types_;
};

/// Creates the function objects of `functions` (may be nullptr: none). Problems (missing or
/// unknown type with the valid types and "did you mean", bad entries) go to `diagnostics`.
std::vector<std::unique_ptr<FunctionObject>> createFunctionObjects(
    const io::Dictionary* functions, const FunctionObjectContext& context, io::Diagnostics& diagnostics,
    std::vector<io::EffectiveSetting>* settings = nullptr);

}  // namespace mlpgr::solvers
