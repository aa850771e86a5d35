#pragma once
// The measuring side of modelCostBenchmark, shared by its two programs (the full mlpgrFsiFoam module and
// the fluid solver alone): reads a prepared case through the application path (solvers::readCase: the
// controlDict, the module, the function objects), appends a meter function object, runs
// solvers::runTimeLoop, and prints one line "MODELCOST key=value ..." of figures:
//   particles, steps (the steps measured: the first step, with the symbolic analysis, is left out),
//   cpu, wall          the whole loop per step (module step, function objects, log lines)
//                      [CPU, wall microseconds per particle-step],
//   phase:<name>       the fluid solver's phase timers (wall clock, core/Timer.hpp) [us/particle-step],
//   functions, functionsWall  the function objects' execute() [CPU, wall us/particle-step],
//   other              wall - phases - function objects: untimed parts of the step and the loop [us/ps],
// and what the program's ModuleProbe adds. Prints nothing else on stdout (Log quiet, warnings dropped).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/Timer.hpp"
#include "solvers/SolverModule.hpp"

namespace mlpgr::benchmarks {

/// Named figures of one run, in print order.
using Figures = std::vector<std::pair<std::string, double>>;

/// CPU time of the process so far, all threads [s].
double cpuSeconds();

/// What the measuring program knows about its module type.
class ModuleProbe {
 public:
  virtual ~ModuleProbe() = default;
  /// The fluid solver's phase timers in `module` (nullptr if it has none).
  virtual const TimingBreakdown* fluidTiming(const solvers::SolverModule& module) const = 0;
  /// After every measured step.
  virtual void afterStep(const solvers::SolverModule& /*module*/) {}
  /// After the run: extra figures (may run micro-timings on the module's parts; the run is over).
  virtual Figures finish(solvers::SolverModule& /*module*/, double /*dt*/, long long /*steps*/) { return {}; }
};

/// Runs `caseDir` with the module of `factory`, prints the MODELCOST line. Returns the exit code
/// (1 with the case's errors on stderr if it cannot be read or run).
int measureCase(const std::filesystem::path& caseDir, solvers::SolverModuleFactory factory,
                ModuleProbe& probe);

}  // namespace mlpgr::benchmarks
