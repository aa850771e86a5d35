// Verification of the MLPG_R pressure equation (paper Eqs. 13-14) on a manufactured solution:
// p = cos(pi x) sin(pi (1 - z) / 2) on the unit square, p = 0 on the top (free-surface rows),
// Neumann rows on the other three sides. The source enters exactly as in the solver, through
// u* = (dt/rho) grad p_exact at the nodes, so the test measures the whole discrete row (MLS of p and
// u* at the circle points). The observed order of the RMS error with spacing is asserted for both
// bases on regular and jittered clouds; the thresholds sit below the measured orders (printed) with
// a margin for the randomness of the jitter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../unit/mlpgr/CloudFixtures.hpp"
#include "linalg/LinearSolver.hpp"
#include "mlpgr/PressureEquation.hpp"
#include "particles/CellList.hpp"

using namespace mlpgr;
using namespace mlpgr::method;

namespace {

double exactP(const Vec2& x) { return std::cos(pi * x.x()) * std::sin(pi * (1.0 - x.y()) / 2.0); }
Vec2 exactGradP(const Vec2& x) {
  return Vec2(-pi * std::sin(pi * x.x()) * std::sin(pi * (1.0 - x.y()) / 2.0),
              -pi / 2.0 * std::cos(pi * x.x()) * std::cos(pi * (1.0 - x.y()) / 2.0));
}

struct Problem {
  MlsBasis basis;
  double jitter;
  double support;
};

double rmsError(const Problem& problem, double dx, int circlePoints = 8) {
  const auto pts = testclouds::jitteredSquare(dx, problem.jitter, 5);
  particles::ParticleSet set;
  for (const Vec2& p : pts) {
    const bool top = p.y() > 1.0 - 1e-9, bottom = p.y()<1e-9, left = p.x() < 1e-9, right = p.x()> 1.0 - 1e-9;
    if (top) {
      set.add(p, particles::Kind::FreeSurface);
    } else if (bottom || left || right) {
      const Vec2 n = Vec2((right ? 1.0 : 0.0) - (left ? 1.0 : 0.0), bottom ? -1.0 : 0.0).normalized();
      set.add(p, particles::Kind::Wall, n, 0);
    } else {
      set.add(p, particles::Kind::Inner);
    }
  }
  const double rho = 1000.0, dt = 0.01;
  std::vector<Vec2> uStar(set.size()), wallVelocity(set.size(), Vec2::Zero());
  for (std::size_t i = 0; i < set.size(); ++i) uStar[i] = dt / rho * exactGradP(set.position[i]);
  PressureEquationSettings settings;
  settings.basis = problem.basis;
  settings.circlePoints = circlePoints;
  settings.rankineRadius = 0.5;
  settings.mlsSupport = problem.support;
  settings.rho = rho;
  particles::CellList cells;
  particles::NeighbourList neighbours;
  const double radius = (problem.support + 0.5) * dx * 1.3;
  cells.build(set.position, radius);
  neighbours.build(cells, radius);
  PressureEquation equation(settings);
  const std::vector<std::uint8_t> active(set.size(), 1);  // every boundary point touches the fluid
  equation.assemble(set, set.position, uStar, wallVelocity, neighbours, active, dx, dt);
  auto solver = linalg::makeLinearSolver({});
  solver->compute(equation.matrix());
  linalg::Vector p = linalg::Vector::Zero(static_cast<Eigen::Index>(set.size()));
  solver->solve(equation.rhs(), p);
  double sum = 0.0;
  for (std::size_t i = 0; i < set.size(); ++i)
    sum += std::pow(p[static_cast<Eigen::Index>(i)] - exactP(set.position[i]), 2);
  return std::sqrt(sum / static_cast<double>(set.size()));
}

double observedOrder(const Problem& problem, const char* label) {
  const double e1 = rmsError(problem, 0.05), e2 = rmsError(problem, 0.025), e3 = rmsError(problem, 0.0125);
  const double order = std::log2(e1 / e3) / 2.0;
  std::printf("%-28s RMS error dx=0.05: %.3e  0.025: %.3e  0.0125: %.3e  order %.2f\n", label, e1, e2, e3,
              order);
  return order;
}

}  // namespace

// Measured (seeded jitter, K = 8, R = 0.5 dx): quadratic regular 5.7e-4 / 1.5e-4 / 3.9e-5 (order 1.93),
// quadratic jittered 8.8e-3 / 5.1e-3 / 2.4e-3 (0.94); linear regular 7.0e-3 / 1.1e-2 / 1.8e-2 (-0.68: the
// linear MLS leaves an O(dx^2) interpolation error that the R^2 denominator turns into O(1)), linear
// jittered 4.9e-2 / 2.7e-2 / 2.1e-2 (0.61). This is why the quadratic basis is the default.
TEST(PressureEquationVerification, QuadraticBasisConvergesOnRegularAndJitteredClouds) {
  EXPECT_GT(observedOrder({MlsBasis::Quadratic, 0.0, 2.6}, "quadratic, regular"), 1.7);
  EXPECT_GT(observedOrder({MlsBasis::Quadratic, 0.2, 2.6}, "quadratic, jitter 0.2 dx"), 0.7);
}

TEST(PressureEquationVerification, LinearBasisStallsAndIsFarLessAccurateThanQuadratic) {
  // The published linear basis: the observed order stays below one on both clouds, and on the
  // jittered cloud the finest error is several times the quadratic basis's.
  EXPECT_LT(observedOrder({MlsBasis::Linear, 0.0, 2.1}, "linear, regular"), 1.0);
  EXPECT_LT(observedOrder({MlsBasis::Linear, 0.2, 2.1}, "linear, jitter 0.2 dx"), 1.0);
  EXPECT_GT(rmsError({MlsBasis::Linear, 0.2, 2.1}, 0.0125),
            4.0 * rmsError({MlsBasis::Quadratic, 0.2, 2.6}, 0.0125));
}
