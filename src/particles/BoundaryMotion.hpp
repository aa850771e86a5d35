#pragma once
// A moving boundary seen by the fluid solver: each step it gives the boundary particles it owns (a
// wavemaker paddle, an elastic plate face, with their dummy particles) their position [m], velocity
// [m/s] and outward unit normal at the end of the step. The velocity enters the Neumann pressure
// condition (METHOD.md Sec. 4: dp/dn = rho n.(g - dU/dt)) and the free-slip velocity (Eq. 5).
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

namespace mlpgr::particles {

class BoundaryMotion {
 public:
  virtual ~BoundaryMotion() = default;
  virtual std::string name() const = 0;
  /// Writes, for its own particles only, the state at `time + dt` given `set` at `time`.
  virtual void move(double time, double dt, const ParticleSet& set, std::vector<Vec2>& position,
                    std::vector<Vec2>& velocity, std::vector<Vec2>& normal) = 0;
  /// The step to `time + dt` was accepted: its state becomes the current one.
  virtual void accept() = 0;
};

}  // namespace mlpgr::particles
