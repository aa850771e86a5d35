#pragma once
// Internal to linalg: UMFPACK's sparse LU (Davis 2004, multifrontal) of a square matrix held
// column-major, through UMFPACK's C interface, with its factors also copied out for fast repeated
// solves.
//
// UMFPACK factorises P (R^-1 A) Q = L U: R the row scaling (sums of |a_ij| by default), P and Q row
// and column permutations, L unit lower and U upper triangular. Its own solve walks the packed
// frontal storage of the factors; a preconditioner applied several times per step (GMRES with a
// kept LU, DirectSolvers.cpp) is served faster by plain triangular sweeps over a copy of L and U,
// both by rows, taken once per factorisation (umfpack_di_get_numeric gives U by columns; it is
// transposed once):
//   t = P R^-1 b,  L y = t (forward),  U z = y (backward),  x = Q z.
// The copy keeps the off-diagonal entries in single precision (8 bytes per entry of L and U with
// their indices, against UMFPACK's 12) next to UMFPACK's own factors; it is taken by
// prepareApproximateSolves() or on the first approximateSolve() after a factorisation, so a solver that
// factorises for every solve never pays it. An LU analysed with splitSweepsInTwo (a kept LU) has its
// columns ordered so that the factors fall into two independent halves and a small separator
// (TwoWaySplit.hpp); its sweeps then run the halves on two threads, with the same result bit for bit.
// Iterative refinement is off (Control[UMFPACK_IRSTEP] = 0):
// the callers check every residual themselves. Dimensionless: x has the units of b over those of A.
#include <string>
#include <vector>

#include "linalg/LinearSolver.hpp"

namespace mlpgr::linalg::detail {

class UmfPackLu {
 public:
  static constexpr int kControlEntries = 20;  ///< UMFPACK_CONTROL

  UmfPackLu();
  ~UmfPackLu();
  UmfPackLu(const UmfPackLu&) = delete;
  UmfPackLu& operator=(const UmfPackLu&) = delete;

  /// Symbolic analysis (ordering) of A's pattern; false when UMFPACK reports an error.
  bool analyse(const SparseMatrix& A);
  /// Numeric LU of A with the last analysis (A of the analysed pattern, compressed); false when A is
  /// numerically singular or UMFPACK reports an error.
  bool factorise(const SparseMatrix& A);

  /// x = A^-1 b by UMFPACK's solve (workspace kept between calls); b and x of size n, distinct.
  /// False without a factorisation or on an error.
  bool solve(const double* b, double* x);
  /// x ~ A^-1 b by sweeps over the single-precision copy of the factors (copied on the first call
  /// after factorise()); its error relative to solve() is of the order of cond(A) 1e-7. With
  /// `threads` >= 2 and an LU whose analysis split the matrix in two (splitSweepsInTwo), the two
  /// halves are swept side by side and the separator after (before, backwards); every entry is
  /// computed as on one thread, so the result is the same bit for bit.
  void approximateSolve(const double* b, double* x, int threads = 1);
  /// Whether later analyses order the matrix for sweeps on two threads (TwoWaySplit.hpp: a long
  /// domain's two halves independent, a small separator last), at a few per cent more fill. For an
  /// LU kept for many sweeps (GMRES with a kept LU); off by default.
  void splitSweepsInTwo(bool on) { splitOrdering_ = on; }
  /// True when the copied factors are swept in two halves (an analysis that split, factors that kept
  /// the halves apart: no pivot crossed between them).
  bool sweepsInTwo() const { return !sweepRows_[0].empty(); }
  /// Takes the copy of the factors approximateSolve() sweeps over now (no-op when taken or when there
  /// is no factorisation), e.g. on the thread that factorised. L and U are copied side by side when
  /// the calling thread's OpenMP regions have two threads or more (16,845 rows: 15 against 20 ms).
  void prepareApproximateSolves();
  /// Why the last analyse(), factorise() or solve() failed, in words ("" after a success).
  std::string failure() const;
  /// True when that failure was UMFPACK running out of memory (not a singular matrix).
  bool outOfMemory() const;

 private:
  void copyFactors();
  /// After copyFactors(): the pivots of each half that the sweeps may take on a thread of their own,
  /// when the analysis split the matrix and the factors have no entry linking the two halves.
  void planSweepsInTwo();
  /// The two halves of copyFactors(), independent: L with the permutations, U's diagonal and R (into
  /// workspace_); and U's off-diagonal entries, by rows. False when UMFPACK's read-back fails.
  bool copyLower(int entries, int& reciprocal);
  bool copyUpper(int entries);
  void freeNumeric();
  void freeSymbolic();

  double control_[kControlEntries];
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  int n_ = 0;
  int status_ = 0;  ///< UMFPACK's status of the last call (UMFPACK_OK = 0)
  std::vector<int> solveIndexWork_;  ///< umfpack_di_wsolve's Wi
  std::vector<double> solveWork_;    ///< and its W

  // The copy for approximateSolve(): the off-diagonal entries in single precision (the sweeps read
  // each once per solve: their bandwidth is the cost), the diagonal of U and R in double.
  bool factorsCopied_ = false;
  std::vector<int> lRowStart_, lColumns_;  ///< strictly lower L by rows (its diagonal is 1)
  std::vector<float> lOffDiagonal_;
  std::vector<int> uRowStart_, uColumns_;  ///< strictly upper U by rows
  std::vector<float> uRowOffDiagonal_;
  std::vector<double> uDiagonal_;
  std::vector<int> rowPivots_, columnPivots_;  ///< P[k], Q[k]: original row / column of pivot k
  std::vector<double> pivotRowScale_;          ///< the factor of b[P[k]] in t[k] (R^-1)
  std::vector<double> workspace_;

  // Sweeps in two halves (splitSweepsInTwo).
  bool splitOrdering_ = false;
  std::vector<signed char> columnPart_;  ///< TwoWaySplit::Part of each column (empty: no split)
  std::vector<int> sweepRows_[2];        ///< the pivots before separatorStart_ of each half, ascending
  int separatorStart_ = 0;               ///< pivots from here on are swept by one thread
};

}  // namespace mlpgr::linalg::detail
