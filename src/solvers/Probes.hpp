#pragma once
// The `probes` function object: pressure p [Pa] and velocity U [m/s] interpolated at fixed points
// (ProbeSampler of Sampling.hpp: linear MLS with the quartic spline over 2.1 dx, Shepard fallback),
// in postProcessing/<name>/<startTime>/p.dat (one column per probe) and U.dat (Ux and Uz columns
// per probe); nan where no particle is within the radius.
//
//   probes { type probes; probeLocations ((1 0.5) (2 0.5)); fields (p U); writeControl timeStep; }
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "solvers/SamplingFunctionObject.hpp"

namespace mlpgr::solvers {

class Probes : public SamplingFunctionObject {
 public:
  Probes(std::string name, io::DictReader& reader, const FunctionObjectContext& context);
  const std::vector<Vec2>& locations() const { return locations_; }
  /// The fields written, in file order ("p", "U").
  const std::vector<std::string>& fields() const { return fields_; }

 private:
  std::vector<std::vector<double>> sample(const particles::ParticleSet& set, double dx) const override;
  std::vector<Vec2> locations_;
  std::vector<std::string> fields_;
  double radius_ = 0.0;  ///< [m]; 0: probeRadiusFactor dx
};

/// Registration record of `probes`.
FunctionObjectType probesType();

}  // namespace mlpgr::solvers
