#include "fsi/FsiSolver.hpp"

#include "core/Error.hpp"

namespace mlpgr::fsi {

std::unique_ptr<solvers::SolverModule> makeFsiSolver() { return std::make_unique<FsiSolver>(); }

void FsiSolver::read(const solvers::CaseContext& context, io::Diagnostics& diagnostics) {
  fluid_.read(context, diagnostics);
  const auto waveMakerConfig =
      waves::readWaveMakerProperties(context.caseDir, diagnostics, settings_, dictionaries_);
  if (diagnostics.hasErrors() || !waveMakerConfig) return;
  try {
    waveMaker_ = std::make_unique<waves::WaveMaker>(*waveMakerConfig, fluid_.particles(),
                                                    -fluid_.config().physical.g.y());
    fluid_.addBoundaryMotion(waveMaker_.get());
  } catch (const InputError& error) {
    diagnostics.error({(context.caseDir / "constant" / "waveMakerProperties").string(), 0}, error.what());
  }
}

void FsiSolver::readState(const io::Dictionary& state) {
  fluid_.readState(state);
  if (waveMaker_) waveMaker_->readState(state);
}

std::vector<std::string> FsiSolver::write(const std::filesystem::path& dir, double time,
                                          io::vtk::Format format) const {
  return fluid_.write(dir, time, format);
}

void FsiSolver::writeState(io::Dictionary& state) const {
  fluid_.writeState(state);
  if (waveMaker_) waveMaker_->writeState(state);
}

std::vector<std::string> FsiSolver::stepReport() const {
  auto lines = fluid_.stepReport();
  if (waveMaker_) lines.push_back(waveMaker_->report());
  return lines;
}

std::vector<const io::Dictionary*> FsiSolver::dictionaries() const {
  auto out = fluid_.dictionaries();
  for (const auto& d : dictionaries_) out.push_back(d.get());
  return out;
}

}  // namespace mlpgr::fsi
