#pragma once
// The `forces` function object: the pressure force (Fx, Fz) [N/m] and moment My [N m/m] per unit
// width of the fluid on named patches (patchLoad() of Sampling.hpp: sum of (p - pRef) n ds over
// the patches' boundary particles, ds = dx, moment about CofR), in
// postProcessing/<name>/<startTime>/forces.dat.
//
//   wallLoad { type forces; patches (leftWall); CofR (0 0); pRef 0; writeControl timeStep; }
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "solvers/SamplingFunctionObject.hpp"

namespace mlpgr::solvers {

class Forces : public SamplingFunctionObject {
 public:
  Forces(std::string name, io::DictReader& reader, const FunctionObjectContext& context);
  const std::vector<std::string>& patchNames() const { return patchNames_; }

 private:
  std::vector<std::vector<double>> sample(const particles::ParticleSet& set, double dx) const override;
  std::vector<std::string> patchNames_;
  Vec2 centreOfRotation_ = Vec2::Zero();
  double pRef_ = 0.0;
};

/// Registration record of `forces`.
FunctionObjectType forcesType();

}  // namespace mlpgr::solvers
