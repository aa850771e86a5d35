// Failure handling of the fluid solver (issue 3): a blow-up stops the step with a NumericalError
// that names the particle, its position and the step; nothing is left half-updated for the loop to
// write (the loop writes nothing after an error: tested in tests/unit/solvers).
#include <gtest/gtest.h>

#include <limits>

#include "../../support/TankParticles.hpp"
#include "core/Error.hpp"
#include "mlpgr/FluidSolver.hpp"

using namespace mlpgr;

namespace {

std::string failureMessage(particles::ParticleSet set) {
  method::FluidSolver solver(std::move(set), 0.05, method::FluidConfig{});
  try {
    solver.solveStep(0.0, 0.01);
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FluidSolverFailure, ParticleLeavingTheDomainIsNamed) {
  auto set = testsupport::stillTank(1.0, 1.0, 0.05, 4);
  set.velocity[5] = Vec2(0.0, 400.0);  // 4 m in one step: far outside the walls' box plus margin
  const std::string message = failureMessage(set);
  EXPECT_NE(message.find("particle left the domain"), std::string::npos) << message;
  EXPECT_NE(message.find("particle 5 "), std::string::npos) << message;
  EXPECT_NE(message.find("step 1"), std::string::npos) << message;
}

TEST(FluidSolverFailure, NonFiniteVelocityIsNamed) {
  auto set = testsupport::stillTank(1.0, 1.0, 0.05, 4);
  set.velocity[7] = Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0);
  const std::string message = failureMessage(set);
  EXPECT_FALSE(message.empty());
  EXPECT_TRUE(message.find("non-finite") != std::string::npos ||
              message.find("not finite") != std::string::npos)
      << message;
}

TEST(FluidSolverFailure, NonPositiveTimeStepIsRefused) {
  method::FluidSolver solver(testsupport::stillTank(1.0, 1.0, 0.05, 4), 0.05, method::FluidConfig{});
  EXPECT_THROW(solver.solveStep(0.0, 0.0), NumericalError);
  EXPECT_THROW(solver.solveStep(0.0, -0.01), NumericalError);
}
