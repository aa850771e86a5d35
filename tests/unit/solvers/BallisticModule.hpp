#pragma once
// A test-only solver module: N particles thrown under gravity, exact for any time step
// (x += u dt + g dt^2/2, u += g dt, so x(t) = x0 + u0 t + g t^2/2). Positions [m], velocities
// [m/s], gravity [m/s^2]. Reads constant/ballisticProperties; writes particles.vtp. Its Courant
// number is |u|max dt / spacing, so an adjustable time step has something to adjust.
// Test hooks in the dictionary make it edit controlDict, raise SIGTERM, fail numerically, or
// fail half-way through writing, at a chosen step or time.
#include <memory>
#include <optional>

#include "solvers/SolverModule.hpp"

namespace mlpgr::testing {

class BallisticModule : public solvers::SolverModule {
 public:
  std::string name() const override { return "testBallistic"; }
  void read(const solvers::CaseContext& context, io::Diagnostics& diagnostics) override;
  void readState(const io::Dictionary& state) override;
  double maxDeltaT(double maxCo) const override;
  double courantNumber(double dt) const override;
  void solveStep(double time, double dt) override;
  std::vector<std::string> write(const std::filesystem::path& dir, double time,
                                 io::vtk::Format format) const override;
  void writeState(io::Dictionary& state) const override;
  std::vector<std::string> stepReport() const override;
  std::size_t particleCount() const override { return positions_.size(); }
  std::vector<const io::Dictionary*> dictionaries() const override;

  const std::vector<Vec2>& positions() const { return positions_; }
  long long totalSteps() const { return totalSteps_; }

 private:
  double maxSpeed() const;
  void runTestHooks();

  std::filesystem::path caseDir_;
  std::optional<io::Dictionary> properties_;
  Vec2 gravity_{0.0, -9.81};
  double spacing_ = 0.1;
  std::vector<Vec2> positions_;
  std::vector<Vec2> velocities_;
  long long totalSteps_ = 0;  ///< steps since time 0 (kept across restarts through uniform/time)
  long long runSteps_ = 0;    ///< steps of this run
  long long editControlDictAtStep_ = -1;
  std::string editControlDict_;
  long long raiseSignalAtStep_ = -1;
  long long numericalErrorAtStep_ = -1;
  double failWriteAtTime_ = -1.0;
};

/// The schema of constant/ballisticProperties.
const io::DictSchema& ballisticPropertiesSchema();

std::unique_ptr<solvers::SolverModule> makeBallisticModule();

}  // namespace mlpgr::testing
