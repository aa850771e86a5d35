#pragma once
// Internal to linalg: the concrete backends behind makeLinearSolver() and the helpers they share.
#include <memory>
#include <string>
#include <vector>

#include "linalg/LinearSolver.hpp"

namespace mlpgr::linalg::detail {

std::unique_ptr<LinearSolver> makeUmfPackSolver();
std::unique_ptr<LinearSolver> makeKluSolver();
std::unique_ptr<LinearSolver> makeBiCgStabSolver(const LinearSolverConfig& config);
std::unique_ptr<LinearSolver> makeGmresSolver(const LinearSolverConfig& config);
/// hypre GMRES preconditioned by BoomerAMG (HypreSolver.cpp); InputError when built without hypre.
std::unique_ptr<LinearSolver> makeBoomerAmgSolver(const LinearSolverConfig& config);

/// |A x - b| / |b|, or |A x - b| when b = 0 (dimensionless / units of b).
double relativeResidual(const SparseMatrix& A, const Vector& x, const Vector& b);

/// Throws NumericalError unless A is square and non-empty.
void requireSquare(const SparseMatrix& A, const std::string& solverName);

/// Throws NumericalError unless compute() succeeded and b has A's size.
void requireComputed(const SparseMatrix* A, const Vector& b, const std::string& solverName);

/// "pressure matrix is singular (<solver>: <reason>)".
std::string singularMessage(const std::string& solverName, const std::string& reason);

/// The compressed-column sparsity pattern of the last analysed matrix, to skip a repeated
/// symbolic analysis when compute() gets a matrix with the same pattern.
class SparsityPattern {
 public:
  bool matches(const SparseMatrix& A) const;
  void assign(const SparseMatrix& A);
  void clear();

 private:
  Eigen::Index rows_ = -1;
  std::vector<int> outer_;
  std::vector<int> inner_;
};

/// A (if compressed) or a compressed copy of it kept in `storage`.
const SparseMatrix& compressedView(const SparseMatrix& A, SparseMatrix& storage);

}  // namespace mlpgr::linalg::detail
