// PressureEquationSettings::equilibrateRows: each row of A and its B divided by the row's 2-norm,
// signed so that the diagonal is positive. The system is the same one row by row, so the reference
// is the raw assembly on the same particles: the scaled rows must be the raw ones times the reported
// factor (to round-off, 1e-14 relative), of unit norm with a positive diagonal, and both systems must
// have the same pressure (UMFPACK: within 1e-12 of the largest |p|, measured 2e-15, both solves being
// round-off of the same system). The tank has all four row kinds' sources: inner rows with a
// sloshing and spreading u*, Neumann rows on moving walls, Dirichlet rows on the surface and dry walls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <vector>

#include "../../support/TankParticles.hpp"
#include "linalg/LinearSolver.hpp"
#include "mlpgr/PressureEquation.hpp"
#include "particles/CellList.hpp"
#include "particles/FreeSurface.hpp"

using namespace mlpgr;
using namespace mlpgr::method;

namespace {

constexpr double dx = 0.025, depth = 0.5, width = 1.0, dt = 0.01;

/// A still tank with its top row of water flagged free surface, a u* that sloshes (a potential flow,
/// 1.2 m/s at the top corners) and spreads (div u* = 0.2 1/s, a source rho div u* / dt = 20 kPa/m^2)
/// and walls moving sideways at `wallSpeed` [m/s].
struct Tank {
  particles::ParticleSet set = testsupport::stillTank(width, depth, dx, 4);
  std::vector<Vec2> uStar, wallVelocity;
  particles::CellList cells;
  particles::NeighbourList neighbours;
  std::vector<std::uint8_t> active;

  Tank() {
    for (std::size_t i = 0; i < set.size(); ++i)
      if (set.kind[i] == particles::Kind::Inner && set.position[i].y() > depth - 0.5 * dx)
        set.kind[i] = particles::Kind::FreeSurface;
    uStar.assign(set.size(), Vec2::Zero());
    for (std::size_t i = 0; i < set.size(); ++i) {
      const Vec2& x = set.position[i];
      uStar[i] = 0.5 * Vec2(std::sin(M_PI * x.x() / width) * std::cosh(M_PI * x.y() / width),
                            -std::cos(M_PI * x.x() / width) * std::sinh(M_PI * x.y() / width)) +
                 Vec2(0.2 * (x.x() - 0.5 * width), 0.0);
    }
    setWallSpeed(0.0);
    const double radius = 2.6 * dx * 1.05;  // >= (mlsSupport + rankineRadius) dx
    cells.build(set.position, radius);
    neighbours.build(cells, radius);
    particles::markActive(set, set.position, neighbours, dx, 1.5, active);
  }
  void setWallSpeed(double speed) {
    wallVelocity.assign(set.size(), Vec2::Zero());
    for (std::size_t i = 0; i < set.size(); ++i)
      if (set.kind[i] == particles::Kind::Wall) wallVelocity[i] = Vec2(speed, 0.0);
  }
  PressureEquation assembled(bool equilibrate) const {
    PressureEquationSettings settings;  // the fluid solver's defaults (FluidConfig)
    settings.basis = MlsBasis::Linear;
    settings.mlsSupport = 2.1;
    settings.equilibrateRows = equilibrate;
    PressureEquation equation(settings);
    equation.assemble(set, set.position, uStar, wallVelocity, neighbours, active, dx, dt);
    return equation;
  }
};

linalg::Vector solved(const PressureEquation& equation) {
  auto solver = linalg::makeLinearSolver({});
  solver->compute(equation.matrix());
  linalg::Vector p = linalg::Vector::Zero(equation.rhs().size());
  solver->solve(equation.rhs(), p);
  return p;
}

/// Largest |B_eq - scale B_raw| relative to |B_eq|'s largest entry.
double rhsMismatch(const PressureEquation& raw, const PressureEquation& scaled) {
  double worst = 0.0;
  for (Eigen::Index i = 0; i < raw.rhs().size(); ++i)
    worst = std::max(worst, std::abs(scaled.rhs()[i] - scaled.rowScales()[static_cast<std::size_t>(i)] *
                                                           raw.rhs()[i]));
  return worst / scaled.rhs().cwiseAbs().maxCoeff();
}

}  // namespace

TEST(PressureEquationScaling, RowsAreTheRawRowsTimesTheirFactorWithUnitNormAndPositiveDiagonal) {
  const Tank tank;
  const PressureEquation raw = tank.assembled(false), scaled = tank.assembled(true);
  const linalg::SparseMatrix& a = raw.matrix().csc();
  const linalg::SparseMatrix& b = scaled.matrix().csc();
  ASSERT_EQ(a.nonZeros(), b.nonZeros());
  const Eigen::VectorXd scale = Eigen::Map<const Eigen::VectorXd>(
      scaled.rowScales().data(), static_cast<Eigen::Index>(scaled.rowScales().size()));
  const linalg::SparseMatrix expected = scale.asDiagonal() * a;
  const linalg::SparseMatrix difference = b - expected;
  EXPECT_LT(difference.coeffs().cwiseAbs().maxCoeff(), 1e-14);  // entries of order 1 now
  Eigen::VectorXd norms = Eigen::VectorXd::Zero(b.rows());
  for (Eigen::Index col = 0; col < b.outerSize(); ++col)
    for (linalg::SparseMatrix::InnerIterator it(b, col); it; ++it) norms[it.row()] += it.value() * it.value();
  EXPECT_LT((norms.cwiseSqrt().array() - 1.0).abs().maxCoeff(), 1e-14);
  EXPECT_GT(b.diagonal().minCoeff(), 0.0);
  EXPECT_TRUE(std::all_of(raw.rowScales().begin(), raw.rowScales().end(), [](double s) { return s == 1.0; }));
  EXPECT_LT(rhsMismatch(raw, scaled), 1e-14);
  // The raw rows differ in scale by orders of magnitude (inner rows of order 16/dx^2 = 6400 1/m^2,
  // Neumann rows of order 1/dx = 20 1/m, Dirichlet rows 1), which is what the scaling removes.
  const auto [smallest, largest] = std::minmax_element(scale.data(), scale.data() + scale.size(),
                                                       [](double x, double y) { return std::abs(x) < std::abs(y); });
  EXPECT_GT(std::abs(*largest) / std::abs(*smallest), 100.0);
}

TEST(PressureEquationScaling, GivesTheSamePressureAsTheRawSystem) {
  const Tank tank;
  const linalg::Vector pRaw = solved(tank.assembled(false)), pScaled = solved(tank.assembled(true));
  const double scale = pRaw.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 100.0);  // a pressure field of several hundred Pa to compare
  EXPECT_LT((pScaled - pRaw).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

TEST(PressureEquationScaling, BoundaryRightHandSideUpdatesKeepTheFactors) {
  Tank tank;
  PressureEquation raw = tank.assembled(false), scaled = tank.assembled(true);
  const linalg::Vector atRest = scaled.rhs();
  tank.setWallSpeed(0.3);  // a coupling iteration's new boundary velocity, A kept
  raw.updateBoundaryRhs(tank.set, tank.set.position, tank.uStar, tank.wallVelocity, dt);
  scaled.updateBoundaryRhs(tank.set, tank.set.position, tank.uStar, tank.wallVelocity, dt);
  EXPECT_LT(rhsMismatch(raw, scaled), 1e-14);
  // ...and the updated B is the one a fresh assembly with the moving walls gives.
  const PressureEquation fresh = tank.assembled(true);
  EXPECT_LT((fresh.rhs() - scaled.rhs()).cwiseAbs().maxCoeff(), 1e-14 * fresh.rhs().cwiseAbs().maxCoeff());
  EXPECT_GT((fresh.rhs() - atRest).cwiseAbs().maxCoeff(), 1e-3 * atRest.cwiseAbs().maxCoeff());
}

// What the scaling is for: BoomerAMG's coarse operators P^T A P add fine rows, and on the raw rows
// the Neumann rows (of order 1/dx) are lost beside the inner ones (of order 16/dx^2). On this calm
// tank GMRES/BoomerAMG to 1e-10 takes 15 iterations raw and 14 equilibrated (hypre 2.26, the same
// 16 / 14 at dx = 0.05 and 15 / 14 at 0.0125; the counts are deterministic); the gain is larger where a
// plate's rows take part (elasticGate's impact: 29 -> 16). The pressures must agree with UMFPACK's
// within 1e-9 of max |p| (measured 4e-11 and 6e-11: the tolerance 1e-10 on |b - A p| / |b|).
TEST(PressureEquationScaling, BoomerAmgConvergesInFewerIterationsToTheSamePressure) {
  if (!linalg::boomerAmgAvailable()) GTEST_SKIP() << "built without hypre (libhypre-dev)";
  const Tank tank;
  const PressureEquation raw = tank.assembled(false), scaled = tank.assembled(true);
  const linalg::Vector reference = solved(raw);
  linalg::LinearSolverConfig config;
  config.kind = linalg::SolverKind::BoomerAmg;
  config.tolerance = 1e-10;
  int iterations[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const PressureEquation& equation = k == 0 ? raw : scaled;
    auto solver = linalg::makeLinearSolver(config);
    solver->compute(equation.matrix());
    linalg::Vector p = linalg::Vector::Zero(equation.rhs().size());
    iterations[k] = solver->solve(equation.rhs(), p).iterations;
    EXPECT_LT((p - reference).cwiseAbs().maxCoeff(), 1e-9 * reference.cwiseAbs().maxCoeff()) << k;
  }
  std::printf("GMRES/BoomerAMG iterations: raw rows %d, equilibrated %d\n", iterations[0], iterations[1]);
  EXPECT_LT(iterations[1], iterations[0]);
}
