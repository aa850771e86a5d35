#include "fsi/FsiSolver.hpp"

#include <sstream>

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "fsi/PlateProbes.hpp"

namespace mlpgr::fsi {

std::unique_ptr<solvers::SolverModule> makeFsiSolver() {
  registerPlateProbes();
  return std::make_unique<FsiSolver>();
}

void FsiSolver::read(const solvers::CaseContext& context, io::Diagnostics& diagnostics) {
  fluid_.read(context, diagnostics);
  const auto waveMakerConfig =
      waves::readWaveMakerProperties(context.caseDir, diagnostics, settings_, dictionaries_);
  if (!diagnostics.hasErrors()) readPlates(context, diagnostics);
  if (diagnostics.hasErrors() || !waveMakerConfig) return;
  try {
    waveMaker_ = std::make_unique<waves::WaveMaker>(*waveMakerConfig, fluid_.particles(),
                                                    -fluid_.config().physical.g.y());
    fluid_.addBoundaryMotion(waveMaker_.get());
  } catch (const InputError& error) {
    diagnostics.error({(context.caseDir / "constant" / "waveMakerProperties").string(), 0}, error.what());
  }
}

void FsiSolver::readPlates(const solvers::CaseContext& context, io::Diagnostics& diagnostics) {
  const beam::StructureConfig structure =
      beam::readStructureProperties(context.caseDir, diagnostics, settings_, dictionaries_);
  // The coupling settings live in system/mlpgrSolution; they are read only when there are plates
  // (an entry nobody reads is reported as unused).
  if (structure.plates.empty() || diagnostics.hasErrors()) return;
  const io::Entry* couplingEntry = nullptr;
  for (const io::Dictionary* d : fluid_.dictionaries())
    if (d && (couplingEntry = d->findEntry("coupling")) != nullptr) break;
  const io::Dictionary empty("coupling");
  if (couplingEntry) couplingEntry->used = true;
  const io::Dictionary& couplingDict =
      couplingEntry && couplingEntry->isDict() ? couplingEntry->tokens.front().asDict() : empty;
  couplingLoop_ = std::make_unique<coupling::CouplingLoop>(
      coupling::readCouplingConfig(couplingDict, diagnostics, &settings_));
  const auto& physical = fluid_.config().physical;
  for (const auto& plate : structure.plates) {
    try {
      plates_.push_back(std::make_unique<ElasticPlate>(plate, fluid_.particles(), fluid_.spacing(),
                                                       physical.rho, physical.g));
      fluid_.addBoundaryMotion(plates_.back().get());
    } catch (const InputError& error) {
      diagnostics.error({(context.caseDir / "constant" / "structureProperties").string(), 0}, error.what());
    }
  }
}

void FsiSolver::solveStep(double time, double dt) {
  if (plates_.empty()) {
    fluid_.solveStep(time, dt);
    return;
  }
  coupledStep(time, dt);
}

Eigen::VectorXd FsiSolver::structureStep(const Eigen::VectorXd& displacement, double dt) {
  // One pass of Table 1: the plates at D, B from their velocity, P from the kept factorisation,
  // the beams stepped under the new pressure.
  Eigen::Index at = 0;
  for (auto& plate : plates_) {
    plate->setTrial(displacement.segment(at, plate->dofCount()), dt);
    fluid_.refreshBoundary(*plate);
    at += plate->dofCount();
  }
  fluid_.solvePressure();
  Eigen::VectorXd next(displacement.size());
  at = 0;
  for (auto& plate : plates_) {
    next.segment(at, plate->dofCount()) = plate->structureStep(fluid_.particles(), dt);
    at += plate->dofCount();
  }
  return next;
}

void FsiSolver::coupledStep(double time, double dt) {
  Eigen::Index size = 0;
  for (const auto& plate : plates_) size += plate->dofCount();
  Eigen::VectorXd predictor(size);
  Eigen::Index at = 0;
  for (auto& plate : plates_) {
    predictor.segment(at, plate->dofCount()) = plate->predictor(dt);
    plate->setTrial(predictor.segment(at, plate->dofCount()), dt);
    at += plate->dofCount();
  }
  fluid_.beginStep(time, dt);  // A on the predicted positions, factorised once for the iteration
  lastCoupling_ = couplingLoop_->solve(
      predictor, [&](const Eigen::VectorXd& d) { return structureStep(d, dt); }, fluid_.stepCount() + 1);
  couplingIterations_ += lastCoupling_.iterations;
  for (auto& plate : plates_) fluid_.refreshBoundary(*plate);  // the particles at the accepted D~
  fluid_.finishStep();
}

void FsiSolver::readState(const io::Dictionary& state) {
  fluid_.readState(state);
  if (waveMaker_) waveMaker_->readState(state);
  for (auto& plate : plates_) plate->readState(state);
  if (const io::Entry* e = state.findEntry("couplingIterations")) {
    e->used = true;
    couplingIterations_ = static_cast<long long>(e->tokens.at(0).asNumber());
  }
}

std::vector<std::string> FsiSolver::write(const std::filesystem::path& dir, double time,
                                          io::vtk::Format format) const {
  auto files = fluid_.write(dir, time, format);
  for (const auto& plate : plates_) files.push_back(plate->writeVtp(dir, format));
  return files;
}

void FsiSolver::writeState(io::Dictionary& state) const {
  fluid_.writeState(state);
  if (waveMaker_) waveMaker_->writeState(state);
  for (const auto& plate : plates_) plate->writeState(state);
  if (!plates_.empty()) state.setValue("couplingIterations", std::to_string(couplingIterations_));
}

std::vector<std::string> FsiSolver::stepReport() const {
  auto lines = fluid_.stepReport();
  if (waveMaker_) lines.push_back(waveMaker_->report());
  if (!plates_.empty()) {
    std::ostringstream c;
    c << "coupling (" << couplingLoop_->relaxation().name() << "): " << lastCoupling_.iterations
      << " iterations, residual " << (lastCoupling_.residuals.empty() ? 0.0 : lastCoupling_.residuals.back())
      << " m (tolerance " << lastCoupling_.tolerance << " m), omega " << lastCoupling_.omega << ", total "
      << couplingIterations_;
    lines.push_back(c.str());
    for (const auto& plate : plates_) lines.push_back(plate->report());
  }
  return lines;
}

std::vector<const io::Dictionary*> FsiSolver::dictionaries() const {
  auto out = fluid_.dictionaries();
  for (const auto& d : dictionaries_) out.push_back(d.get());
  return out;
}

}  // namespace mlpgr::fsi
