// Sparse LU backends: UMFPACK (multifrontal) and KLU (circuit-style, BTF + AMD), both SuiteSparse
// through Eigen's wrappers. The symbolic analysis is kept while the sparsity pattern is unchanged.
// UMFPACK's iterative refinement is off: each solve's residual is computed here anyway, and a
// backward-stable LU of the pressure matrix already gives ~1e-13 (refinement cost 2 extra solves
// and 2 products). A numerically singular matrix is caught by the factorisation's own status, and a
// near-singular one by the residual of the solve itself (there is no extra probe solve).
#include <Eigen/KLUSupport>
#include <Eigen/UmfPackSupport>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "linalg/SolverBackends.hpp"

namespace mlpgr::linalg::detail {

namespace {

/// Every solve must reproduce its right-hand side to this relative residual. A backward-stable LU
/// achieves ~1e-15 on any nonsingular matrix; NaN, Inf or a residual above this means the
/// factorisation hit (near-)zero pivots: a numerically singular matrix.
constexpr double kSingularResidualLimit = 1e-6;

/// Direct sparse LU solver wrapping an Eigen SuiteSparse front end (UmfPackLU or KLU).
template <class EigenLu>
class DirectSolver final : public LinearSolver {
 public:
  explicit DirectSolver(std::string solverName) : name_(std::move(solverName)) {
    if constexpr (requires { lu_.umfpackControl(); }) lu_.umfpackControl()[UMFPACK_IRSTEP] = 0;
  }

  void compute(const SparseMatrix& A) override {
    matrix_ = nullptr;
    requireSquare(A, name_);
    const SparseMatrix& M = compressedView(A, storage_);
    const SingleThreadedScope serialBlas;  // small fronts: a threaded BLAS only adds overhead
    if (!pattern_.matches(M)) analyse(M);
    lu_.factorize(M);
    ++factorisationCount_;
    if (lu_.info() != Eigen::Success) throw NumericalError(singularMessage(name_, "LU factorisation failed"));
    matrix_ = &M;
  }

  SolveStats solve(const Vector& b, Vector& x) override {
    requireComputed(matrix_, b, name_);
    {
      const SingleThreadedScope serialBlas;
      x = lu_.solve(b);
    }
    if (lu_.info() != Eigen::Success) throw NumericalError(name_ + ": the triangular solves failed");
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

  std::string name() const override { return name_; }

 private:
  void analyse(const SparseMatrix& M) {
    pattern_.clear();
    lu_.analyzePattern(M);
    ++analysisCount_;
    if (lu_.info() != Eigen::Success) {
      throw NumericalError(singularMessage(name_, "symbolic analysis failed"));
    }
    pattern_.assign(M);
  }

  std::string name_;
  EigenLu lu_;
  SparsityPattern pattern_;
  SparseMatrix storage_;
  const SparseMatrix* matrix_ = nullptr;
};

}  // namespace

std::unique_ptr<LinearSolver> makeUmfPackSolver() {
  return std::make_unique<DirectSolver<Eigen::UmfPackLU<SparseMatrix>>>("UMFPACK");
}

std::unique_ptr<LinearSolver> makeKluSolver() {
  return std::make_unique<DirectSolver<Eigen::KLU<SparseMatrix>>>("KLU");
}

}  // namespace mlpgr::linalg::detail
