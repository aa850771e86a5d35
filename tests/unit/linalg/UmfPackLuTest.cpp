// Unit tests of UMFPACK's LU through its C interface, and of the single-precision copy of its
// factors that applies a kept LU in GMRES (src/linalg/UmfPackLu.hpp).
#include "linalg/UmfPackLu.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "TestVectors.hpp"
#include "core/Threads.hpp"

namespace mlpgr::linalg::detail {
namespace {

/// A non-symmetric n^2 x n^2 five-point matrix whose rows are scaled by factors from 1e-3 to 1e3
/// (so that UMFPACK's row scaling R matters) and whose diagonal is 1e-5 of the others in every
/// seventh row (so that pivoting leaves the diagonal there: P differs from Q). Well conditioned
/// after the row scaling (UMFPACK's own solve is exact to 1e-15).
SparseMatrix scaledPivotingMatrix(int n) {
  std::vector<Eigen::Triplet<double>> entries;
  std::mt19937 generator(5u);
  std::uniform_real_distribution<double> exponent(-3.0, 3.0);
  const auto index = [n](int i, int k) { return i + n * k; };
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      const int row = index(i, k);
      const double scale = std::pow(10.0, exponent(generator));
      const bool weakDiagonal = row % 7 == 3;
      entries.emplace_back(row, row, scale * (weakDiagonal ? 1e-5 : 4.0));
      if (i > 0) entries.emplace_back(row, index(i - 1, k), -1.3 * scale);
      if (i < n - 1) entries.emplace_back(row, index(i + 1, k), -0.7 * scale);
      if (k > 0) entries.emplace_back(row, index(i, k - 1), -1.1 * scale);
      if (k < n - 1) entries.emplace_back(row, index(i, k + 1), -0.9 * scale);
    }
  }
  SparseMatrix A(n * n, n * n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

using testvectors::exactSolution;
using testvectors::relativeError;

// UMFPACK's own solve is backward stable (~1e-15 here). The sweeps over the single-precision copy
// solve the same system up to the rounding of the factors to float, 6e-8 relative, times the
// conditioning and pivot growth (measured: 7e-8; bound 1e-6). A row permutation used for the
// columns gives 1e4, the column permutation for the rows 0.18, no row scale 0.18 and an inverted
// one 5e6 (each tried).
TEST(UmfPackLu, CopiedFactorsSolveTheSystemToSinglePrecision) {
  const SparseMatrix A = scaledPivotingMatrix(30);
  UmfPackLu lu;
  ASSERT_TRUE(lu.analyse(A));
  ASSERT_TRUE(lu.factorise(A));
  for (double phase : {0.0, 1.3}) {
    const Vector xExact = exactSolution(A.rows(), phase);
    const Vector b = A * xExact;
    Vector direct(A.rows()), approximate(A.rows());
    ASSERT_TRUE(lu.solve(b.data(), direct.data()));
    lu.approximateSolve(b.data(), approximate.data());
    EXPECT_LT(relativeError(direct, xExact), 1e-10);
    EXPECT_LT(relativeError(approximate, xExact), 1e-6) << "phase " << phase;
    EXPECT_LT((A * approximate - b).norm() / b.norm(), 1e-6);
  }
}

// After a new factorisation (same pattern, values changed by up to 10 %) the copy must be taken
// again: sweeps over the old copy would solve the old system, about 10 % away (bound 1e-6 as above).
TEST(UmfPackLu, ARefactorisationReplacesTheCopiedFactors) {
  const SparseMatrix A = scaledPivotingMatrix(30);
  SparseMatrix B = A;
  for (Eigen::Index k = 0; k < B.nonZeros(); ++k) B.valuePtr()[k] *= 1.0 + 0.1 * std::sin(static_cast<double>(k));
  UmfPackLu lu;
  ASSERT_TRUE(lu.analyse(A));
  ASSERT_TRUE(lu.factorise(A));
  const Vector xExact = exactSolution(A.rows(), 0.4);
  Vector x(A.rows());
  const Vector bA = A * xExact;
  lu.approximateSolve(bA.data(), x.data());
  EXPECT_LT(relativeError(x, xExact), 1e-6);
  ASSERT_TRUE(lu.factorise(B));
  const Vector bB = B * xExact;
  lu.approximateSolve(bB.data(), x.data());
  EXPECT_LT(relativeError(x, xExact), 1e-6);
}

// The copy is taken with L and U side by side when the caller's OpenMP regions have two threads
// (prepareApproximateSolves after a factorisation in place), one after the other on one thread:
// either way the same entries, so the sweeps give the same answer bit for bit, within the
// single-precision bound of CopiedFactorsSolveTheSystemToSinglePrecision.
TEST(UmfPackLu, TheCopyOfTheFactorsIsTheSameOnOneThreadAndOnTwo) {
  const SparseMatrix A = scaledPivotingMatrix(30);
  const Vector b = A * exactSolution(A.rows(), 0.7);
  std::vector<Vector> answers;
  for (const int threads : {1, 2}) {
    const int before = setThreadCount(threads);
    UmfPackLu lu;
    ASSERT_TRUE(lu.analyse(A));
    ASSERT_TRUE(lu.factorise(A));
    lu.prepareApproximateSolves();
    setThreadCount(before);
    Vector x(A.rows());
    lu.approximateSolve(b.data(), x.data());
    EXPECT_LT(relativeError(x, exactSolution(A.rows(), 0.7)), 1e-6) << threads << " threads";
    answers.push_back(x);
  }
  EXPECT_EQ(answers[0], answers[1]);
}

TEST(UmfPackLu, NumericallySingularMatrixFailsTheFactorisation) {
  SparseMatrix A = scaledPivotingMatrix(6);
  for (SparseMatrix::InnerIterator entry(A, 4); entry; ++entry) entry.valueRef() = 0.0;  // a zero column
  UmfPackLu lu;
  ASSERT_TRUE(lu.analyse(A));
  EXPECT_FALSE(lu.factorise(A));
  Vector b = Vector::Ones(A.rows()), x(A.rows());
  EXPECT_FALSE(lu.solve(b.data(), x.data()));
}

}  // namespace
}  // namespace mlpgr::linalg::detail
