#pragma once
// The `waveGauges` function object: the free-surface elevation z [m] at vertical gauge lines
// x = positions [m] (surfaceElevation() of Sampling.hpp), one column per gauge, in
// postProcessing/<name>/<startTime>/surfaceElevation.dat.
//
//   gauges { type waveGauges; positions (10 20 30); halfWidth 0; writeControl timeStep; writeInterval 1; }
#include <string>
#include <vector>

#include "solvers/SamplingFunctionObject.hpp"

namespace mlpgr::solvers {

class WaveGauges : public SamplingFunctionObject {
 public:
  WaveGauges(std::string name, io::DictReader& reader, const FunctionObjectContext& context);
  const std::vector<double>& positions() const { return positions_; }
  /// The half width of the window [m] (0 until the spacing is known).
  double halfWidth() const { return halfWidth_; }

 private:
  std::vector<std::vector<double>> sample(const particles::ParticleSet& set, double dx) const override;
  std::vector<double> positions_;
  double halfWidth_ = 0.0;
};

/// Registration record of `waveGauges`.
FunctionObjectType waveGaugesType();

}  // namespace mlpgr::solvers
