// Unit tests of the sparse linear solvers on a non-symmetric 2D convection-diffusion system.
#include "linalg/LinearSolver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "linalg/AssembledMatrix.hpp"
#include "linalg/SolverBackends.hpp"
#include "TestVectors.hpp"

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

using testvectors::exactSolution;
using testvectors::relativeError;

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

/// The message of the NumericalError that solving A x = b from x = 0 must throw; a test failure and
/// "" when the solve returns.
std::string solveErrorOf(LinearSolver& solver, const Vector& b) {
  Vector x;
  try {
    solver.solve(b, x);
  } catch (const NumericalError& error) {
    return error.what();
  }
  ADD_FAILURE() << solver.name() << ": expected NumericalError";
  return "";
}

/// A solve with SolveTarget relTol 0.01 from a guess whose relative residual is r0 (about 1e-4, as a
/// coupling re-solve after the plate moved): it must stop with a residual at most 0.01 r0 (the
/// target), above the tolerance 1e-10 and in fewer iterations than the solve to the tolerance from
/// the same guess, which must reach 1e-10 as before (the target changes nothing when not asked for).
void expectStopsAtRelTol(LinearSolver& solver, const SparseMatrix& A) {
  const Vector xExact = exactSolution(A.rows());
  const Vector b = A * xExact;
  const Vector guess = xExact + 1e-4 * exactSolution(A.rows(), 2.0);
  const double r0 = (A * guess - b).norm() / b.norm();
  ASSERT_GT(r0, 1e-6);
  Vector full = guess;
  const SolveStats toTolerance = solver.solve(b, full);
  EXPECT_LE(toTolerance.relativeResidual, 1e-10);
  Vector partial = guess;
  const SolveStats toTarget = solver.solve(b, partial, SolveTarget{0.01});
  EXPECT_TRUE(toTarget.converged);
  EXPECT_LE(toTarget.relativeResidual, 0.01 * r0);
  EXPECT_GT(toTarget.relativeResidual, 1e-10) << "stopped at the tolerance, not at relTol";
  EXPECT_GE(toTarget.iterations, 1);
  EXPECT_LT(toTarget.iterations, toTolerance.iterations);
  EXPECT_NEAR(toTarget.relativeResidual, (A * partial - b).norm() / b.norm(),
              1e-3 * toTarget.relativeResidual);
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

/// A with entry (row, from) moved to (row, to) (value -1, small against the diagonal 4 / h^2 ~ 1e4):
/// the same size and number of non-zeros, a different pattern.
SparseMatrix withEntryMoved(const SparseMatrix& A, int row, int from, int to) {
  SparseMatrix B = A;
  B.coeffRef(row, from) = 0.0;
  B.prune(0.0);
  B.coeffRef(row, to) = -1.0;
  B.makeCompressed();
  return B;
}

// A pattern change that keeps the size and the number of non-zeros must still be seen: first one that
// keeps every row's length (entry moved within row 0), then one that moves an entry from row 0 to row 1
// (column 1 loses one, column 3 gains one). Each must be analysed again and solved correctly.
TEST_P(EveryBackend, PatternChangeWithTheSameSizesIsAnalysedAgain) {
  const SparseMatrix A = convectionDiffusion();
  const SparseMatrix sameRowLengths = withEntryMoved(A, 0, 1, 2);
  SparseMatrix otherRowLengths = A;
  otherRowLengths.coeffRef(0, 1) = 0.0;
  otherRowLengths.prune(0.0);
  otherRowLengths.coeffRef(1, 3) = -1.0;
  otherRowLengths.makeCompressed();
  ASSERT_EQ(sameRowLengths.nonZeros(), A.nonZeros());
  ASSERT_EQ(otherRowLengths.nonZeros(), A.nonZeros());
  auto solver = makeLinearSolver(configFor(GetParam()));
  const Vector xExact = exactSolution(A.rows());
  int expectedAnalyses = 0;
  for (const SparseMatrix* M : std::vector<const SparseMatrix*>{&A, &sameRowLengths, &otherRowLengths, &A}) {
    solver->compute(*M);
    ++expectedAnalyses;
    EXPECT_EQ(solver->analysisCount(), expectedAnalyses) << solver->name();
    Vector x;
    solver->solve(*M * xExact, x);
    EXPECT_LT(relativeError(x, xExact), errorTolerance(GetParam()))
        << solver->name() << " matrix " << expectedAnalyses;
  }
}

/// The convection-diffusion matrix with its row 37 emptied: singular.
SparseMatrix withZeroRow() {
  SparseMatrix A = convectionDiffusion(10);
  A.prune([](Eigen::Index row, Eigen::Index, double) { return row != 37; });
  return A;
}

/// The message of the error that compute(A) must throw ("" and a test failure if it does not).
std::string computeError(LinearSolver& solver, const SparseMatrix& A) {
  try {
    solver.compute(A);
  } catch (const NumericalError& error) {
    return error.what();
  }
  ADD_FAILURE() << solver.name() << " accepted a singular matrix";
  return "";
}

TEST_P(EveryBackend, ZeroRowIsReportedAsSingular) {
  const SparseMatrix A = withZeroRow();
  auto solver = makeLinearSolver(configFor(GetParam()));
  const std::string message = computeError(*solver, A);
  EXPECT_NE(message.find("pressure matrix is singular"), std::string::npos) << message;
  Vector x;
  EXPECT_THROW(solver->solve(Vector::Ones(A.rows()), x), NumericalError);  // no stale factorisation
}

TEST_P(EveryBackend, SolveBeforeComputeThrows) {
  auto solver = makeLinearSolver(configFor(GetParam()));
  Vector x;
  EXPECT_THROW(solver->solve(Vector::Ones(4), x), NumericalError);
}

/// The backends of this build: BoomerAMG only when CMake found hypre.
std::vector<SolverKind> availableKinds(std::vector<SolverKind> kinds) {
  if (boomerAmgAvailable()) kinds.push_back(SolverKind::BoomerAmg);
  return kinds;
}

INSTANTIATE_TEST_SUITE_P(Backends, EveryBackend,
                         ::testing::ValuesIn(availableKinds({SolverKind::UmfPack, SolverKind::Klu,
                                                             SolverKind::BiCgStab, SolverKind::Gmres})),
                         kindName);

class DirectBackend : public ::testing::TestWithParam<SolverKind> {};

// Row 12 made an exact copy of row 11: structurally non-singular (the pattern has a full matching), but
// rank-deficient. The LU either reports a zero pivot or, if round-off leaves a tiny one, the solve
// cannot reproduce a right-hand side outside the range (its residual is O(1), far above 1e-6); either
// way the error must say the matrix is singular, and no solution may be returned silently.
TEST_P(DirectBackend, RankDeficientMatrixIsReportedAsSingular) {
  SparseMatrix A = convectionDiffusion(10);
  SparseMatrix rows = A.transpose();  // column j of the transpose is row j
  Eigen::SparseMatrix<double> copy = rows;
  copy.col(12) = rows.col(11);
  A = copy.transpose();
  A.makeCompressed();
  Vector b = Vector::Ones(A.rows());
  b(12) = 2.0;  // rows 11 and 12 now demand different values of the same combination
  auto solver = makeLinearSolver(configFor(GetParam()));
  try {
    solver->compute(A);
    Vector x;
    solver->solve(b, x);
    FAIL() << solver->name() << " returned a solution of a rank-deficient system";
  } catch (const NumericalError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("pressure matrix is singular"), std::string::npos) << message;
  }
}

// The error of a failed LU names its cause: a zero row is a singular matrix (UMFPACK's
// UMFPACK_WARNING_singular_matrix, KLU's KLU_SINGULAR), not, say, a lack of memory.
TEST_P(DirectBackend, AFailedFactorisationSaysWhy) {
  auto solver = makeLinearSolver(configFor(GetParam()));
  const std::string message = computeError(*solver, withZeroRow());
  EXPECT_NE(message.find("LU factorisation failed: the matrix is singular"), std::string::npos) << message;
  EXPECT_EQ(message.find("memory"), std::string::npos) << message;
}

/// The direct solver of `kind` keeping its LU for up to `reuse` later compute() calls.
LinearSolverConfig reuseConfig(SolverKind kind, int reuse, int iterations = 5) {
  LinearSolverConfig config = configFor(kind);
  config.reuseFactorisation = reuse;
  config.reuseIterations = iterations;
  // GMRES to a relative residual of 1e-12: with cond(A) ~ 1e3 its solution is within ~1e-9
  // (relative) of the exact one, so it must match a fresh LU solve to 1e-8.
  config.tolerance = 1e-12;
  return config;
}

/// A with every stored value scaled by 1 + amplitude * u, u uniform in [-1, 1] (fixed seed): a
/// matrix drifting the way the pressure matrix of a moving particle cloud does.
SparseMatrix perturbed(const SparseMatrix& A, double amplitude, unsigned seed) {
  SparseMatrix B = A;
  B.makeCompressed();
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (Eigen::Index k = 0; k < B.nonZeros(); ++k) B.valuePtr()[k] *= 1.0 + amplitude * uniform(generator);
  return B;
}

/// The solution of A x = b by a fresh LU (no reuse): the reference of the reuse tests.
Vector freshDirectSolution(SolverKind kind, const SparseMatrix& A, const Vector& b) {
  auto solver = makeLinearSolver(configFor(kind));
  solver->compute(A);
  Vector x;
  solver->solve(b, x);
  return x;
}

// Slowly drifting matrices (values scaled by 1 + 1e-4 k random per entry, k = 1..6, then one with
// an entry moved: a changed pattern of the same size), two right-hand sides per compute() as in the
// NSCP coupling, each warm-started from the previous solution: every GMRES solve with the kept LU
// must match a fresh LU solve to 1e-8 (reuseConfig), and one factorisation must serve them all
// (reuseFactorisation 10 > 7 later compute() calls). With cond(A) ~ 1e3 a drift of 1e-4 k gives
// GMRES 4-6 iterations from the O(1) residual of a new right-hand side to 1e-12 (reuseIterations 8
// leaves room; a drift of 1e-3 k needs 6-9 and refactorises, which the abrupt-change test covers).
TEST_P(DirectBackend, ReusedFactorisationMatchesAFreshDirectSolve) {
  const SparseMatrix A = convectionDiffusion();
  std::vector<SparseMatrix> sequence;
  for (int k = 0; k <= 6; ++k) sequence.push_back(perturbed(A, 1e-4 * k, 17u + static_cast<unsigned>(k)));
  sequence.push_back(withEntryMoved(sequence.back(), 0, 1, 2));
  ASSERT_FALSE(detail::SparsityPattern::hash(sequence.back()) == detail::SparsityPattern::hash(A));
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 10, 8));
  Vector x;
  int computes = 0;
  std::vector<int> iterations;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    const SparseMatrix& M = sequence[k];
    solver->compute(M);
    ++computes;
    for (int rhs = 0; rhs < 2; ++rhs) {
      const Vector b = M * exactSolution(M.rows(), 0.1 * static_cast<double>(k) + 0.5 * rhs);
      const SolveStats stats = solver->solve(b, x);
      EXPECT_TRUE(stats.converged);
      EXPECT_LE(stats.relativeResidual, 1e-12) << "matrix " << k << " rhs " << rhs;
      EXPECT_NEAR(stats.relativeResidual, (M * x - b).norm() / b.norm(),
                  1e-3 * stats.relativeResidual + 1e-30);
      EXPECT_LT(relativeError(x, freshDirectSolution(GetParam(), M, b)), 1e-8) << "matrix " << k;
      if (k > 0) {
        EXPECT_GE(stats.iterations, 1) << "a kept LU must iterate on a changed matrix";
      }
      iterations.push_back(stats.iterations);
    }
  }
  EXPECT_EQ(solver->factorisationCount(), 1)
      << "computes " << computes << ", iterations " << ::testing::PrintToString(iterations);
  EXPECT_EQ(solver->analysisCount(), 1);  // the moved entry was never factorised, so never analysed
  EXPECT_EQ(solver->name(), solverKindWords().at(static_cast<std::size_t>(GetParam())));
}

// A direct solve is exact whatever the target; the GMRES of a kept LU (on a matrix 1e-4 from the
// factorised one, as in the test above) stops at the target.
TEST_P(DirectBackend, RelTolStopsTheGmresOfAKeptLuAndNotADirectSolve) {
  const SparseMatrix A = convectionDiffusion();
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 10, 8));
  solver->compute(A);
  const Vector xExact = exactSolution(A.rows());
  Vector x = xExact + 1e-4 * exactSolution(A.rows(), 2.0);
  const SolveStats direct = solver->solve(A * xExact, x, SolveTarget{0.01});
  EXPECT_EQ(direct.iterations, 1);
  EXPECT_LE(direct.relativeResidual, 1e-13);
  const SparseMatrix M = perturbed(A, 1e-4, 5u);
  solver->compute(M);
  expectStopsAtRelTol(*solver, M);
  EXPECT_EQ(solver->factorisationCount(), 1);
}

// reuseFactorisation 2: an LU serves the compute() that made it and at most 2 more, so 7 compute()
// calls of nearly the same matrix need factorisations at calls 1, 4 and 7.
/// Seven compute() and solve() calls of nearly the same matrix (20 x 20 grid, values 1e-4 apart), each
/// answer within `bound` of a fresh LU; the set-up count after each (checked against what the logs
/// print, SolveStats::factorisations).
std::vector<int> setUpCountsOverSevenComputes(LinearSolver& solver, double bound, Vector& x) {
  const SparseMatrix A = convectionDiffusion(20);
  std::vector<int> counts;
  for (int k = 0; k < 7; ++k) {
    const SparseMatrix M = perturbed(A, 1e-4, 5u + static_cast<unsigned>(k));
    solver.compute(M);
    const Vector b = M * exactSolution(M.rows(), 0.3 * k);
    const SolveStats stats = solver.solve(b, x);
    EXPECT_LT(relativeError(x, freshDirectSolution(SolverKind::UmfPack, M, b)), bound);
    EXPECT_EQ(stats.factorisations, solver.factorisationCount());
    counts.push_back(solver.factorisationCount());
  }
  return counts;
}

TEST_P(DirectBackend, AFactorisationServesAtMostReuseFactorisationLaterComputes) {
  LinearSolverConfig config = reuseConfig(GetParam(), 2);
  config.backgroundFactorisation = false;
  auto solver = makeLinearSolver(config);
  Vector x;
  EXPECT_EQ(setUpCountsOverSevenComputes(*solver, 1e-8, x), (std::vector<int>{1, 1, 1, 2, 2, 2, 3}));
}

// A renewal that a write would drop soon is skipped (KeptSetUp::renewalWouldNotPay): with a write
// announced after the 6th compute, the LU due at the 4th (reuseFactorisation 2) serves on to the
// 6th; after startAfresh() the 7th factorises its own matrix. Each answer still within 1e-8 of a
// fresh LU (GMRES to 1e-12). With the write further off than 5 computes, the renewals are as
// without it (1 1 1 2 2 2, and the 7th after startAfresh()).
TEST_P(DirectBackend, ARenewalThatTheNextWriteWouldDropIsSkipped) {
  for (const long long writeAfter : {6LL, 12LL}) {
    LinearSolverConfig config = reuseConfig(GetParam(), 2);
    config.backgroundFactorisation = false;
    auto solver = makeLinearSolver(config);
    const SparseMatrix A = convectionDiffusion(20);
    std::vector<int> counts;
    Vector x;
    for (int k = 1; k <= 7; ++k) {
      const SparseMatrix M = perturbed(A, 1e-4, 5u + static_cast<unsigned>(k));
      solver->expectStartAfresh(k <= 6 ? writeAfter - k + 1 : 25);
      solver->compute(M);
      const Vector b = M * exactSolution(M.rows(), 0.3 * k);
      solver->solve(b, x);
      EXPECT_LT(relativeError(x, freshDirectSolution(SolverKind::UmfPack, M, b)), 1e-8);
      counts.push_back(solver->factorisationCount());
      if (k == 6) solver->startAfresh();
    }
    const std::vector<int> expected =
        writeAfter == 6 ? std::vector<int>{1, 1, 1, 1, 1, 1, 2} : std::vector<int>{1, 1, 1, 2, 2, 2, 3};
    EXPECT_EQ(counts, expected) << "write after compute " << writeAfter;
  }
}

// The rule itself: a set-up due for renewal (by age or by iterations) serves on only when the write
// is at most 5 computes away (0: not known) and its last solve took at most halfway between
// reuseIterations (5) and the iteration limit (10): 7 iterations, not 8.
TEST(KeptSetUp, ServesOnPastItsRenewalOnlyJustBeforeAWrite) {
  LinearSolverConfig config;
  config.reuseFactorisation = 2;
  config.reuseIterations = 5;
  detail::KeptSetUp kept(config);
  kept.made(10);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(kept.mayServe(10));
    kept.serve();
    kept.laggedSolveTook(3);
  }
  EXPECT_FALSE(kept.mayServe(10));  // served reuseFactorisation later matrices
  for (const long long computes : {1LL, 5LL}) {
    kept.freshStartIn(computes);
    EXPECT_TRUE(kept.mayServe(10)) << computes;
    EXPECT_FALSE(kept.mayServe(11)) << "another size";
  }
  for (const long long computes : {0LL, 6LL}) {
    kept.freshStartIn(computes);
    EXPECT_FALSE(kept.mayServe(10)) << computes;
  }
  kept.freshStartIn(3);
  kept.laggedSolveTook(7);
  EXPECT_TRUE(kept.mayServe(10));
  kept.laggedSolveTook(8);
  EXPECT_FALSE(kept.mayServe(10));
}

// backgroundFactorisation (the default): the compute() whose LU is due (the 4th and the 7th) is
// still solved with the kept one while its own matrix is factorised on another thread; that LU is
// counted and serves from the next compute(): factorisations counted at calls 1 and 5, each answer
// to 1e-8 of a fresh LU (the solve of call 4 is a GMRES one with the LU of call 1). Meanwhile this
// thread's OpenMP regions run on one thread fewer (that core is the factorisation's), and the count
// is restored when the LU is adopted, or when the solver goes.
TEST_P(DirectBackend, ABackgroundFactorisationServesFromTheNextCompute) {
  const int threads = threadCount();
  {
    auto solver = makeLinearSolver(reuseConfig(GetParam(), 2));
    Vector x;
    EXPECT_EQ(setUpCountsOverSevenComputes(*solver, 1e-8, x), (std::vector<int>{1, 1, 1, 1, 2, 2, 2}));
    EXPECT_EQ(threadCount(), std::max(1, threads - 1));  // the 7th call's factorisation is running
  }
  EXPECT_EQ(threadCount(), threads);
}

// A singular matrix met by a background factorisation: GMRES with the kept LU cannot reach the
// tolerance (row 37 is zero, b is not), so solve() waits for that factorisation, which reports the
// singular matrix exactly as without reuse; a solve after that error must not return a stale solution.
TEST_P(DirectBackend, ABackgroundFactorisationOfASingularMatrixIsReported) {
  const int threads = threadCount();
  const SparseMatrix good = convectionDiffusion(10);
  SparseMatrix zeroRow = good;
  zeroRow.prune([](Eigen::Index row, Eigen::Index, double) { return row != 37; });
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 1));
  const Vector b = Vector::Ones(good.rows());
  Vector x;
  solver->compute(good);
  solver->solve(b, x);
  const SparseMatrix near = perturbed(good, 1e-6, 2u);
  solver->compute(near);  // served by the kept LU, which is then due
  solver->solve(b, x);
  try {
    solver->compute(zeroRow);  // factorised in the background
    solver->solve(b, x);
    FAIL() << solver->name() << " returned a solution of a singular system";
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("pressure matrix is singular"), std::string::npos) << error.what();
  }
  EXPECT_THROW(solver->solve(b, x), NumericalError);
  EXPECT_EQ(threadCount(), threads);
}

// startAfresh() (every write) while a background factorisation runs: it is waited for and dropped,
// and the next compute() factorises its own matrix and solves it directly (1 iteration), as the first
// step of a restarted run does.
TEST_P(DirectBackend, StartAfreshDropsARunningBackgroundFactorisation) {
  const int threads = threadCount();
  const SparseMatrix A = convectionDiffusion(20);
  const SparseMatrix near = perturbed(A, 1e-6, 3u);
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 1));
  Vector x;
  solver->compute(A);
  solver->solve(A * exactSolution(A.rows()), x);
  solver->compute(near);
  solver->solve(near * exactSolution(A.rows()), x);
  solver->compute(near);  // starts the background factorisation
  solver->startAfresh();
  EXPECT_EQ(threadCount(), threads);
  solver->compute(near);
  const Vector b = near * exactSolution(A.rows(), 1.0);
  const SolveStats stats = solver->solve(b, x);
  EXPECT_EQ(stats.iterations, 1);
  EXPECT_EQ(solver->factorisationCount(), 3);  // the dropped one included
  EXPECT_LT(relativeError(x, freshDirectSolution(GetParam(), near, b)), 1e-8);
}

// An abrupt change (diagonal times 10: A_old^-1 A is far from the identity) makes GMRES with the kept
// LU either exceed reuseIterations (then the next compute() factorises) or miss the tolerance within
// max(2 reuseIterations, 10) iterations (then solve() factorises at once). Either way the answer must
// match a fresh LU solve to 1e-8, and after the next compute() of the new matrix the solver must be on
// a factorisation of it: 2 factorisations in all, and a 1-iteration solve.
/// compute(A) and a solve, then compute(B), B = A with its diagonal times 10, and a solve: the kept
/// set-up is still counted once after compute(B); the solve either needs more than reuseIterations
/// or set the solver up afresh, and matches a fresh LU of B to `bound`. Returns B.
SparseMatrix expectAnAbruptChangeIsSolved(LinearSolver& solver, int reuseIterations, double bound, Vector& x) {
  const SparseMatrix A = convectionDiffusion();
  solver.compute(A);
  solver.solve(A * exactSolution(A.rows()), x);
  SparseMatrix B = A;
  B.diagonal() *= 10.0;
  solver.compute(B);
  EXPECT_EQ(solver.factorisationCount(), 1);  // kept: nothing says yet that it will not do
  const Vector b = B * exactSolution(B.rows(), 1.0);
  const SolveStats abrupt = solver.solve(b, x);
  EXPECT_TRUE(abrupt.iterations > reuseIterations || solver.factorisationCount() == 2)
      << abrupt.iterations << " iterations, " << solver.factorisationCount() << " set-ups";
  EXPECT_LT(relativeError(x, freshDirectSolution(SolverKind::UmfPack, B, b)), bound);
  return B;
}

/// startAfresh() (called at every write, so that a restart solves alike) drops the kept set-up and
/// the pattern: the next compute() of a nearly equal matrix, which would have kept it, makes a new
/// set-up and a new analysis, as a new solver's first compute() does.
void expectStartAfreshRenewsTheSetUp(LinearSolver& solver) {
  const SparseMatrix A = convectionDiffusion(20);
  Vector x;
  solver.compute(A);
  solver.solve(A * exactSolution(A.rows()), x);
  const SparseMatrix near = perturbed(A, 1e-6, 3u);
  solver.compute(near);
  solver.solve(near * exactSolution(A.rows()), x);
  EXPECT_EQ(solver.factorisationCount(), 1);  // kept, without startAfresh()
  solver.startAfresh();
  solver.compute(near);
  const Vector b = near * exactSolution(A.rows(), 1.0);
  solver.solve(b, x);
  EXPECT_EQ(solver.factorisationCount(), 2);
  EXPECT_EQ(solver.analysisCount(), 2);
  EXPECT_LT(relativeError(x, freshDirectSolution(SolverKind::UmfPack, near, b)), 1e-6);
}

TEST_P(DirectBackend, StartAfreshDropsTheKeptFactorisation) {
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 10, 8));
  expectStartAfreshRenewsTheSetUp(*solver);
}

TEST_P(DirectBackend, AbruptlyDifferentMatrixMakesTheSolverRefactorise) {
  const int reuseIterations = 2;
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 10, reuseIterations));
  Vector x;
  const SparseMatrix B = expectAnAbruptChangeIsSolved(*solver, reuseIterations, 1e-8, x);
  solver->compute(B);
  const Vector b2 = B * exactSolution(B.rows(), 2.0);
  const SolveStats next = solver->solve(b2, x);
  EXPECT_EQ(solver->factorisationCount(), 2);
  // B's own LU, kept: UMFPACK's single-precision copy of it cuts the residual by ~1e-7 per GMRES
  // step, so two steps reach the 1e-12 of reuseConfig (KLU's double-precision LU: one). A stale LU
  // (A's) would need more than reuseIterations.
  EXPECT_LE(next.iterations, GetParam() == SolverKind::UmfPack ? 2 : 1);
  EXPECT_LT(relativeError(x, freshDirectSolution(GetParam(), B, b2)), 1e-8);
}

// A singular NEW matrix while an LU of a good one is kept: GMRES cannot reach the tolerance (the
// right-hand side is outside the range), so solve() factorises the new matrix, which must report it
// exactly as without reuse; a solve after that error must not return a stale solution either.
TEST_P(DirectBackend, SingularNewMatrixWithAKeptFactorisationIsReported) {
  const SparseMatrix good = convectionDiffusion(10);
  SparseMatrix zeroRow = good;
  zeroRow.prune([](Eigen::Index row, Eigen::Index, double) { return row != 37; });
  SparseMatrix rows = good.transpose();
  Eigen::SparseMatrix<double> copy = rows;
  copy.col(12) = rows.col(11);
  SparseMatrix rankDeficient = copy.transpose();
  rankDeficient.makeCompressed();
  Vector b = Vector::Ones(good.rows());
  b(12) = 2.0;  // outside the range of the rank-deficient matrix (rows 11 and 12 are equal)
  for (const SparseMatrix* singular : {&zeroRow, &rankDeficient}) {
    auto solver = makeLinearSolver(reuseConfig(GetParam(), 10));
    solver->compute(good);
    Vector x;
    solver->solve(b, x);
    try {
      solver->compute(*singular);
      solver->solve(b, x);
      FAIL() << solver->name() << " returned a solution of a singular system";
    } catch (const NumericalError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("pressure matrix is singular"), std::string::npos) << message;
    }
    EXPECT_THROW(solver->solve(b, x), NumericalError);
  }
}

// The original singular tests with reuse on: the first compute() always factorises, so the same
// errors must come (from compute() or from the residual of the first solve).
TEST_P(DirectBackend, SingularFirstMatrixIsReportedWithReuseOn) {
  SparseMatrix zeroRow = convectionDiffusion(10);
  zeroRow.prune([](Eigen::Index row, Eigen::Index, double) { return row != 37; });
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 10));
  EXPECT_THROW(solver->compute(zeroRow), NumericalError);
  Vector x;
  EXPECT_THROW(solver->solve(Vector::Ones(zeroRow.rows()), x), NumericalError);
}

INSTANTIATE_TEST_SUITE_P(Direct, DirectBackend, ::testing::Values(SolverKind::UmfPack, SolverKind::Klu),
                         kindName);

// reuseFactorisation keeps a set-up (an LU, an AMG hierarchy): with an ILUT Krylov solver it is an
// InputError naming the key and the solvers it applies to.
TEST(LinearSolverConfig, ReuseFactorisationWithAnIterativeSolverIsAnInputError) {
  for (SolverKind kind : {SolverKind::BiCgStab, SolverKind::Gmres}) {
    LinearSolverConfig config = configFor(kind);
    config.reuseFactorisation = 3;
    try {
      makeLinearSolver(config);
      FAIL() << "expected InputError for " << solverKindWords().at(static_cast<std::size_t>(kind));
    } catch (const InputError& error) {
      const std::string expected =
          "reuseFactorisation applies to UMFPACK, KLU and BoomerAMG only, not to " +
          solverKindWords().at(static_cast<std::size_t>(kind));
      EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
    }
  }
}

TEST(LinearSolverConfig, NegativeReuseSettingsAreInputErrors) {
  LinearSolverConfig config = configFor(SolverKind::UmfPack);
  config.reuseFactorisation = -1;
  try {
    makeLinearSolver(config);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "reuseFactorisation must be >= 0, got -1");
  }
  config.reuseFactorisation = 5;
  config.reuseIterations = 0;
  EXPECT_THROW(makeLinearSolver(config), InputError);
  config.reuseIterations = 1;
  EXPECT_NO_THROW(makeLinearSolver(config));
  config.kind = SolverKind::Klu;
  EXPECT_NO_THROW(makeLinearSolver(config));
}

class KrylovBackend : public ::testing::TestWithParam<SolverKind> {};

TEST_P(KrylovBackend, NonConvergenceWithinMaxIterationsThrows) {
  const SparseMatrix A = convectionDiffusion();
  LinearSolverConfig config = configFor(GetParam());
  config.maxIterations = 1;
  config.tolerance = 1e-14;
  config.ilutDropTolerance = 0.1;  // a weak ILUT (BoomerAMG ignores it): one iteration cannot reach 1e-14
  config.ilutFillFactor = 1;
  auto solver = makeLinearSolver(config);
  solver->compute(A);
  const std::string message = solveErrorOf(*solver, A * exactSolution(A.rows()));
  EXPECT_NE(message.find("not converged after 1 iterations"), std::string::npos) << message;
  EXPECT_NE(message.find("relative residual"), std::string::npos) << message;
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

TEST_P(KrylovBackend, RelTolStopsAtAFractionOfTheInitialResidual) {
  const SparseMatrix A = convectionDiffusion();
  auto solver = makeLinearSolver(configFor(GetParam()));
  solver->compute(A);
  expectStopsAtRelTol(*solver, A);
}

INSTANTIATE_TEST_SUITE_P(Krylov, KrylovBackend,
                         ::testing::ValuesIn(availableKinds({SolverKind::BiCgStab, SolverKind::Gmres})),
                         kindName);

/// The pressure matrix's Dirichlet rows: the top row of nodes (the "free surface") becomes identity
/// rows p = 0, as PressureEquation writes them, in the convection-diffusion matrix.
SparseMatrix withDirichletTopRow(const SparseMatrix& A, int n) {
  SparseMatrix B = A;
  const int firstTop = n * (n - 1);
  B.prune([firstTop](Eigen::Index row, Eigen::Index, double) { return row < firstTop; });
  for (int row = firstTop; row < n * n; ++row) B.coeffRef(row, row) = 1.0;
  B.makeCompressed();
  return B;
}

LinearSolverConfig boomerAmgConfig() { return configFor(SolverKind::BoomerAmg); }

/// GMRES iterations of one BoomerAMG solve of the n x n convection-diffusion system from x = 0.
int coldIterations(int n) {
  const SparseMatrix A = convectionDiffusion(n);
  auto solver = makeLinearSolver(boomerAmgConfig());
  solver->compute(A);
  Vector x;
  return solver->solve(A * exactSolution(A.rows()), x).iterations;
}

class BoomerAmg : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!boomerAmgAvailable()) GTEST_SKIP() << "built without hypre (libhypre-dev)";
  }
};

TEST_F(BoomerAmg, WarmStartNeedsFewerIterations) {
  const SparseMatrix A = convectionDiffusion();
  const Vector xExact = exactSolution(A.rows());
  const Vector b = A * xExact;
  auto solver = makeLinearSolver(boomerAmgConfig());
  solver->compute(A);
  Vector cold;
  const int coldCount = solver->solve(b, cold).iterations;
  // A guess 1e-6 (relative) from the solution: GMRES has to reduce the residual by ~1e-4 instead of
  // 1e-10, so it must need strictly fewer iterations (the previous step's pressure is such a guess).
  Vector warm = xExact + 1e-6 * exactSolution(A.rows(), 2.0);
  const SolveStats stats = solver->solve(b, warm);
  EXPECT_TRUE(stats.converged);
  EXPECT_GE(stats.iterations, 1);
  EXPECT_LT(stats.iterations, coldCount);
  EXPECT_LT(relativeError(warm, xExact), 1e-6);
}

// smoother symGaussSeidel: a forward and a backward sweep each way is the stronger smoother, so the
// same solve to the tolerance takes fewer GMRES iterations, and reaches the same answer.
TEST_F(BoomerAmg, SymmetricGaussSeidelSmootherNeedsFewerIterations) {
  const SparseMatrix A = convectionDiffusion();
  const Vector xExact = exactSolution(A.rows());
  std::vector<int> iterations;
  for (const AmgSmoother smoother : {AmgSmoother::GaussSeidel, AmgSmoother::SymGaussSeidel}) {
    LinearSolverConfig config = boomerAmgConfig();
    config.amgSmoother = smoother;
    auto solver = makeLinearSolver(config);
    solver->compute(A);
    Vector x;
    const SolveStats stats = solver->solve(A * xExact, x);
    EXPECT_TRUE(stats.converged);
    EXPECT_LT(relativeError(x, xExact), errorTolerance(SolverKind::BoomerAmg));
    iterations.push_back(stats.iterations);
  }
  EXPECT_LT(iterations[1], iterations[0])
      << "GaussSeidel " << iterations[0] << ", symGaussSeidel " << iterations[1];
}

TEST_F(BoomerAmg, RepeatedSolvesAfterOneComputeGiveTheSameIterations) {
  const SparseMatrix A = convectionDiffusion();
  auto solver = makeLinearSolver(boomerAmgConfig());
  solver->compute(A);
  std::vector<int> iterations;
  for (int k = 0; k < 4; ++k) {
    const Vector xExact = exactSolution(A.rows(), 0.9 * k);
    Vector x;
    const SolveStats stats = solver->solve(A * xExact, x);
    EXPECT_LT(relativeError(x, xExact), 1e-6) << "right-hand side " << k;
    iterations.push_back(stats.iterations);
  }
  // The same hierarchy serves every solve: similar right-hand sides need about the same work (a
  // set-up corrupted by a previous solve would show up here as divergence or many more iterations).
  const auto [fewest, most] = std::minmax_element(iterations.begin(), iterations.end());
  EXPECT_LE(*most, *fewest + 3);
  EXPECT_EQ(solver->factorisationCount(), 1);
}

TEST_F(BoomerAmg, IterationsBarelyGrowWithTheGridSize) {
  // Multigrid's point: the iteration count is about independent of the mesh (ILUT's grows as 1/h).
  // 16 times the unknowns may cost at most twice the iterations plus two.
  const int small = coldIterations(40);
  const int large = coldIterations(160);
  EXPECT_LE(large, 2 * small + 2) << small << " iterations at 40 x 40, " << large << " at 160 x 160";
}

TEST_F(BoomerAmg, ZeroDiagonalIsReportedBeforeTheSetUp) {
  // A zero diagonal in a non-zero row need not be singular, but the AMG smoothers divide by it.
  SparseMatrix A = convectionDiffusion(10);
  A.coeffRef(5, 5) = 0.0;  // stays a stored entry
  auto solver = makeLinearSolver(boomerAmgConfig());
  try {
    solver->compute(A);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("GMRES/BoomerAMG: zero diagonal in row 5"), std::string::npos)
        << error.what();
  }
}

TEST(BoomerAmgAvailability, WithoutHypreTheErrorNamesThePackage) {
  if (boomerAmgAvailable()) {
    EXPECT_NO_THROW(makeLinearSolver(boomerAmgConfig()));
    return;
  }
  try {
    makeLinearSolver(boomerAmgConfig());
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("libhypre-dev"), std::string::npos) << error.what();
  }
}

TEST(SolverKindWords, RoundTrip) {
  // BoomerAMG is listed in every build (without hypre it is an InputError when used, below).
  const std::vector<std::string> expected = {"UMFPACK", "KLU", "BiCGSTAB", "GMRES", "BoomerAMG"};
  EXPECT_EQ(solverKindWords(), expected);
  for (const auto& word : solverKindWords()) {
    const SolverKind kind = solverKindFromWord(word);
    EXPECT_EQ(solverKindWords().at(static_cast<std::size_t>(kind)), word);
  }
  EXPECT_EQ(solverKindFromWord("KLU"), SolverKind::Klu);
  EXPECT_EQ(solverKindFromWord("GMRES"), SolverKind::Gmres);
  EXPECT_EQ(solverKindFromWord("BoomerAMG"), SolverKind::BoomerAmg);
}

TEST(SolverKindWords, UnknownWordListsTheChoices) {
  try {
    solverKindFromWord("CG");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "unknown linear solver 'CG'; valid choices: UMFPACK, KLU, BiCGSTAB, GMRES, BoomerAMG");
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

// The fingerprint that replaced the copy of the index arrays: it must tell apart patterns of equal
// size and non-zeros (an entry moved within a row, to another column), and must not depend
// on the values.
TEST(SparsityPatternFingerprint, SeesPatternChangesOfTheSameSizeButNotValueChanges) {
  const SparseMatrix A = convectionDiffusion(20);
  detail::SparsityPattern pattern;
  EXPECT_FALSE(pattern.matches(A));  // nothing assigned yet
  pattern.assign(A);
  EXPECT_TRUE(pattern.matches(A));
  SparseMatrix scaled = A * 3.0;
  scaled.makeCompressed();
  EXPECT_TRUE(pattern.matches(scaled));
  const SparseMatrix movedInRow = withEntryMoved(A, 0, 1, 5);
  const SparseMatrix movedLastRow = withEntryMoved(A, 399, 398, 390);
  SparseMatrix otherColumn = A;  // (0, 1) moved to (2, 0): column 1 loses an entry, column 0 gains one
  otherColumn.coeffRef(0, 1) = 0.0;
  otherColumn.prune(0.0);
  otherColumn.coeffRef(2, 0) = -1.0;
  otherColumn.makeCompressed();
  for (const SparseMatrix* other :
       std::vector<const SparseMatrix*>{&movedInRow, &movedLastRow, &otherColumn}) {
    ASSERT_EQ(other->nonZeros(), A.nonZeros());
    EXPECT_FALSE(pattern.matches(*other));
    EXPECT_NE(detail::SparsityPattern::hash(*other), detail::SparsityPattern::hash(A));
  }
  pattern.clear();
  EXPECT_FALSE(pattern.matches(A));
}

TEST(SparsityPatternFingerprint, UncompressedMatrixNeverMatches) {
  SparseMatrix A = convectionDiffusion(5);
  detail::SparsityPattern pattern;
  pattern.assign(A);
  A.coeffRef(0, 24) = 1.0;  // inserting leaves A uncompressed
  ASSERT_FALSE(A.isCompressed());
  EXPECT_FALSE(pattern.matches(A));
}

// ---- AssembledMatrix: the rows written once, read in place (hypre) or as columns (the others) ----

/// A assembled as PressureEquation does it: row r into a slot of `slack` more entries than it needs
/// (unused slot entries filled with garbage), its entries in reverse column order (diagonal last,
/// so finishRows() has to move it), rows written in reverse order.
void assembleRows(const SparseMatrix& A, AssembledMatrix& out, int slack = 3) {
  const SparseMatrix rowMajorTransposed = A.transpose();  // column r holds row r of A
  const auto n = static_cast<std::size_t>(A.rows());
  out.beginRows(n, [&](std::size_t r) {
    return static_cast<std::size_t>(rowMajorTransposed.outerIndexPtr()[r + 1] -
                                    rowMajorTransposed.outerIndexPtr()[r] + slack);
  });
  for (std::size_t r = n; r-- > 0;) {
    int* column = out.rowColumns(r);
    double* value = out.rowValues(r);
    int count = 0;
    const int begin = rowMajorTransposed.outerIndexPtr()[r];
    const int end = rowMajorTransposed.outerIndexPtr()[r + 1];
    for (int k = end - 1; k >= begin; --k) {
      column[count] = rowMajorTransposed.innerIndexPtr()[k];
      value[count++] = rowMajorTransposed.valuePtr()[k];
    }
    for (int k = 0; k < slack; ++k) {
      column[count + k] = -7;
      value[count + k] = 1e300;
    }
    out.setRowSize(r, count);
  }
  out.finishRows();
}

/// The column-major form must be exactly Eigen's own compressed matrix (same arrays, bit for bit),
/// whatever the order of the entries within the rows: the direct solvers then see the matrix they saw
/// before the rows were kept (UMFPACK and KLU results unchanged).
TEST(AssembledMatrix, ColumnsAreExactlyEigensCompressedMatrix) {
  const SparseMatrix A = withDirichletTopRow(convectionDiffusion(20), 20);
  AssembledMatrix M;
  assembleRows(A, M);
  ASSERT_EQ(M.rows(), A.rows());
  ASSERT_EQ(M.nonZeros(), A.nonZeros());
  const SparseMatrix& C = M.csc();
  ASSERT_TRUE(C.isCompressed());
  ASSERT_EQ(C.nonZeros(), A.nonZeros());
  EXPECT_TRUE(std::equal(A.outerIndexPtr(), A.outerIndexPtr() + A.cols() + 1, C.outerIndexPtr()));
  EXPECT_TRUE(std::equal(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros(), C.innerIndexPtr()));
  EXPECT_TRUE(std::equal(A.valuePtr(), A.valuePtr() + A.nonZeros(), C.valuePtr()));
}

TEST(AssembledMatrix, RowsAreCompactWithTheDiagonalFirst) {
  const SparseMatrix A = convectionDiffusion(6);
  AssembledMatrix M;
  assembleRows(A, M);
  const CsrView rows = M.csr();
  ASSERT_EQ(rows.rows, 36);
  ASSERT_EQ(rows.nonZeros(), A.nonZeros());
  for (int r = 0; r < rows.rows; ++r) {
    ASSERT_EQ(rows.rowStart[r + 1] - rows.rowStart[r], M.rowSize(static_cast<std::size_t>(r)));
    EXPECT_EQ(rows.columns[rows.rowStart[r]], r) << "row " << r;
    for (int k = rows.rowStart[r]; k < rows.rowStart[r + 1]; ++k)
      EXPECT_EQ(rows.values[k], A.coeff(r, rows.columns[k])) << "row " << r << " entry " << k;
  }
}

TEST(AssembledMatrix, ANewAssemblyOfTheSameSizeKeepsTheStorage) {
  const SparseMatrix A = convectionDiffusion(10);
  AssembledMatrix M;
  assembleRows(A, M);
  const SparseMatrix& first = M.csc();
  const double* rowValues = M.csr().values;
  const double* columnValues = first.valuePtr();
  SparseMatrix B = A;
  B.diagonal() *= 2.0;
  assembleRows(B, M);
  EXPECT_EQ(M.csr().values, rowValues);
  const SparseMatrix& second = M.csc();
  EXPECT_EQ(second.valuePtr(), columnValues);
  EXPECT_EQ(second.coeff(3, 3), B.coeff(3, 3));  // rebuilt after the new assembly, not the stale one
}

TEST(AssembledMatrix, TooManyEntriesForIntIndicesIsANumericalError) {
  AssembledMatrix M;
  EXPECT_THROW(M.beginRows(3, [](std::size_t) { return std::size_t{1} << 30; }), NumericalError);
}

/// Every backend solves the assembled matrix as it solves the same matrix column-major; the direct
/// ones bit for bit (the same column-major arrays reach UMFPACK and KLU).
TEST_P(EveryBackend, AssembledMatrixSolvesLikeTheColumnMajorOne) {
  const SparseMatrix A = withDirichletTopRow(convectionDiffusion(), kGrid);
  Vector b = A * exactSolution(A.rows());
  b.tail(kGrid).setZero();
  AssembledMatrix M;
  assembleRows(A, M);
  auto columnMajor = makeLinearSolver(configFor(GetParam()));
  columnMajor->compute(A);
  Vector reference;
  columnMajor->solve(b, reference);
  auto assembled = makeLinearSolver(configFor(GetParam()));
  assembled->compute(M);
  Vector x;
  const SolveStats stats = assembled->solve(b, x);
  EXPECT_TRUE(stats.converged);
  if (GetParam() == SolverKind::UmfPack || GetParam() == SolverKind::Klu) {
    EXPECT_EQ(x, reference);
  } else {
    // Both at relative residual 1e-10 with cond(A) ~ 1e3: they differ by at most ~1e-7.
    EXPECT_LT(relativeError(x, reference), 1e-6);
  }
}

// A kept LU serving assembled matrices: GMRES multiplies with the compressed rows in place (their
// entries in written order, the diagonal first, not in column order), so it must reach the same
// answers as the column-major path (to 1e-8 of a fresh LU, the reuse tests' bound) with one
// factorisation for the drifting sequence; then an abrupt change, where the fallback factorisation
// needs the column-major form built from those rows, and a singular matrix reported as without reuse.
TEST_P(DirectBackend, AKeptFactorisationServesAssembledMatricesThroughTheirRows) {
  const SparseMatrix A = convectionDiffusion();
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 10, 8));
  AssembledMatrix M;
  Vector x;
  for (int k = 0; k <= 6; ++k) {
    const SparseMatrix drifted = perturbed(A, 1e-4 * k, 31u + static_cast<unsigned>(k));
    assembleRows(drifted, M);
    solver->compute(M);
    const Vector b = drifted * exactSolution(drifted.rows(), 0.1 * k);
    const SolveStats stats = solver->solve(b, x);
    EXPECT_TRUE(stats.converged);
    // The solver's residual sums the rows in written order, this one in column order: they agree to
    // 1e-3 relative or, near round-off, to 1e-16 of |b| (a few eps over rows of 5 entries).
    EXPECT_NEAR(stats.relativeResidual, (drifted * x - b).norm() / b.norm(), 1e-3 * stats.relativeResidual + 1e-16);
    EXPECT_LT(relativeError(x, freshDirectSolution(GetParam(), drifted, b)), 1e-8) << "matrix " << k;
    if (k > 0) {
      EXPECT_GE(stats.iterations, 1) << "a kept LU must iterate on a changed matrix";
    }
  }
  EXPECT_EQ(solver->factorisationCount(), 1);

  SparseMatrix abrupt = A;
  abrupt.diagonal() *= 10.0;
  assembleRows(abrupt, M);
  solver->compute(M);
  const Vector b = abrupt * exactSolution(abrupt.rows(), 1.0);
  solver->solve(b, x);
  EXPECT_LT(relativeError(x, freshDirectSolution(GetParam(), abrupt, b)), 1e-8);

  SparseMatrix zeroRow = A;
  zeroRow.prune([](Eigen::Index row, Eigen::Index, double) { return row != 37; });
  auto kept = makeLinearSolver(reuseConfig(GetParam(), 10));
  kept->compute(A);
  kept->solve(Vector::Ones(A.rows()), x);
  assembleRows(zeroRow, M);
  try {
    kept->compute(M);
    kept->solve(Vector::Ones(A.rows()), x);
    FAIL() << kept->name() << " returned a solution of a singular system";
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find("pressure matrix is singular"), std::string::npos) << error.what();
  }
}

// The same through assembled rows (the fluid solver's path): the factorisation started by a compute()
// of assembled rows works on a copy of their column-major form, since the rows are assembled anew
// before the LU is adopted (here: overwritten by the next matrix at once).
TEST_P(DirectBackend, ABackgroundFactorisationOfAssembledRowsWorksOnACopy) {
  const SparseMatrix A = convectionDiffusion(20);
  auto solver = makeLinearSolver(reuseConfig(GetParam(), 1));
  AssembledMatrix M;
  Vector x;
  std::vector<bool> inBackground;  // what the log says of each step
  for (int k = 0; k < 6; ++k) {
    const SparseMatrix drifted = perturbed(A, 1e-4, 41u + static_cast<unsigned>(k));
    assembleRows(drifted, M);
    solver->compute(M);
    const Vector b = drifted * exactSolution(drifted.rows(), 0.2 * k);
    const SolveStats stats = solver->solve(b, x);
    EXPECT_TRUE(stats.converged);
    inBackground.push_back(stats.factorisingInBackground);
    EXPECT_LT(relativeError(x, freshDirectSolution(GetParam(), drifted, b)), 1e-8) << "matrix " << k;
    assembleRows(A, M);  // the caller's rows change under a running factorisation
  }
  EXPECT_EQ(solver->factorisationCount(), 3);  // calls 1, 3 (adopted at 4) and 5 (adopted at 6)
  EXPECT_EQ(inBackground, (std::vector<bool>{false, false, true, false, true, false}));
}

// ---- BoomerAMG with either Krylov method ----

LinearSolverConfig amgConfig(AmgKrylov krylov) {
  LinearSolverConfig config = configFor(SolverKind::BoomerAmg);
  config.amgKrylov = krylov;
  return config;
}

/// BoomerAMG keeping its hierarchy for `reuse` later computes, rebuilt after a solve above `iterations`.
LinearSolverConfig amgReuseConfig(AmgKrylov krylov, int reuse, int iterations) {
  LinearSolverConfig config = amgConfig(krylov);
  config.reuseFactorisation = reuse;
  config.reuseIterations = iterations;
  return config;
}

std::string krylovName(const ::testing::TestParamInfo<AmgKrylov>& param) {
  return amgKrylovWords().at(static_cast<std::size_t>(param.param));
}

class AmgKrylovMethod : public ::testing::TestWithParam<AmgKrylov> {
 protected:
  void SetUp() override {
    if (!boomerAmgAvailable()) GTEST_SKIP() << "built without hypre (libhypre-dev)";
  }
};

TEST_P(AmgKrylovMethod, MatchesTheDirectSolverOnAPressureLikeSystem) {
  const SparseMatrix A = withDirichletTopRow(convectionDiffusion(), kGrid);
  Vector b = A * exactSolution(A.rows());
  b.tail(kGrid).setZero();  // p = 0 on the Dirichlet rows
  auto lu = makeLinearSolver(configFor(SolverKind::UmfPack));
  lu->compute(A);
  Vector reference;
  lu->solve(b, reference);
  AssembledMatrix M;
  assembleRows(A, M);
  auto amg = makeLinearSolver(amgConfig(GetParam()));
  amg->compute(M);
  Vector x;
  const SolveStats stats = amg->solve(b, x);
  EXPECT_TRUE(stats.converged);
  EXPECT_LE(stats.relativeResidual, 1e-10);
  // Residual 1e-10 and cond(A) ~ 1e3 bound the difference to the LU solution by ~1e-7.
  EXPECT_LT(relativeError(x, reference), 1e-6);
  EXPECT_LT(x.tail(kGrid).cwiseAbs().maxCoeff(), 1e-9 * reference.cwiseAbs().maxCoeff());
}

// hypre reads the assembled rows in place (no copy): its set-up and solves must leave them as
// they were, and a second assembly into the same storage must be seen (values and pattern).
TEST_P(AmgKrylovMethod, UsesTheAssembledRowsInPlaceAndLeavesThemUnchanged) {
  const SparseMatrix A = convectionDiffusion();
  AssembledMatrix M;
  assembleRows(A, M);
  const CsrView rows = M.csr();
  const std::vector<int> start(rows.rowStart, rows.rowStart + rows.rows + 1);
  const std::vector<int> columns(rows.columns, rows.columns + rows.nonZeros());
  const std::vector<double> values(rows.values, rows.values + rows.nonZeros());
  auto solver = makeLinearSolver(amgConfig(GetParam()));
  solver->compute(M);
  for (int k = 0; k < 2; ++k) {
    const Vector xExact = exactSolution(A.rows(), 0.7 * k);
    Vector x;
    solver->solve(A * xExact, x);
    EXPECT_LT(relativeError(x, xExact), 1e-6) << "right-hand side " << k;
  }
  EXPECT_TRUE(std::equal(start.begin(), start.end(), rows.rowStart));
  EXPECT_TRUE(std::equal(columns.begin(), columns.end(), rows.columns));
  EXPECT_TRUE(std::equal(values.begin(), values.end(), rows.values));
  // New values in the same storage: solved with the new matrix, no new analysis.
  SparseMatrix B = A;
  B.diagonal() *= 1.5;
  assembleRows(B, M);
  solver->compute(M);
  const Vector xExact = exactSolution(B.rows());
  Vector x;
  solver->solve(B * xExact, x);
  EXPECT_LT(relativeError(x, xExact), 1e-6);
  EXPECT_EQ(solver->analysisCount(), 1);
  // A moved entry (same sizes) is a new pattern.
  assembleRows(withEntryMoved(B, 0, 1, 2), M);
  solver->compute(M);
  EXPECT_EQ(solver->analysisCount(), 2);
}

TEST_P(AmgKrylovMethod, NameSaysKrylovAndPreconditioner) {
  const std::string expected = GetParam() == AmgKrylov::Gmres ? "GMRES/BoomerAMG" : "BiCGSTAB/BoomerAMG";
  EXPECT_EQ(makeLinearSolver(amgConfig(GetParam()))->name(), expected);
}

TEST_P(AmgKrylovMethod, ZeroDiagonalOfAnAssembledMatrixIsReported) {
  SparseMatrix A = convectionDiffusion(10);
  A.coeffRef(5, 5) = 0.0;  // stays a stored entry
  AssembledMatrix M;
  assembleRows(A, M);
  auto solver = makeLinearSolver(amgConfig(GetParam()));
  try {
    solver->compute(M);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& error) {
    EXPECT_NE(std::string(error.what()).find(solver->name() + ": zero diagonal in row 5"), std::string::npos)
        << error.what();
  }
}

// reuseFactorisation with BoomerAMG: the hierarchy of the first matrix serves the later ones of a
// drifting sequence (values 1e-4 k apart, then one entry moved: another pattern), assembled as
// compressed rows. Each solve must still solve ITS matrix: the Krylov method and the finest level's
// smoother read the new rows, so the answer must match a fresh LU of that matrix to 1e-6 (the
// tolerance 1e-10 at cond(A) ~ 1e3), with one set-up for all and no more than reuseIterations each
// (the fresh hierarchy needs about 10 here).
TEST_P(AmgKrylovMethod, AKeptHierarchyServesADriftingSequenceOfMatrices) {
  const SparseMatrix A = convectionDiffusion();
  std::vector<SparseMatrix> sequence;
  for (int k = 0; k <= 6; ++k) sequence.push_back(perturbed(A, 1e-4 * k, 41u + static_cast<unsigned>(k)));
  sequence.push_back(withEntryMoved(sequence.back(), 5, 6, 7));
  const LinearSolverConfig config = amgReuseConfig(GetParam(), 10, 40);
  auto solver = makeLinearSolver(config);
  AssembledMatrix M;
  Vector x;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    assembleRows(sequence[k], M);
    solver->compute(M);
    for (int rhs = 0; rhs < 2; ++rhs) {  // two solves per compute, as the coupling iterations
      const Vector b = sequence[k] * exactSolution(A.rows(), 0.1 * static_cast<double>(k) + 0.5 * rhs);
      const SolveStats stats = solver->solve(b, x);
      EXPECT_TRUE(stats.converged);
      EXPECT_LE((sequence[k] * x - b).norm() / b.norm(), 1.01e-10) << "matrix " << k;
      EXPECT_LT(relativeError(x, freshDirectSolution(SolverKind::UmfPack, sequence[k], b)), 1e-6) << "matrix " << k;
      EXPECT_LE(stats.iterations, config.reuseIterations) << "matrix " << k;
      EXPECT_EQ(stats.factorisations, 1) << "matrix " << k;
    }
  }
  EXPECT_EQ(solver->factorisationCount(), 1);
}

// reuseFactorisation 2: a hierarchy serves the compute() that built it and at most 2 more, so 7
// compute() calls need set-ups at calls 1, 4 and 7; a matrix of another size always gets its own.
TEST_P(AmgKrylovMethod, AHierarchyServesAtMostReuseFactorisationLaterComputes) {
  auto solver = makeLinearSolver(amgReuseConfig(GetParam(), 2, 40));
  Vector x;
  EXPECT_EQ(setUpCountsOverSevenComputes(*solver, 1e-6, x), (std::vector<int>{1, 1, 1, 2, 2, 2, 3}));
  const SparseMatrix larger = convectionDiffusion(24);
  solver->compute(larger);
  const Vector b = larger * exactSolution(larger.rows());
  solver->solve(b, x);
  EXPECT_EQ(solver->factorisationCount(), 4);
  EXPECT_LT(relativeError(x, freshDirectSolution(SolverKind::UmfPack, larger, b)), 1e-6);
}

TEST_P(AmgKrylovMethod, StartAfreshDropsTheKeptHierarchy) {
  auto solver = makeLinearSolver(amgReuseConfig(GetParam(), 10, 40));
  expectStartAfreshRenewsTheSetUp(*solver);
}

// An abrupt change (the diagonal times 10) with a kept hierarchy and reuseIterations 2: the solve
// either needs more than 2 iterations (the next compute() builds afresh) or misses the tolerance
// within the lagged limit of 10 (solve() builds at once and starts again). Either way it solves the
// new matrix, and after the next compute() the solver is on a hierarchy of it: 2 set-ups in all.
TEST_P(AmgKrylovMethod, AnAbruptlyDifferentMatrixGetsAFreshHierarchy) {
  auto solver = makeLinearSolver(amgReuseConfig(GetParam(), 10, 2));
  Vector x;
  const SparseMatrix B = expectAnAbruptChangeIsSolved(*solver, 2, 1e-6, x);
  solver->compute(B);
  solver->solve(B * exactSolution(B.rows(), 2.0), x);
  EXPECT_EQ(solver->factorisationCount(), 2);
}

INSTANTIATE_TEST_SUITE_P(Krylov, AmgKrylovMethod, ::testing::Values(AmgKrylov::Gmres, AmgKrylov::BiCgStab),
                         krylovName);

TEST(AmgKrylovWords, RoundTripAndUnknownWord) {
  EXPECT_EQ(amgKrylovWords(), (std::vector<std::string>{"GMRES", "BiCGSTAB"}));
  EXPECT_EQ(amgKrylovFromWord("GMRES"), AmgKrylov::Gmres);
  EXPECT_EQ(amgKrylovFromWord("BiCGSTAB"), AmgKrylov::BiCgStab);
  try {
    amgKrylovFromWord("CG");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "unknown Krylov method 'CG' for BoomerAMG; valid choices: GMRES, BiCGSTAB");
  }
}

// krylovSolver is BoomerAMG's setting: BiCGSTAB with another solver is an InputError with the
// dictionary's words (GMRES, the default, goes with any solver).
TEST(LinearSolverConfig, KrylovSolverBiCgStabWithoutBoomerAmgIsAnInputError) {
  LinearSolverConfig config;
  config.kind = SolverKind::Klu;
  config.amgKrylov = AmgKrylov::BiCgStab;
  EXPECT_EQ(amgKrylovProblem(config),
            "krylovSolver BiCGSTAB is the Krylov method of pressureSolver BoomerAMG only, not of KLU (set "
            "krylovSolver GMRES)");
  try {
    makeLinearSolver(config);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), amgKrylovProblem(config));
  }
  config.amgKrylov = AmgKrylov::Gmres;
  EXPECT_EQ(amgKrylovProblem(config), "");
  config.kind = SolverKind::BoomerAmg;
  config.amgKrylov = AmgKrylov::BiCgStab;
  EXPECT_EQ(amgKrylovProblem(config), "");
}

// A diagonal of 1e-300 passes the zero-diagonal check, but the Gauss-Seidel sweeps divide by it and
// the V-cycles overflow: the iterate goes non-finite. hypre's GMRES does not notice (it ran all 1000
// iterations before passes were cut at its restart length); the solve must stop after one restart
// cycle (gmresRestart 50) with the iterate named as the cause.
TEST_F(BoomerAmg, NonFiniteIterateStopsTheSolveWithinOneRestartCycle) {
  SparseMatrix A = convectionDiffusion(20);
  A.coeffRef(5, 5) = 1e-300;
  LinearSolverConfig config = boomerAmgConfig();
  ASSERT_EQ(config.maxIterations, 1000);
  ASSERT_EQ(config.gmresRestart, 50);
  auto solver = makeLinearSolver(config);
  solver->compute(A);
  const std::string message = solveErrorOf(*solver, A * exactSolution(A.rows()));
  ASSERT_NE(message.find("the iterate is not finite after "), std::string::npos) << message;
  const int iterations = std::stoi(message.substr(message.find(" after ") + 7));
  EXPECT_GE(iterations, 1) << message;
  EXPECT_LE(iterations, config.gmresRestart) << message;
}

// A NaN in b gives a NaN relative residual, and "NaN > tolerance" is false: the Krylov backends once
// returned "converged" after 0 iterations with x = 0 (measured). They must throw instead.
TEST(KrylovNonFiniteInput, NaNInTheRightHandSideIsAnErrorNotAConvergedSolve) {
  const SparseMatrix A = convectionDiffusion(20);
  const auto kinds = availableKinds({SolverKind::BiCgStab, SolverKind::Gmres, SolverKind::BoomerAmg});
  for (const SolverKind kind : kinds) {
    auto solver = makeLinearSolver(configFor(kind));
    solver->compute(A);
    Vector b = A * exactSolution(A.rows());
    b[3] = std::nan("");
    const std::string message = solveErrorOf(*solver, b);
    EXPECT_NE(message.find("the right-hand side or the guess is not finite"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace mlpgr::linalg
