// Unit tests of the sparse linear solvers on a non-symmetric 2D convection-diffusion system.
#include "linalg/LinearSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/Error.hpp"

namespace mlpgr::linalg {
namespace {

constexpr int kGrid = 50;  // 50 x 50 interior nodes = 2,500 unknowns

/// Central-difference -Laplace(u) + c . grad(u) on the unit square with homogeneous Dirichlet
/// boundaries eliminated; c = (20, 10) makes it non-symmetric, cell Peclet 0.2 keeps it an M-matrix
/// like the pressure equation. Condition number ~ 4 / (pi h)^2 ~ 1e3.
SparseMatrix convectionDiffusion(int n = kGrid) {
  const double h = 1.0 / (n + 1);
  const double cx = 20.0;
  const double cz = 10.0;
  std::vector<Eigen::Triplet<double>> entries;
  auto index = [n](int i, int k) { return i + n * k; };
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      const int row = index(i, k);
      entries.emplace_back(row, row, 4.0 / (h * h));
      if (i > 0) entries.emplace_back(row, index(i - 1, k), -1.0 / (h * h) - cx / (2 * h));
      if (i < n - 1) entries.emplace_back(row, index(i + 1, k), -1.0 / (h * h) + cx / (2 * h));
      if (k > 0) entries.emplace_back(row, index(i, k - 1), -1.0 / (h * h) - cz / (2 * h));
      if (k < n - 1) entries.emplace_back(row, index(i, k + 1), -1.0 / (h * h) + cz / (2 * h));
    }
  }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

/// A smooth, non-trivial exact solution; `phase` gives different right-hand sides.
Vector exactSolution(Eigen::Index size, double phase = 0.0) {
  Vector x(size);
  for (Eigen::Index i = 0; i < size; ++i) x(i) = 1.0 + std::sin(0.37 * static_cast<double>(i) + phase);
  return x;
}

double relativeError(const Vector& x, const Vector& reference) {
  return (x - reference).norm() / reference.norm();
}

/// Error bound of a solve: direct solvers are backward stable, so the forward error is about
/// cond(A) * eps ~ 1e3 * 1e-16 (1e-10 leaves margin for pivot growth); Krylov solvers stop at a
/// relative residual of 1e-10, so the forward error is below cond(A) * 1e-10 ~ 1e-7 (assert 1e-6).
double errorTolerance(SolverKind kind) {
  return (kind == SolverKind::UmfPack || kind == SolverKind::Klu) ? 1e-10 : 1e-6;
}

LinearSolverConfig configFor(SolverKind kind) {
  LinearSolverConfig config;
  config.kind = kind;
  config.tolerance = 1e-10;
  return config;
}

std::string kindName(const ::testing::TestParamInfo<SolverKind>& param) {
  return solverKindWords().at(static_cast<std::size_t>(param.param));
}

class EveryBackend : public ::testing::TestWithParam<SolverKind> {};

TEST_P(EveryBackend, SolvesNonSymmetricConvectionDiffusion) {
  const SparseMatrix A = convectionDiffusion();
  ASSERT_EQ(A.rows(), 2500);
  ASSERT_GT((SparseMatrix(A.transpose()) - A).norm(), 1.0);  // really non-symmetric
  const Vector xExact = exactSolution(A.rows());
  const Vector b = A * xExact;
  auto solver = makeLinearSolver(configFor(GetParam()));
  solver->compute(A);
  Vector x;
  const SolveStats stats = solver->solve(b, x);
  EXPECT_TRUE(stats.converged);
  EXPECT_GE(stats.iterations, 1);
  EXPECT_LT(relativeError(x, xExact), errorTolerance(GetParam())) << solver->name();
  // The reported residual must be the true one, recomputed here independently.
  const double trueResidual = (A * x - b).norm() / b.norm();
  EXPECT_NEAR(stats.relativeResidual, trueResidual, 1e-3 * trueResidual + 1e-300);
  EXPECT_LE(trueResidual, 1e-10);  // tolerance for Krylov; direct solvers reach ~1e-15
}

TEST_P(EveryBackend, RepeatedRightHandSidesReuseTheFactorisation) {
  const SparseMatrix A = convectionDiffusion();
  auto solver = makeLinearSolver(configFor(GetParam()));
  solver->compute(A);
  for (int k = 0; k < 3; ++k) {
    const Vector xExact = exactSolution(A.rows(), 0.9 * k);
    Vector x;
    solver->solve(A * xExact, x);
    EXPECT_LT(relativeError(x, xExact), errorTolerance(GetParam())) << "right-hand side " << k;
  }
  EXPECT_EQ(solver->analysisCount(), 1);
  EXPECT_EQ(solver->factorisationCount(), 1);  // solve() never refactorises
}

TEST_P(EveryBackend, SamePatternNewValuesSkipsTheSymbolicAnalysis) {
  const SparseMatrix A = convectionDiffusion();
  auto solver = makeLinearSolver(configFor(GetParam()));
  solver->compute(A);
  SparseMatrix B = A;
  B.diagonal() *= 1.5;  // new values, identical pattern
  solver->compute(B);
  const Vector xExact = exactSolution(B.rows());
  Vector x;
  solver->solve(B * xExact, x);
  EXPECT_LT(relativeError(x, xExact), errorTolerance(GetParam()));
  EXPECT_EQ(solver->analysisCount(), 1);
  EXPECT_EQ(solver->factorisationCount(), 2);
  // A different pattern (one entry dropped) must be analysed again.
  SparseMatrix C = A;
  C.coeffRef(0, 1) = 0.0;
  C.prune(0.0);
  solver->compute(C);
  solver->solve(C * xExact, x);
  EXPECT_LT(relativeError(x, xExact), errorTolerance(GetParam()));
  EXPECT_EQ(solver->analysisCount(), 2);
}

TEST_P(EveryBackend, ZeroRowIsReportedAsSingular) {
  SparseMatrix A = convectionDiffusion(10);
  const int zeroRow = 37;
  A.prune([zeroRow](Eigen::Index row, Eigen::Index, double) { return row != zeroRow; });
  auto solver = makeLinearSolver(configFor(GetParam()));
  try {
    solver->compute(A);
    FAIL() << solver->name() << " accepted a matrix with a zero row";
  } catch (const NumericalError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("pressure matrix is singular"), std::string::npos) << message;
  }
  Vector x;
  EXPECT_THROW(solver->solve(Vector::Ones(A.rows()), x), NumericalError);  // no stale factorisation
}

TEST_P(EveryBackend, SolveBeforeComputeThrows) {
  auto solver = makeLinearSolver(configFor(GetParam()));
  Vector x;
  EXPECT_THROW(solver->solve(Vector::Ones(4), x), NumericalError);
}

INSTANTIATE_TEST_SUITE_P(Backends, EveryBackend,
                         ::testing::Values(SolverKind::UmfPack, SolverKind::Klu, SolverKind::BiCgStab,
                                           SolverKind::Gmres),
                         kindName);

class KrylovBackend : public ::testing::TestWithParam<SolverKind> {};

TEST_P(KrylovBackend, NonConvergenceWithinMaxIterationsThrows) {
  const SparseMatrix A = convectionDiffusion();
  LinearSolverConfig config = configFor(GetParam());
  config.maxIterations = 1;
  config.tolerance = 1e-14;
  config.ilutDropTolerance = 0.1;  // a weak preconditioner: one iteration cannot reach 1e-14
  config.ilutFillFactor = 1;
  auto solver = makeLinearSolver(config);
  solver->compute(A);
  Vector x;
  try {
    solver->solve(A * exactSolution(A.rows()), x);
    FAIL() << "expected non-convergence";
  } catch (const NumericalError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("not converged after 1 iterations"), std::string::npos) << message;
    EXPECT_NE(message.find("relative residual"), std::string::npos) << message;
  }
}

TEST_P(KrylovBackend, ExactInitialGuessNeedsNoIteration) {
  const SparseMatrix A = convectionDiffusion();
  auto solver = makeLinearSolver(configFor(GetParam()));
  solver->compute(A);
  const Vector xExact = exactSolution(A.rows());
  Vector x = xExact;
  const SolveStats stats = solver->solve(A * xExact, x);
  // |A x_exact - b| / |b| is rounding only (~1e-16), far below the 1e-10 tolerance.
  EXPECT_EQ(stats.iterations, 0);
  EXPECT_TRUE(stats.converged);
  EXPECT_LT(relativeError(x, xExact), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Krylov, KrylovBackend, ::testing::Values(SolverKind::BiCgStab, SolverKind::Gmres),
                         kindName);

TEST(SolverKindWords, RoundTrip) {
  const std::vector<std::string> expected = {"UMFPACK", "KLU", "BiCGSTAB", "GMRES"};
  EXPECT_EQ(solverKindWords(), expected);
  for (const auto& word : solverKindWords()) {
    const SolverKind kind = solverKindFromWord(word);
    EXPECT_EQ(solverKindWords().at(static_cast<std::size_t>(kind)), word);
  }
  EXPECT_EQ(solverKindFromWord("KLU"), SolverKind::Klu);
  EXPECT_EQ(solverKindFromWord("GMRES"), SolverKind::Gmres);
}

TEST(SolverKindWords, UnknownWordListsTheChoices) {
  try {
    solverKindFromWord("CG");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "unknown linear solver 'CG'; valid choices: UMFPACK, KLU, BiCGSTAB, GMRES");
  }
}

TEST(LinearSolverConfig, InvalidSettingsAreInputErrors) {
  LinearSolverConfig config;
  config.kind = SolverKind::Gmres;
  config.maxIterations = 0;
  EXPECT_THROW(makeLinearSolver(config), InputError);
  config.maxIterations = 10;
  config.tolerance = 0.0;
  EXPECT_THROW(makeLinearSolver(config), InputError);
}

}  // namespace
}  // namespace mlpgr::linalg
