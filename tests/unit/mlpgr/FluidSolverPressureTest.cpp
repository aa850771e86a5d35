// The pressure a solve leaves on the particles: rows with a Dirichlet condition (free surface, dry)
// carry p = 0 exactly, whatever the solver's tolerance. An iterative or lagged solve meets the
// condition only to its tolerance: without the rule, 30 checks here fail, on all three solvers
// (-0.012 to 0.028 Pa, and down to 2e-21 Pa), and probes above the water read denormals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "../../support/TankParticles.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "linalg/LinearSolver.hpp"
#include "mlpgr/FluidSolver.hpp"

using namespace mlpgr;
using linalg::SolverKind;

namespace {
/// UMFPACK with a kept LU (GMRES on it), GMRES with ILUT, and BoomerAMG where built; all to 1e-6.
std::vector<SolverKind> solversToTest() {
  std::vector<SolverKind> kinds{SolverKind::UmfPack, SolverKind::Gmres};
  if (linalg::boomerAmgAvailable()) kinds.push_back(SolverKind::BoomerAmg);
  return kinds;
}

/// A still tank with a strong sloshing velocity field on its inner particles (a potential flow, 1.2 m/s
/// at the top corners of a 1 m tank), so that the surface moves, the matrix changes from step to step
/// and a kept LU lags behind it.
particles::ParticleSet sloshingTank(double width, double depth, double dx) {
  auto set = testsupport::stillTank(width, depth, dx, 4);
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set.kind[i] == particles::Kind::Inner) {
      const Vec2& x = set.position[i];
      set.velocity[i] = 0.5 * Vec2(std::sin(M_PI * x.x() / width) * std::cosh(M_PI * x.y() / width),
                                   -std::cos(M_PI * x.x() / width) * std::sinh(M_PI * x.y() / width));
    }
  return set;
}
}  // namespace

class FluidSolverPressure : public ::testing::TestWithParam<SolverKind> {};

TEST_P(FluidSolverPressure, FreeSurfaceAndDryParticlesCarryExactlyZero) {
  constexpr double dx = 0.05, depth = 0.5, width = 1.0, dt = 0.01;
  auto set = sloshingTank(width, depth, dx);
  method::FluidConfig config;
  config.solution.solver.kind = GetParam();
  config.solution.solver.tolerance = 1e-6;
  config.solution.solver.reuseFactorisation = GetParam() == SolverKind::Gmres ? 0 : 10;
  config.solution.solver.reuseIterations = 50;
  method::FluidSolver solver(std::move(set), dx, config);
  std::size_t surface = 0, dry = 0;
  for (int step = 0; step < 10; ++step) {
    solver.beginStep(step * dt, dt);
    solver.solvePressure();
    const auto& p = solver.particles();
    const auto& active = solver.activeFlags();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == particles::Kind::FreeSurface || !active[i]) {
        EXPECT_EQ(p.pressure[i], 0.0) << "particle " << i << " at step " << step + 1;
        surface += p.kind[i] == particles::Kind::FreeSurface;
        dry += !active[i];
      }
    solver.finishStep();
  }
  EXPECT_GT(surface, 10u * 15u);  // the surface row (19 particles) at each step
  EXPECT_GT(dry, 10u * 4u);       // the dry tops of the side walls
}

INSTANTIATE_TEST_SUITE_P(Solvers, FluidSolverPressure, ::testing::ValuesIn(solversToTest()),
                         [](const ::testing::TestParamInfo<SolverKind>& param) {
                           return std::string(param.param == SolverKind::UmfPack ? "UmfPackKeptLu"
                                              : param.param == SolverKind::Gmres ? "GmresIlut"
                                                                                 : "BoomerAmg");
                         });

// The cavitation guard (cavitationPressure): an inner particle whose accepted pressure (finishStep)
// is below it becomes a free-surface particle (p = 0) and the step's pressure is solved again.
// Reference: the same step without the guard. A uniform expansion u = s (x - x0, z - z0)
// (div u = 2 s = 4 1/s) in a still tank 0.5 m deep makes the pressure equation
// div grad p = rho div u* / dt strongly negative: p of the order of -rho s h^2 / dt = -500 kPa with
// dt = 1 ms (the walls' rows take part of it: -221 kPa here), below -99 kPa over much of the water.
TEST(FluidSolverCavitation, ParticlesBelowTheCavitationPressureBecomeSurfaceAndThePressureIsSolvedAgain) {
  constexpr double dx = 0.05, depth = 0.5, width = 1.0, dt = 0.001, rate = 2.0;
  const auto expandingTank = [&] {
    auto set = testsupport::stillTank(width, depth, dx, 4);
    for (std::size_t i = 0; i < set.size(); ++i)
      if (set.kind[i] == particles::Kind::Inner)
        set.velocity[i] = rate * (set.position[i] - Vec2(0.5 * width, 0.5 * depth));
    return set;
  };
  const auto firstStep = [&](double cavitationPressure) {
    method::FluidConfig config;
    config.schemes.cavitationPressure = cavitationPressure;
    auto solver = std::make_unique<method::FluidSolver>(expandingTank(), dx, config);
    solver->beginStep(0.0, dt);
    solver->solvePressure();
    solver->finishStep();
    return solver;
  };
  const double limit = -99e3;
  const auto unguarded = firstStep(0.0);
  const auto guarded = firstStep(limit);
  const auto& before = unguarded->particles();
  const auto& after = guarded->particles();
  std::size_t below = 0;
  double lowest = 0.0;
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (before.kind[i] != particles::Kind::Inner) continue;
    lowest = std::min(lowest, before.pressure[i]);
    if (!(before.pressure[i] < limit)) {
      EXPECT_EQ(after.kind[i], particles::Kind::Inner) << "particle " << i;
      continue;
    }
    ++below;
    EXPECT_EQ(after.kind[i], particles::Kind::FreeSurface) << "particle " << i;
    EXPECT_EQ(after.pressure[i], 0.0) << "particle " << i;
  }
  EXPECT_LT(lowest, -150e3);  // the set-up reaches cavitation
  EXPECT_GT(below, 10u);
  EXPECT_EQ(guarded->lastStep().cavitated, below);
  EXPECT_EQ(unguarded->lastStep().cavitated, 0u);
  // The pressure solved again with those particles at p = 0 is everywhere above the first one's low.
  for (std::size_t i = 0; i < after.size(); ++i) EXPECT_GT(after.pressure[i], lowest) << "particle " << i;
}

// The fact the case reader's warning for mlsBasis quadratic with BoomerAMG states (the warning
// itself: test SolutionDictionary.QuadraticBasisWithBoomerAmgIsWarnedOfAtPressureSolver). On a still
// tank with a sloshing u* (dx = 0.025 m; the quadratic basis with its support 2.6 dx) BoomerAMG's
// first solve takes more than 5 times the GMRES iterations it takes on the linear basis's rows
// (measured 206 against 16; 234 before the GMRES passes were cut at its restart length) or fails (a
// NumericalError: a non-finite iterate on caseBenchmark's hump tank), where UMFPACK solves the same
// rows. If BoomerAMG ever solves these rows as well as the
// linear ones, this test fails and the warning is to go.
TEST(FluidSolverBasisWarning, BoomerAmgConvergesPoorlyOnTheQuadraticBasis) {
  if (!linalg::boomerAmgAvailable()) GTEST_SKIP() << "built without hypre";
  constexpr double dx = 0.025, depth = 0.5, width = 1.0, dt = 0.01;
  const auto makeSolver = [&](method::MlsBasis basis, SolverKind kind) {
    auto set = sloshingTank(width, depth, dx);
    method::FluidConfig config;
    config.schemes.basis = basis;
    config.schemes.mlsSupport = basis == method::MlsBasis::Quadratic ? 2.6 : 2.1;
    config.solution.solver.kind = kind;
    return std::make_unique<method::FluidSolver>(std::move(set), dx, config);
  };
  std::ostringstream quiet;  // the dx/dt warning
  Log::setWarningStream(&quiet);
  const auto firstSolveIterations = [&](method::MlsBasis basis, SolverKind kind) {
    auto solver = makeSolver(basis, kind);
    solver->beginStep(0.0, dt);
    solver->solvePressure();
    return solver->lastStep().solve.iterations;
  };
  EXPECT_NO_THROW(firstSolveIterations(method::MlsBasis::Quadratic, SolverKind::UmfPack));
  const int linear = firstSolveIterations(method::MlsBasis::Linear, SolverKind::BoomerAmg);
  try {
    const int quadratic = firstSolveIterations(method::MlsBasis::Quadratic, SolverKind::BoomerAmg);
    std::printf("GMRES/BoomerAMG iterations of the first solve: linear basis %d, quadratic %d\n", linear,
                quadratic);
    EXPECT_GT(quadratic, 5 * linear);
  } catch (const NumericalError& error) {
    std::printf("GMRES/BoomerAMG on the quadratic basis: %s\n", error.what());
  }
  Log::setWarningStream(nullptr);
}
