// Sparse LU backends: UMFPACK (multifrontal; its C interface, UmfPackLu.hpp) and KLU (circuit-style,
// BTF + AMD; Eigen's wrapper), both SuiteSparse. The symbolic analysis is kept while the sparsity pattern is unchanged.
// UMFPACK's iterative refinement is off: each solve's residual is computed here anyway, and a
// backward-stable LU of the pressure matrix already gives ~1e-13 (refinement cost 2 extra solves
// and 2 products). A numerically singular matrix is caught by the factorisation's own status, and a
// near-singular one by the residual of the solve itself (there is no extra probe solve).
//
// Reused factorisations (reuseFactorisation N > 0). The numeric LU is most of the cost of a direct
// solve (16,841-particle benchmark: ~2.7 us/particle-step of a ~5 us step, one LU solve ~0.3 us),
// while the pressure matrix of a moving particle cloud changes only a little from one step to the
// next. So compute() may keep the LU of an earlier matrix A_old and only remember the new A; solve()
// then runs restarted GMRES on A x = b, right-preconditioned with the kept LU (M^-1 = A_old^-1),
// warm-started from x (the caller's last pressure), until the TRUE relative residual |A x - b| / |b|
// is at most `tolerance`. Since A_old^-1 A is close to the identity, it needs a few iterations
// (3-5 per step on the benchmark's moving hump, about 1e-3 per iteration; each one LU solve and one
// product with A; UMFPACK's kept LU is applied by sweeps over a single-precision copy of its factors,
// about 0.57 times the time of UMFPACK's own solve on the benchmark, with the same GMRES iterations:
// the preconditioner's 1e-7 rounding is far below its drift; a kept LU is ordered so that its two
// halves are swept on two threads, UmfPackLu::splitSweepsInTwo). Any nonsingular old LU is a valid
// preconditioner, whatever
// the new matrix's values or sparsity pattern (neighbours that come and go); only the size must be
// the same. compute() factorises afresh (analysing first if the pattern changed) when
//  - there is no factorisation yet, the size changed or the last factorisation failed;
//  - the LU has already served reuseFactorisation compute() calls since it was computed;
//  - a GMRES solve with it since the last compute() needed more than reuseIterations iterations
//    (the matrix has drifted: a fresh LU is cheaper than growing iteration counts);
// except that an LU due for either reason serves on when the caller announced (expectStartAfresh:
// the next write) that startAfresh() comes within a few compute() calls, too soon for a new LU to
// pay (KeptSetUp::renewalWouldNotPay).
// A GMRES solve that does not converge within max(2 reuseIterations, 10) iterations (an abrupt
// change of the matrix, or a singular new matrix) factorises the current matrix in solve() and
// solves directly, so the result is never worse than the direct solver's, and a singular matrix is
// reported exactly as without reuse. With reuse, an LU factorised in place has its single-precision
// copy taken at once, on all of this thread's OpenMP threads (L and U side by side), not at its first
// sweep inside a single-threaded GMRES iteration. On a step that keeps the LU of an assembled matrix
// (computeAssembled), GMRES multiplies with its compressed rows in place, in parallel: the
// column-major copy is built only for a factorisation. factorisationCount() counts every numeric
// factorisation. With a fresh LU, solve() is the plain direct solve. The result of a GMRES solve differs from the direct
// one by about cond(A) * tolerance (relative). Note: UMFPACK's solve with refinement off, and KLU's,
// use only their own factors, not the arrays of the matrix they factorised, which may be gone.
//
// Background factorisation (backgroundFactorisation, the default with reuse). UMFPACK's LU is serial:
// on the steps that factorised, the other cores waited (solitary-wave template, 2 threads: 77 ms of
// analysis, numeric LU and copy of the factors against 32 ms for the rest of a step). So a compute()
// whose kept LU is due for renewal (the age or the iterations above), and that still has one of the
// same size, keeps serving with it and starts the factorisation of a copy of its matrix on a
// std::thread; this thread's OpenMP regions run on one thread fewer until the next compute() (or a
// solve() whose GMRES fails: that LU is then this very matrix's), which waits for it and adopts it:
// the LU of the previous matrix, serving the new one. The points where an LU is started and adopted
// depend only on the sequence of calls, not on timing, so results are the same from run to run (and
// a restart, whose first compute() has no LU and factorises at once, repeats as without it, given
// startAfresh() at the write). No LU yet, a new size, or startAfresh(): the factorisation is done in
// place, as without it. Measured on the solitary-wave template (2 threads, 11 s, tolerance 1e-6,
// medians of 3): 2.31 us/particle-step with reuseIterations 10 against 2.45 in place with 8 (README).
#include <Eigen/KLUSupport>
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <utility>

#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "linalg/AssembledMatrix.hpp"
#include "linalg/SolverBackends.hpp"
#include "linalg/UmfPackLu.hpp"

namespace mlpgr::linalg::detail {

namespace {

/// Every solve must reproduce its right-hand side to this relative residual. A backward-stable LU
/// achieves ~1e-15 on any nonsingular matrix; NaN, Inf or a residual above this means the
/// factorisation hit (near-)zero pivots: a numerically singular matrix.
constexpr double kSingularResidualLimit = 1e-6;

/// y = A x for the two forms GMRES runs on: a column-major matrix (Eigen's product, serial) and the
/// assembled rows in place (parallel over rows; no column-major copy needed on the steps that keep
/// an LU). Raw arrays of A's size.
void multiply(const SparseMatrix& A, const double* x, double* y) {
  Eigen::Map<Vector>(y, A.rows()).noalias() = A * Eigen::Map<const Vector>(x, A.cols());
}

void multiply(const CsrView& A, const double* x, double* y) {
  constexpr int kRowsPerThreadAtLeast = 4096;  // below that a parallel region costs more than it saves
#pragma omp parallel for schedule(static) if (A.rows >= 2 * kRowsPerThreadAtLeast)
  for (int r = 0; r < A.rows; ++r) y[r] = A.rowProduct(r, x);
}

Eigen::Index rowsOf(const SparseMatrix& A) { return A.rows(); }
Eigen::Index rowsOf(const CsrView& A) { return A.rows; }

/// Restarted GMRES (Saad and Schultz 1986) with a fixed right preconditioner, on work arrays kept
/// between solves (no allocation per iteration once sized). The preconditioned directions
/// z_j = M^-1 v_j are stored as well, so that the update x += Z y needs no extra preconditioner
/// application. Units: those of x and b.
class RightPreconditionedGmres {
 public:
  /// Sizes the work arrays for n unknowns and cycles of at most `restart` iterations.
  void resize(Eigen::Index n, int restart) {
    if (basis_.rows() == n && restart_ == restart) return;
    restart_ = restart;
    basis_.resize(n, restart + 1);
    directions_.resize(n, restart);
    hessenberg_.resize(restart + 1, restart);
    rotationCos_.resize(restart);
    rotationSin_.resize(restart);
    projected_.resize(restart + 1);
    coefficients_.resize(restart);
    residual_.resize(n);
  }

  /// |b - A x| (absolute); the residual b - A x is kept for the next cycle().
  template <class Matrix>
  double residualNorm(const Matrix& A, const Vector& b, const Vector& x) {
    multiply(A, x.data(), residual_.data());
    residual_ = b - residual_;
    return residual_.norm();
  }

  /// One GMRES cycle from the guess x with at most `maxIterations` (<= restart) iterations, stopping
  /// when GMRES's residual estimate (with a right preconditioner: the true residual |b - A x| in
  /// exact arithmetic) is <= `target` (absolute). It starts from the residual of x kept by the last
  /// residualNorm(A, b, x) call, which the caller makes before every cycle (to test the true
  /// residual). `precondition(v, z)` sets z = M^-1 v. Returns the iterations done (0: none needed).
  template <class Matrix, class Precondition>
  int cycle(const Matrix& A, Vector& x, double target, int maxIterations, Precondition&& precondition) {
    const double beta = residual_.norm();
    if (!(beta > target) || !std::isfinite(beta)) return 0;
    basis_.col(0) = residual_ / beta;
    projected_.setZero();
    projected_(0) = beta;
    const int limit = std::min(maxIterations, restart_);
    int j = 0;
    while (j < limit) {
      precondition(basis_.col(j), directions_.col(j));
      auto w = basis_.col(j + 1);
      multiply(A, directions_.col(j).data(), w.data());
      for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
        hessenberg_(i, j) = basis_.col(i).dot(w);
        w -= hessenberg_(i, j) * basis_.col(i);
      }
      const double subdiagonal = w.norm();
      hessenberg_(j + 1, j) = subdiagonal;
      if (subdiagonal > 0.0) w /= subdiagonal;
      rotate(j);
      ++j;
      if (std::abs(projected_(j)) <= target || !(subdiagonal > 0.0)) break;  // converged or breakdown
    }
    auto y = coefficients_.head(j);
    y = projected_.head(j);
    hessenberg_.topLeftCorner(j, j).triangularView<Eigen::Upper>().solveInPlace(y);
    x.noalias() += directions_.leftCols(j) * y;
    return j;
  }

 private:
  /// Applies the previous Givens rotations to column j of the Hessenberg matrix, then the new one
  /// that zeroes its subdiagonal entry, to the projected right-hand side as well.
  void rotate(int j) {
    for (int i = 0; i < j; ++i) {
      const double upper = hessenberg_(i, j), lower = hessenberg_(i + 1, j);
      hessenberg_(i, j) = rotationCos_(i) * upper + rotationSin_(i) * lower;
      hessenberg_(i + 1, j) = -rotationSin_(i) * upper + rotationCos_(i) * lower;
    }
    const double diagonal = hessenberg_(j, j), subdiagonal = hessenberg_(j + 1, j);
    const double radius = std::hypot(diagonal, subdiagonal);
    rotationCos_(j) = radius > 0.0 ? diagonal / radius : 1.0;
    rotationSin_(j) = radius > 0.0 ? subdiagonal / radius : 0.0;
    hessenberg_(j, j) = radius;
    hessenberg_(j + 1, j) = 0.0;
    projected_(j + 1) = -rotationSin_(j) * projected_(j);
    projected_(j) = rotationCos_(j) * projected_(j);
  }

  int restart_ = 0;
  Eigen::MatrixXd basis_;       ///< orthonormal Krylov basis v_0 .. v_m
  Eigen::MatrixXd directions_;  ///< z_j = M^-1 v_j
  Eigen::MatrixXd hessenberg_;  ///< (m + 1) x m, upper triangular after the rotations
  Vector rotationCos_, rotationSin_, projected_, coefficients_;
  Vector residual_;
};

/// The LU backends of DirectSolver, all with keepsItsLu(kept) (the LU will serve later matrices),
/// analyse(A), factorise(A) (false on failure), solve(b, x) (x = A^-1 b, false on failure),
/// precondition(v, z, threads): the same, for the many solves of a kept LU, on up to `threads`
/// threads, and failure() / outOfMemory(): why the last call failed.

/// UMFPACK through its C interface; a kept LU is applied by sweeps over its copied factors.
class UmfPackBackend {
 public:
  /// A kept LU (reuse) is analysed for sweeps on two threads (UmfPackLu::splitSweepsInTwo).
  void keepsItsLu(bool kept) { lu_.splitSweepsInTwo(kept); }
  bool analyse(const SparseMatrix& A) { return lu_.analyse(A); }
  bool factorise(const SparseMatrix& A) { return lu_.factorise(A); }
  bool solve(const double* b, double* x) { return lu_.solve(b, x); }
  bool precondition(const double* v, double* z, int threads) {
    lu_.approximateSolve(v, z, threads);
    return true;
  }
  void prepareForPreconditioning() { lu_.prepareApproximateSolves(); }
  std::string failure() const { return lu_.failure(); }
  bool outOfMemory() const { return lu_.outOfMemory(); }

 private:
  UmfPackLu lu_;
};

/// KLU through Eigen's wrapper.
class KluBackend {
 public:
  bool analyse(const SparseMatrix& A) {
    lu_.analyzePattern(A);
    return lu_.info() == Eigen::Success;
  }
  bool factorise(const SparseMatrix& A) {
    lu_.factorize(A);
    return lu_.info() == Eigen::Success;
  }
  bool solve(const double* b, double* x) {
    const Eigen::Index n = lu_.rows();
    Eigen::Map<Vector>(x, n) = lu_.solve(Eigen::Map<const Vector>(b, n));
    return lu_.info() == Eigen::Success;
  }
  void keepsItsLu(bool) {}
  bool precondition(const double* v, double* z, int) { return solve(v, z); }
  void prepareForPreconditioning() {}
  std::string failure() const {
    switch (lu_.kluCommon().status) {
      case KLU_SINGULAR: return "the matrix is singular";
      case KLU_OUT_OF_MEMORY: return "KLU ran out of memory";
      case KLU_TOO_LARGE: return "the matrix is too large for KLU's integers";
      default: return "KLU status " + std::to_string(lu_.kluCommon().status);
    }
  }
  bool outOfMemory() const { return lu_.kluCommon().status == KLU_OUT_OF_MEMORY; }

 private:
  Eigen::KLU<SparseMatrix> lu_;
};

/// An LU backend with the sparsity pattern of its last symbolic analysis. factorise() never throws,
/// so it may run on a thread of its own (DirectSolver's background factorisation).
template <class LuBackend>
struct AnalysedLu {
  enum class Outcome { Factorised, AnalysisFailed, FactorisationFailed };

  /// Analyses M if its pattern differs from the last analysed one, then factorises M.
  Outcome factorise(const SparseMatrix& M) {
    const SingleThreadedScope serialBlas;  // small fronts: a threaded BLAS only adds overhead
    analysed = false;
    if (!pattern.matches(M)) {
      pattern.clear();
      analysed = true;
      if (!lu.analyse(M)) return Outcome::AnalysisFailed;
      pattern.assign(M);
    }
    return lu.factorise(M) ? Outcome::Factorised : Outcome::FactorisationFailed;
  }

  LuBackend lu;
  SparsityPattern pattern;  ///< of the matrix of the last analysis
  bool analysed = false;    ///< the last factorise() analysed its matrix
};

/// Direct sparse LU solver (UmfPackBackend or KluBackend), optionally keeping its LU for later
/// matrices as a GMRES preconditioner and renewing it on a thread of its own (file comment).
template <class LuBackend>
class DirectSolver final : public LinearSolver {
  using Lu = AnalysedLu<LuBackend>;

 public:
  DirectSolver(const LinearSolverConfig& config, std::string solverName)
      : name_(std::move(solverName)),
        kept_(config),
        tolerance_(config.tolerance),
        reuse_(config.reuseFactorisation > 0),
        background_(reuse_ && config.backgroundFactorisation) {
    lu_->lu.keepsItsLu(reuse_);
    spare_->lu.keepsItsLu(reuse_);
  }
  ~DirectSolver() override { finishBackgroundLu(); }
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  void compute(const SparseMatrix& A) override {
    matrix_ = nullptr;
    assembled_ = nullptr;
    requireSquare(A, name_);
    const SparseMatrix& M = compressedView(A, storage_);
    adoptBackgroundLu();
    const bool renew = !kept_.mayServe(M.rows());
    if (renew && !mayRenewInBackground(M.rows())) {
      factorise(M);
      return;
    }
    kept_.serve();
    matrix_ = &M;
    if (renew) startBackgroundLu(M);
  }

  /// As compute(A.csc()), but a step that keeps the LU runs GMRES on A's rows in place: the
  /// column-major form is built only when a factorisation needs it.
  void computeAssembled(const AssembledMatrix& A) override {
    adoptBackgroundLu();
    const bool renew = !kept_.mayServe(A.rows());
    if (renew && !mayRenewInBackground(A.rows())) {
      compute(A.csc());
      return;
    }
    matrix_ = nullptr;
    kept_.serve();
    assembled_ = &A;
    if (renew) startBackgroundLu(compressedView(A.csc(), storage_));
  }

  using LinearSolver::solve;
  SolveStats solve(const Vector& b, Vector& x, const SolveTarget& target) override {
    if (assembled_ != nullptr)
      requireComputed(true, assembled_->rows(), b, name_);
    else
      requireComputed(matrix_, b, name_);
    SolveStats stats = kept_.lagging() ? laggedSolve(b, x, target) : directSolve(b, x);
    stats.factorisations = factorisationCount_;
    stats.factorisingInBackground = worker_.joinable();
    return stats;
  }

  std::string name() const override { return name_; }

  void expectStartAfresh(long long computes) override { kept_.freshStartIn(computes); }

  void startAfresh() override {
    finishBackgroundLu();  // a running factorisation is waited for and forgotten
    kept_.discard();      // no kept LU serves a later matrix: the next compute() factorises its own
    lu_->pattern.clear();  // after analysing its pattern, as a new solver's does
    spare_->pattern.clear();
  }

 private:
  /// The current matrix column-major (built from the assembled rows on first need).
  const SparseMatrix& currentMatrix() {
    if (matrix_ == nullptr) matrix_ = &compressedView(assembled_->csc(), storage_);
    return *matrix_;
  }

  /// Analyses M if its pattern is new, factorises it, and makes it the current matrix.
  void factorise(const SparseMatrix& M) {
    matrix_ = nullptr;  // until it succeeds: no solve after a failure
    assembled_ = nullptr;
    kept_.discard();
    const typename Lu::Outcome outcome = lu_->factorise(M);
    countFactorisation(*lu_);
    throwIfFailed(outcome, *lu_, M.rows());
    if (reuse_) lu_->lu.prepareForPreconditioning();  // now, on all threads: the next steps sweep it
    kept_.made(M.rows());
    matrix_ = &M;
  }

  void countFactorisation(const Lu& lu) {
    ++factorisationCount_;
    if (lu.analysed) ++analysisCount_;
  }

  void throwIfFailed(typename Lu::Outcome outcome, const Lu& lu, Eigen::Index rows) const {
    if (outcome == Lu::Outcome::Factorised) return;
    if (outcome == Lu::Outcome::AnalysisFailed)
      throw NumericalError(singularMessage(name_, "symbolic analysis failed"));
    if (lu.lu.outOfMemory())
      throw NumericalError(name_ + ": the LU factorisation of the " + std::to_string(rows) +
                           "-row pressure matrix failed: " + lu.lu.failure() +
                           "; pressureSolver BoomerAMG needs about a quarter of the memory");
    throw NumericalError(singularMessage(name_, "LU factorisation failed: " + lu.lu.failure()));
  }

  /// A kept LU that is due for renewal may serve one more matrix while that matrix is factorised
  /// on a thread of its own (backgroundFactorisation).
  bool mayRenewInBackground(Eigen::Index rows) const { return background_ && kept_.holds(rows); }

  /// Starts the analysis (if its pattern is new) and factorisation of a copy of M on a thread of its
  /// own; the OpenMP regions of this thread run on one thread fewer meanwhile (that core is the
  /// factorisation's). adoptBackgroundLu() waits for it.
  void startBackgroundLu(const SparseMatrix& M) {
    spareMatrix_ = M;  // the caller's arrays are re-assembled before the factorisation is adopted
    spareFailure_ = nullptr;
    threadsBefore_ = setThreadCount(threadCount() - 1);
    worker_ = std::thread([this] {
      const SingleThreadedScope oneThread;  // the other core is this thread's caller's
      try {
        spareOutcome_ = spare_->factorise(spareMatrix_);
        if (spareOutcome_ == Lu::Outcome::Factorised) spare_->lu.prepareForPreconditioning();
      } catch (...) {
        spareFailure_ = std::current_exception();
      }
    });
  }

  /// Waits for a background factorisation, if one runs, and makes its LU (of the matrix it was given)
  /// the kept one, serving the next matrices; throws as factorise() when it failed.
  void adoptBackgroundLu() {
    if (!finishBackgroundLu()) return;
    std::swap(lu_, spare_);
    kept_.discard();
    if (spareFailure_ || spareOutcome_ != Lu::Outcome::Factorised) {
      matrix_ = nullptr;  // no solve before the next compute(), as after a failed factorise()
      assembled_ = nullptr;
      if (spareFailure_) std::rethrow_exception(spareFailure_);
      throwIfFailed(spareOutcome_, *lu_, spareMatrix_.rows());
    }
    kept_.made(spareMatrix_.rows());
  }

  /// Waits for a background factorisation, if one runs, and counts it (the caller adopts or forgets
  /// it); false when none was running.
  bool finishBackgroundLu() {
    if (!worker_.joinable()) return false;
    worker_.join();
    setThreadCount(threadsBefore_);
    countFactorisation(*spare_);
    return true;
  }

  /// One LU solve of the current matrix, checked by its residual.
  SolveStats directSolve(const Vector& b, Vector& x) {
    x.resize(b.size());
    bool solved = false;
    {
      const SingleThreadedScope serialBlas;
      solved = lu_->lu.solve(b.data(), x.data());
    }
    if (!solved) throw NumericalError(name_ + ": the triangular solves failed");
    SolveStats stats;
    stats.iterations = 1;
    stats.relativeResidual = relativeResidual(*matrix_, x, b);
    if (!std::isfinite(stats.relativeResidual) || stats.relativeResidual > kSingularResidualLimit) {
      std::ostringstream reason;
      reason << "relative residual " << stats.relativeResidual << " after the LU solve";
      throw NumericalError(singularMessage(name_, reason.str()));
    }
    stats.converged = true;
    return stats;
  }

  /// GMRES on the current matrix preconditioned with the kept LU, warm-started from x; on failure
  /// the current matrix is factorised (or its background factorisation awaited) and solved directly.
  SolveStats laggedSolve(const Vector& b, Vector& x, const SolveTarget& target) {
    if (assembled_ != nullptr && matrix_ == nullptr) return laggedSolve(assembled_->csr(), b, x, target);
    return laggedSolve(*matrix_, b, x, target);
  }

  template <class Matrix>
  SolveStats laggedSolve(const Matrix& A, const Vector& b, Vector& x, const SolveTarget& target) {
    if (x.size() != b.size() || !x.allFinite()) x = Vector::Zero(b.size());
    const int limit = kept_.laggedIterationLimit();
    gmres_.resize(rowsOf(A), limit);
    const double bNorm = b.norm();
    const double scale = bNorm > 0.0 ? bNorm : 1.0;  // relativeResidual(): absolute when b = 0
    SolveStats stats;
    {
      stats.relativeResidual = gmres_.residualNorm(A, b, x) / scale;
      const double stop = stoppingResidual(tolerance_, target, stats.relativeResidual);
      bool luFailed = false;
      const int sweepThreads = threadCount();  // one fewer while an LU is made in the background
      auto precondition = [&](const auto& v, auto z) {  // columns of the GMRES work arrays
        if (!lu_->lu.precondition(v.data(), z.data(), sweepThreads)) luFailed = true;
      };
      while (stats.relativeResidual > stop && stats.iterations < limit && !luFailed) {
        const int cycleIterations = gmres_.cycle(A, x, stop * scale, limit - stats.iterations, precondition);
        stats.iterations += cycleIterations;
        stats.relativeResidual = gmres_.residualNorm(A, b, x) / scale;
        if (cycleIterations == 0 || !std::isfinite(stats.relativeResidual)) break;  // stagnation or NaN
      }
      stats.converged = !luFailed && stats.relativeResidual <= stop;  // false for NaN
    }
    if (stats.converged) {
      kept_.laggedSolveTook(stats.iterations);
      return stats;
    }
    // Not converged: the kept LU no longer fits this matrix (or the matrix is singular).
    const int gmresIterations = stats.iterations;
    if (worker_.joinable()) {  // the LU being made is this matrix's own
      currentMatrix();
      adoptBackgroundLu();
    } else {
      factorise(currentMatrix());
    }
    stats = directSolve(b, x);
    stats.iterations += gmresIterations;
    return stats;
  }

  std::string name_;
  std::unique_ptr<Lu> lu_ = std::make_unique<Lu>();     ///< the LU solves and GMRES use
  std::unique_ptr<Lu> spare_ = std::make_unique<Lu>();  ///< the one a background factorisation makes
  SparseMatrix storage_;
  const SparseMatrix* matrix_ = nullptr;  ///< the matrix of the last compute(), column-major
  /// The assembled matrix of the last computeAssembled() that kept the LU (matrix_ then null until
  /// a fallback factorisation needs the column-major form)
  const AssembledMatrix* assembled_ = nullptr;

  KeptSetUp kept_;          ///< whether lu_ may serve the next matrix, and whether it is *matrix_'s
  const double tolerance_;  ///< relative residual of the GMRES solves
  RightPreconditionedGmres gmres_;

  const bool reuse_;  ///< reuseFactorisation > 0: an LU may serve later matrices

  // The background factorisation (backgroundFactorisation): a thread factorising spareMatrix_ into
  // spare_ while lu_ serves the matrix it was copied from.
  const bool background_;
  std::thread worker_;
  SparseMatrix spareMatrix_;
  typename Lu::Outcome spareOutcome_ = Lu::Outcome::Factorised;
  std::exception_ptr spareFailure_;
  int threadsBefore_ = 1;  ///< this thread's OpenMP thread count before the worker started
};

}  // namespace

std::unique_ptr<LinearSolver> makeUmfPackSolver(const LinearSolverConfig& config) {
  return std::make_unique<DirectSolver<UmfPackBackend>>(config, "UMFPACK");
}

std::unique_ptr<LinearSolver> makeKluSolver(const LinearSolverConfig& config) {
  return std::make_unique<DirectSolver<KluBackend>>(config, "KLU");
}

}  // namespace mlpgr::linalg::detail
