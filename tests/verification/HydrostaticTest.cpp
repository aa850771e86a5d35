// Still water in a closed tank (CASES.md hydrostaticTank, depth 1 m): after 2 s the mean bottom
// pressure is within 1 % of rho g h, the RMS pressure error over all fluid particles is under 3 %
// of rho g h, no particle moves faster than 0.01 m/s, and exactly the top layer is free surface.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../support/TankParticles.hpp"
#include "mlpgr/FluidSolver.hpp"

using namespace mlpgr;
using namespace mlpgr::method;

namespace {

struct HydrostaticResult {
  double meanBottom = 0, rmsError = 0, maxSpeed = 0;
  std::size_t surface = 0, topLayerSurface = 0, topLayer = 0;
};

HydrostaticResult runTank(UpdateScheme scheme, MlsBasis basis, double endTime) {
  const double dx = 0.05, depth = 1.0, dt = 0.01, rho = 1000.0, g = 9.81;
  FluidConfig config;
  config.schemes.update = scheme;
  config.schemes.basis = basis;
  config.schemes.mlsSupport = basis == MlsBasis::Linear ? 2.1 : 2.6;
  FluidSolver solver(testsupport::stillTank(1.0, depth, dx, 10), dx, config);
  const int steps = static_cast<int>(std::lround(endTime / dt));
  for (int s = 0; s < steps; ++s) solver.solveStep(s * dt, dt);
  HydrostaticResult r;
  const auto& set = solver.particles();
  double sum2 = 0;
  std::size_t fluid = 0, bottom = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!particles::isFluid(set.kind[i])) {
      if (set.kind[i] == particles::Kind::Wall && std::abs(set.position[i].y()) < 1e-12 &&
          set.position[i].x() > 0.5 * dx && set.position[i].x() < 1.0 - 0.5 * dx) {
        r.meanBottom += set.pressure[i];
        ++bottom;
      }
      continue;
    }
    ++fluid;
    sum2 += std::pow(set.pressure[i] - rho * g * (depth - set.position[i].y()), 2);
    r.maxSpeed = std::max(r.maxSpeed, set.velocity[i].norm());
    const bool top = set.id[i] % 20 == 19;  // the seeding order: columns of 20 from the bottom
    r.topLayer += top;
    const bool surface = set.kind[i] == particles::Kind::FreeSurface;
    r.surface += surface;
    r.topLayerSurface += surface && top;
  }
  r.meanBottom /= static_cast<double>(bottom);
  r.rmsError = std::sqrt(sum2 / static_cast<double>(fluid));
  std::printf(
      "%s/%s after %.1f s: mean bottom p %.2f Pa (rho g h %.2f), RMS p error %.2f Pa, max |U| %.2e m/s, "
      "surface %zu of top layer %zu\n",
      updateSchemeName(scheme), basis == MlsBasis::Linear ? "linear" : "quadratic", endTime, r.meanBottom,
      rho * g * depth, r.rmsError, r.maxSpeed, r.surface, r.topLayer);
  return r;
}

}  // namespace

TEST(Hydrostatic, StillTankStaysStillForTwoSeconds) {
  const double rhoGH = 1000.0 * 9.81 * 1.0;
  const HydrostaticResult r = runTank(UpdateScheme::IMLPG_R, MlsBasis::Quadratic, 2.0);
  EXPECT_NEAR(r.meanBottom, rhoGH, 0.01 * rhoGH);
  EXPECT_LT(r.rmsError, 0.03 * rhoGH);
  EXPECT_LT(r.maxSpeed, 0.01);
  EXPECT_EQ(r.surface, r.topLayer);
  EXPECT_EQ(r.topLayerSurface, r.topLayer);
}
