#pragma once
// The `runStatistics` function object: one row per step with the time [s], time step [s],
// Courant number [-], wall time of the step [s], execution time since the loop started [s],
// particle count and cost [us per particle-step], in
// postProcessing/<name>/<startTime>/runStatistics.dat. A second run from the same start time
// drops the rows after the start time (written by the run that died) and appends, so no time
// appears twice.
#include <filesystem>
#include <fstream>

#include "solvers/FunctionObject.hpp"

namespace mlpgr::solvers {

class RunStatistics : public FunctionObject {
 public:
  RunStatistics(std::string name, const FunctionObjectContext& context);
  std::string name() const override { return name_; }
  void execute(const StepInfo& step) override;
  void write(const std::string& timeName) override;
  void end() override;
  const std::filesystem::path& file() const { return file_; }

 private:
  void keepRowsUpTo(double startTime);
  std::string name_;
  std::filesystem::path file_;
  double startTime_;
  int precision_;
  std::ofstream out_;
};

/// Registration record of `runStatistics` (schema: `type` only).
FunctionObjectType runStatisticsType();

}  // namespace mlpgr::solvers
