#include "ModelCostRun.hpp"

#include <ctime>
#include <iostream>
#include <memory>

#include "core/Log.hpp"
#include "solvers/CaseSetup.hpp"
#include "solvers/RunLoop.hpp"

namespace mlpgr::benchmarks {

double cpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

namespace {

/// CPU and wall time [s] spent in the wrapped function objects' execute().
struct FunctionCost {
  double cpu = 0.0;
  double wall = 0.0;
};

/// A function object of the case, with its execute() timed into a shared FunctionCost.
class TimedFunctionObject : public solvers::FunctionObject {
 public:
  TimedFunctionObject(std::unique_ptr<solvers::FunctionObject> inner, FunctionCost& cost)
      : inner_(std::move(inner)), cost_(cost) {}
  std::string name() const override { return inner_->name(); }
  void execute(const solvers::StepInfo& step) override {
    const double cpu = cpuSeconds(), wall = wallClockSeconds();
    inner_->execute(step);
    cost_.cpu += cpuSeconds() - cpu;
    cost_.wall += wallClockSeconds() - wall;
  }
  void write(const std::string& timeName) override { inner_->write(timeName); }
  void end() override { inner_->end(); }

 private:
  std::unique_ptr<solvers::FunctionObject> inner_;
  FunctionCost& cost_;
};

/// The state of the clocks at one instant of the run.
struct Mark {
  double cpu = 0.0, wall = 0.0;
  std::vector<double> phases;
  FunctionCost functions;
};

/// Last function object of the run: marks the clocks after the first step and after every later one.
class Meter : public solvers::FunctionObject {
 public:
  Meter(const solvers::SolverModule& module, ModuleProbe& probe, const FunctionCost& functions)
      : module_(module), probe_(probe), functions_(functions) {}
  std::string name() const override { return "modelCostMeter"; }
  void execute(const solvers::StepInfo& step) override {
    ++steps_;
    deltaT_ = step.deltaT;
    if (steps_ > 1) probe_.afterStep(module_);
    (steps_ == 1 ? first_ : last_) = mark();
  }
  void write(const std::string&) override {}

  /// The figures of the steps after the first.
  Figures figures() const {
    const long long measured = steps_ - 1;
    const double particleSteps = static_cast<double>(measured) * static_cast<double>(module_.particleCount());
    const double perPs = particleSteps > 0.0 ? 1e6 / particleSteps : 0.0;
    Figures out{{"particles", static_cast<double>(module_.particleCount())},
                {"steps", static_cast<double>(measured)},
                {"cpu", perPs * (last_.cpu - first_.cpu)},
                {"wall", perPs * (last_.wall - first_.wall)}};
    double timed = 0.0;
    if (const TimingBreakdown* timing = probe_.fluidTiming(module_)) {
      for (std::size_t k = 0; k < timing->names().size() && k < last_.phases.size(); ++k) {
        const double before = k < first_.phases.size() ? first_.phases[k] : 0.0;
        const double seconds = last_.phases[k] - before;
        timed += seconds;
        out.emplace_back("phase:" + timing->names()[k], perPs * seconds);
      }
    }
    const double functionsWall = last_.functions.wall - first_.functions.wall;
    out.emplace_back("functions", perPs * (last_.functions.cpu - first_.functions.cpu));
    out.emplace_back("functionsWall", perPs * functionsWall);
    out.emplace_back("other", perPs * (last_.wall - first_.wall - timed - functionsWall));
    return out;
  }
  double deltaT() const { return deltaT_; }
  long long measuredSteps() const { return steps_ - 1; }

 private:
  Mark mark() const {
    Mark m{cpuSeconds(), wallClockSeconds(), {}, functions_};
    if (const TimingBreakdown* timing = probe_.fluidTiming(module_)) m.phases = timing->seconds();
    return m;
  }
  const solvers::SolverModule& module_;
  ModuleProbe& probe_;
  const FunctionCost& functions_;
  long long steps_ = 0;
  double deltaT_ = 0.0;
  Mark first_, last_;
};

}  // namespace

int measureCase(const std::filesystem::path& caseDir, solvers::SolverModuleFactory factory,
                ModuleProbe& probe) {
  static std::ostream discard(nullptr);  // the per-step coupling warnings of a fixed iteration count
  Log::setLevel(Log::Level::Quiet);
  Log::setWarningStream(&discard);
  io::Diagnostics diagnostics;
  std::unique_ptr<solvers::CaseSetup> setup;
  try {
    setup = solvers::readCase(caseDir, factory, diagnostics);
  } catch (const std::exception& error) {
    solvers::printError(error.what());
    return 1;
  }
  if (diagnostics.hasErrors() || !setup) {
    solvers::printError(diagnostics.format());
    return 1;
  }
  FunctionCost functions;
  for (auto& function : setup->functions)
    function = std::make_unique<TimedFunctionObject>(std::move(function), functions);
  auto meter = std::make_unique<Meter>(*setup->module, probe, functions);
  Meter& meterRef = *meter;
  setup->functions.push_back(std::move(meter));
  if (const int code = solvers::runTimeLoop(*setup); code != 0) return code;
  Figures figures = meterRef.figures();
  for (auto& extra : probe.finish(*setup->module, meterRef.deltaT(), meterRef.measuredSteps()))
    figures.push_back(std::move(extra));
  std::cout << "MODELCOST";
  for (const auto& [key, value] : figures) std::cout << ' ' << key << '=' << value;
  std::cout << std::endl;
  return 0;
}

}  // namespace mlpgr::benchmarks
