// Unit tests of UMFPACK's LU through its C interface, and of the single-precision copy of its
// factors that applies a kept LU in GMRES (src/linalg/UmfPackLu.hpp).
#include "linalg/UmfPackLu.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "TestVectors.hpp"
#include "core/Threads.hpp"
#include "linalg/TwoWaySplit.hpp"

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

/// A non-symmetric five-point matrix on an nx x nz grid (nx >> nz: a long tank), diagonally dominant.
SparseMatrix longGridMatrix(int nx, int nz) {
  std::vector<Eigen::Triplet<double>> entries;
  const auto index = [nz](int i, int k) { return k + nz * i; };
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      const int row = index(i, k);
      entries.emplace_back(row, row, 4.5);
      if (i > 0) entries.emplace_back(row, index(i - 1, k), -1.3);
      if (i < nx - 1) entries.emplace_back(row, index(i + 1, k), -0.7);
      if (k > 0) entries.emplace_back(row, index(i, k - 1), -1.1);
      if (k < nz - 1) entries.emplace_back(row, index(i, k + 1), -0.9);
    }
  SparseMatrix A(nx * nz, nx * nz);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

// The split of a 200 x 8 grid's graph: every column ordered once, the separator last, no entry of
// A linking the two halves (the property the two-thread sweeps rely on), the halves within 40-60 %
// and the separator one slice across (8 vertices). An arrow matrix (one row and column full) has no
// small separator: no split.
TEST(TwoWaySplit, SeparatesALongGridIntoTwoIndependentHalves) {
  const SparseMatrix A = longGridMatrix(200, 8);
  const auto split = twoWaySplit(A);
  ASSERT_TRUE(split.has_value());
  const auto n = static_cast<std::size_t>(A.rows());
  std::vector<int> sorted = split->order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(sorted[k], static_cast<int>(k));
  std::size_t separator = 0, first = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto part = split->part[static_cast<std::size_t>(split->order[k])];
    if (part == TwoWaySplit::Separator) ++separator;
    if (part == TwoWaySplit::First) ++first;
    if (separator > 0) {
      EXPECT_EQ(part, TwoWaySplit::Separator) << "a half's column after the separator";
    }
  }
  EXPECT_EQ(separator, 8u);
  EXPECT_GE(first, 4 * n / 10);
  EXPECT_LE(first, 6 * n / 10);
  for (int j = 0; j < A.outerSize(); ++j)
    for (SparseMatrix::InnerIterator entry(A, j); entry; ++entry) {
      const auto a = split->part[static_cast<std::size_t>(entry.row())];
      const auto b = split->part[static_cast<std::size_t>(j)];
      EXPECT_FALSE(a != TwoWaySplit::Separator && b != TwoWaySplit::Separator && a != b)
          << "entry (" << entry.row() << ", " << j << ") links the halves";
    }
  std::vector<Eigen::Triplet<double>> arrow;
  for (int k = 0; k < 100; ++k) {
    arrow.emplace_back(k, k, 200.0);
    if (k > 0) arrow.emplace_back(0, k, 1.0), arrow.emplace_back(k, 0, 1.0);
  }
  SparseMatrix B(100, 100);
  B.setFromTriplets(arrow.begin(), arrow.end());
  B.makeCompressed();
  EXPECT_FALSE(twoWaySplit(B).has_value());
}

// With splitSweepsInTwo the long grid's LU is swept in two halves on two threads: the answer is the
// one-thread answer bit for bit (each entry computed alike), and solves the system to single
// precision (bound 1e-6 as above). The square pivoting matrices are split too, and the factors are
// checked before the halves are swept apart (with UMFPACK 5.7.9 the 900-row one keeps its halves
// apart, the 3,600-row one pivots across them and is swept on one thread): either way the sweeps
// solve the system.
TEST(UmfPackLu, SweepsInTwoHalvesGiveTheOneThreadAnswer) {
  for (const int size : {0, 30, 60}) {
    const bool longGrid = size == 0;
    const SparseMatrix A = longGrid ? longGridMatrix(200, 8) : scaledPivotingMatrix(size);
    UmfPackLu lu;
    lu.splitSweepsInTwo(true);
    ASSERT_TRUE(lu.analyse(A));
    ASSERT_TRUE(lu.factorise(A));
    lu.prepareApproximateSolves();
    if (longGrid) {
      EXPECT_TRUE(lu.sweepsInTwo());
    }
    const Vector xExact = exactSolution(A.rows(), 0.9);
    const Vector b = A * xExact;
    Vector one(A.rows()), two(A.rows());
    lu.approximateSolve(b.data(), one.data(), 1);
    lu.approximateSolve(b.data(), two.data(), 2);
    EXPECT_EQ(one, two);
    EXPECT_LT(relativeError(two, xExact), 1e-6) << (longGrid ? "long grid" : "pivoting matrix") << size;
  }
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
