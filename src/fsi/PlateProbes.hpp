#pragma once
// The `plateProbes` function object: deflection w [m] of an elastic plate at arc positions s [m]
// from the plate's base (the beam's Hermite interpolation), one column per position, in
// postProcessing/<name>/<startTime>/deflection.dat.
//
//   plateCentre { type plateProbes; plate plate; positions (0.5 0.75); writeControl timeStep; }
#include <string>
#include <vector>

#include "solvers/SamplingFunctionObject.hpp"

namespace mlpgr::fsi {

class FsiSolver;

class PlateProbes : public solvers::SamplingFunctionObject {
 public:
  PlateProbes(std::string name, io::DictReader& reader, const solvers::FunctionObjectContext& context);

 private:
  std::vector<std::vector<double>> sample(const particles::ParticleSet& set, double dx) const override;

  const FsiSolver* solver_ = nullptr;
  std::size_t plate_ = 0;
  std::vector<double> positions_;
};

/// Adds `plateProbes` to the function-object registry (idempotent).
void registerPlateProbes();

}  // namespace mlpgr::fsi
