// Sparse LU backends: UMFPACK (multifrontal) and KLU (circuit-style, BTF + AMD), both SuiteSparse
// through Eigen's wrappers. The symbolic analysis is kept while the sparsity pattern is unchanged.
#include <Eigen/KLUSupport>
#include <Eigen/UmfPackSupport>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

#include "core/Error.hpp"
#include "linalg/SolverBackends.hpp"

namespace mlpgr::linalg::detail {

namespace {

/// A probe solve after factorising must reproduce b = 1 to this relative residual. A backward-stable
/// LU achieves ~1e-15 on any nonsingular matrix; NaN, Inf or a residual above this means the
/// factorisation hit zero pivots (numerically singular matrix).
constexpr double kProbeResidualLimit = 1e-6;

/// Direct sparse LU solver wrapping an Eigen SuiteSparse front end (UmfPackLU or KLU).
template <class EigenLu>
class DirectSolver final : public LinearSolver {
 public:
  explicit DirectSolver(std::string solverName) : name_(std::move(solverName)) {}

  void compute(const SparseMatrix& A) override {
    matrix_ = nullptr;
    requireSquare(A, name_);
    const SparseMatrix& M = compressedView(A, storage_);
    if (!pattern_.matches(M)) analyse(M);
    lu_.factorize(M);
    ++factorisationCount_;
    if (lu_.info() != Eigen::Success) throw NumericalError(singularMessage(name_, "LU factorisation failed"));
    matrix_ = &M;
    probeFactorisation();
  }

  SolveStats solve(const Vector& b, Vector& x) override {
    requireComputed(matrix_, b, name_);
    x = lu_.solve(b);
    if (lu_.info() != Eigen::Success) throw NumericalError(name_ + ": the triangular solves failed");
    SolveStats stats;
    stats.iterations = 1;
    stats.relativeResidual = relativeResidual(*matrix_, x, b);
    if (!std::isfinite(stats.relativeResidual)) {
      throw NumericalError(name_ + ": the solution is not finite (relative residual " +
                           std::to_string(stats.relativeResidual) + ")");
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

  void probeFactorisation() {
    const Vector ones = Vector::Ones(matrix_->rows());
    const Vector probe = lu_.solve(ones);
    const double residual = relativeResidual(*matrix_, probe, ones);
    if (lu_.info() != Eigen::Success || !std::isfinite(residual) || residual > kProbeResidualLimit) {
      matrix_ = nullptr;
      std::ostringstream reason;
      reason << "probe solve relative residual " << residual << " after LU";
      throw NumericalError(singularMessage(name_, reason.str()));
    }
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
