#pragma once
// Internal to linalg: the concrete backends behind makeLinearSolver() and the helpers they share.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "linalg/AssembledMatrix.hpp"
#include "linalg/LinearSolver.hpp"

namespace mlpgr::linalg::detail {

/// Direct LU solvers; they use config.reuseFactorisation, reuseIterations and tolerance only.
std::unique_ptr<LinearSolver> makeUmfPackSolver(const LinearSolverConfig& config);
std::unique_ptr<LinearSolver> makeKluSolver(const LinearSolverConfig& config);
std::unique_ptr<LinearSolver> makeBiCgStabSolver(const LinearSolverConfig& config);
std::unique_ptr<LinearSolver> makeGmresSolver(const LinearSolverConfig& config);
/// hypre GMRES or BiCGSTAB (config.amgKrylov) preconditioned by BoomerAMG (HypreSolver.cpp);
/// InputError when built without hypre.
std::unique_ptr<LinearSolver> makeBoomerAmgSolver(const LinearSolverConfig& config);

/// When a set-up kept under reuseFactorisation (a numeric LU, an AMG hierarchy) may serve the next
/// compute(): one exists, it was made for a matrix of that size, it has served fewer than
/// reuseFactorisation later calls, and no solve with it since needed more than reuseIterations
/// (nor did startAfresh() ask for a new one); or it is due for renewal but a write comes too soon
/// for a renewal to pay (renewalWouldNotPay(); backends told by expectStartAfresh(): the direct
/// solvers). A solve with a kept set-up may take at most max(2 reuseIterations, 10) iterations
/// before the backend makes a fresh one.
class KeptSetUp {
 public:
  explicit KeptSetUp(const LinearSolverConfig& config)
      : reuse_(config.reuseFactorisation),
        reuseIterations_(config.reuseIterations),
        laggedIterationLimit_(std::max(2 * config.reuseIterations, 10)) {}

  bool mayServe(Eigen::Index rows) const {
    if (!(reuse_ > 0 && valid_ && rows == rows_)) return false;
    return (age_ < reuse_ && !renewNext_) || renewalWouldNotPay();
  }
  /// The set-up serves one more compute() than its own.
  void serve() { ++age_; }
  /// startAfresh() comes after `computes` more compute() calls, the next one included (0: unknown).
  void freshStartIn(long long computes) { computesToFreshStart_ = std::max(0LL, computes); }
  /// The set-up is being replaced (and is unusable until made()).
  void discard() {
    valid_ = false;
    lastIterations_ = 0;
  }
  /// A new set-up of a rows x rows matrix was made.
  void made(Eigen::Index rows) {
    valid_ = true;
    rows_ = rows;
    age_ = 0;
    renewNext_ = false;
  }
  /// The next compute() makes a new set-up whatever it is given.
  void renewNext() { renewNext_ = true; }
  /// A solve with the kept set-up converged in `iterations`: too many make the next compute() renew it.
  void laggedSolveTook(int iterations) {
    lastIterations_ = iterations;
    if (iterations > reuseIterations_) renewNext_ = true;
  }
  /// True when a set-up of a rows x rows matrix exists (whether or not it may serve the next one).
  bool holds(Eigen::Index rows) const { return valid_ && rows == rows_; }
  /// True when the set-up serves a later matrix than the one it was made for.
  bool lagging() const { return age_ > 0; }
  int laggedIterationLimit() const { return laggedIterationLimit_; }

 private:
  /// A set-up due for renewal serves on when startAfresh() (a write) would drop its successor after
  /// at most kRenewalPaysAfter - 1 more matrices, and its last solve was still well inside the
  /// iteration limit (halfway between reuseIterations and the limit). A renewal costs about one
  /// numeric LU; one with a fresh LU saves about reuseIterations - 2 iterations a step, so it pays
  /// only over several steps: on the solitary-wave template (2 threads) a renewal cost 40-50 ms of
  /// wall time, each iteration 1.3 ms, and renewals due 3 steps before a write cost 160 ms over
  /// those steps against 134 ms without (README "Speed"). Deterministic: the count comes from the
  /// write schedule, which a restarted run shares.
  bool renewalWouldNotPay() const {
    constexpr long long kRenewalPaysAfter = 5;
    return computesToFreshStart_ > 0 && computesToFreshStart_ <= kRenewalPaysAfter &&
           2 * lastIterations_ <= reuseIterations_ + laggedIterationLimit_;
  }

  int reuse_;                 ///< compute() calls a set-up may serve after its own (0: none)
  int reuseIterations_;       ///< more iterations than this: renew at the next compute()
  int laggedIterationLimit_;  ///< iterations of a lagged solve before a fresh set-up
  bool valid_ = false;
  bool renewNext_ = false;
  int age_ = 0;  ///< compute() calls served since the set-up was made
  int lastIterations_ = 0;  ///< of the last solve with the kept set-up
  /// compute() calls until startAfresh(), the next one included (0: unknown)
  long long computesToFreshStart_ = 0;
  Eigen::Index rows_ = 0;
};

/// |A x - b| / |b|, or |A x - b| when b = 0 (dimensionless / units of b).
double relativeResidual(const SparseMatrix& A, const Vector& x, const Vector& b);
double relativeResidual(const CsrView& A, const Vector& x, const Vector& b);

/// Throws NumericalError unless A is square and non-empty.
void requireSquare(const SparseMatrix& A, const std::string& solverName);

/// Throws NumericalError unless compute() succeeded and b has A's size.
void requireComputed(const SparseMatrix* A, const Vector& b, const std::string& solverName);
/// The same for a backend that keeps no SparseMatrix: `computed` after a successful compute() of a
/// matrix of `rows` rows.
void requireComputed(bool computed, Eigen::Index rows, const Vector& b, const std::string& solverName);

/// "<solver>: <what> after N iterations (maxIterations M), relative residual r > tolerance t".
NumericalError krylovNotConverged(const std::string& solverName, const LinearSolverConfig& config,
                                  const SolveStats& stats, const std::string& what);

/// The relative residual a solve from a guess of relative residual `initial` stops at:
/// max(tolerance, target.relTol * initial) (SolveTarget).
inline double stoppingResidual(double tolerance, const SolveTarget& target, double initial) {
  return std::max(tolerance, target.relTol * initial);
}

/// The restart loop of the Krylov backends, judged on the true residual: runs
/// `pass(remaining, residual, stop, x)` (one pass of the method from the guess x with at most
/// `remaining` iterations, given the current relative residual and the one to stop at; returns the
/// iterations it took, 0 when it sees nothing left to do) until |A x - b| / |b| <= stop or
/// config.maxIterations are used; stop = stoppingResidual(config.tolerance, target, initial residual).
/// Throws krylovNotConverged() when b, the guess or an iterate is not finite or stop is not reached.
/// Matrix: SparseMatrix or CsrView.
template <class Matrix, class Pass>
SolveStats iterateToTolerance(const Matrix& A, const Vector& b, Vector& x, const LinearSolverConfig& config,
                              const SolveTarget& target, const std::string& solverName, Pass&& pass) {
  SolveStats stats;
  stats.relativeResidual = relativeResidual(A, x, b);
  if (!std::isfinite(stats.relativeResidual))  // else NaN > stop is false: "converged" with x untouched
    throw krylovNotConverged(solverName, config, stats, "the right-hand side or the guess is not finite");
  LinearSolverConfig stopping = config;  // what the messages quote
  stopping.tolerance = stoppingResidual(config.tolerance, target, stats.relativeResidual);
  const double stop = stopping.tolerance;
  while (stats.relativeResidual > stop && stats.iterations < config.maxIterations) {
    const int passIterations = pass(config.maxIterations - stats.iterations, stats.relativeResidual, stop, x);
    stats.iterations += passIterations;
    stats.relativeResidual = relativeResidual(A, x, b);
    if (!std::isfinite(stats.relativeResidual))
      throw krylovNotConverged(solverName, stopping, stats, "the iterate is not finite");
    if (passIterations == 0) break;  // the method sees no work left: stagnation, do not loop forever
  }
  if (stats.relativeResidual > stop) throw krylovNotConverged(solverName, stopping, stats, "not converged");
  stats.converged = true;
  return stats;
}

/// "pressure matrix is singular (<solver>: <reason>)".
std::string singularMessage(const std::string& solverName, const std::string& reason);

/// A fingerprint of the compressed-column (or compressed-row) sparsity pattern of the last analysed
/// matrix, to skip a repeated symbolic analysis when compute() gets a matrix with the same pattern.
/// It keeps the sizes and a 64-bit hash of the outer pointers and inner indices (32 bytes in all,
/// instead of a copy of the 4 (n + 1 + nnz) bytes of index arrays); a different pattern of the same
/// sizes goes unnoticed only on a hash collision (probability of the order of 2^-64 per compute()).
class SparsityPattern {
 public:
  bool matches(const SparseMatrix& A) const;
  void assign(const SparseMatrix& A);
  /// The same for compressed rows (a different fingerprint from the same matrix's columns).
  bool matches(const CsrView& A) const;
  void assign(const CsrView& A);
  void clear();

  /// The hash of A's index arrays (A compressed): splitmix64 steps over each index and its position.
  static std::uint64_t hash(const SparseMatrix& A);
  static std::uint64_t hash(const CsrView& A);

 private:
  Eigen::Index rows_ = -1;
  Eigen::Index cols_ = -1;
  Eigen::Index nonZeros_ = -1;
  std::uint64_t hash_ = 0;
};

/// A (if compressed) or a compressed copy of it kept in `storage`.
const SparseMatrix& compressedView(const SparseMatrix& A, SparseMatrix& storage);

}  // namespace mlpgr::linalg::detail
