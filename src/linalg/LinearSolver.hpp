#pragma once
// Sparse linear solvers for the pressure equation A P = B (paper Eq. 14). A solver factorises
// (or preconditions) A once in compute() and then solves any number of right-hand sides with the
// same A: the NSCP coupling iteration (paper Table 1) changes only B.
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace mlpgr::linalg {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Vector = Eigen::VectorXd;

enum class SolverKind { UmfPack, Klu, BiCgStab, Gmres, BoomerAmg };

struct LinearSolverConfig {
  SolverKind kind = SolverKind::UmfPack;
  double tolerance = 1e-10;  ///< relative residual for Krylov solvers (BiCGSTAB, GMRES, BoomerAMG)
  int maxIterations = 1000;  ///< Krylov iterations (BoomerAMG: preconditioned GMRES iterations)
  double ilutDropTolerance = 1e-4;
  int ilutFillFactor = 10;
  int gmresRestart = 50;  ///< restart length of GMRES (ILUT) and of BoomerAMG's GMRES
};

/// Statistics of the last solve, logged every step.
struct SolveStats {
  int iterations = 0;             ///< 1 for direct solvers
  double relativeResidual = 0.0;  ///< |A x - b| / |b| (|b| = 0: absolute)
  bool converged = false;
};

/// Interface of every backend. Throws NumericalError when A is singular or a solve fails.
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Factorises or preconditions A; A must stay alive and unchanged until the next compute().
  virtual void compute(const SparseMatrix& A) = 0;
  /// Solves A x = b with the factorisation of the last compute(); x is the initial guess for
  /// Krylov solvers. Returns the statistics (residual measured explicitly).
  virtual SolveStats solve(const Vector& b, Vector& x) = 0;
  virtual std::string name() const = 0;

  /// Symbolic analyses and numeric factorisations (preconditioner builds for Krylov solvers) done
  /// by compute() so far: an unchanged sparsity pattern skips the analysis, solve() does neither.
  int analysisCount() const { return analysisCount_; }
  int factorisationCount() const { return factorisationCount_; }

 protected:
  int analysisCount_ = 0;
  int factorisationCount_ = 0;
};

/// Throws InputError for an invalid config, or for BoomerAmg when the build has no hypre.
std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverConfig& config);
/// "UMFPACK" -> UmfPack etc.; the dictionary words are UMFPACK, KLU, BiCGSTAB, GMRES, BoomerAMG
/// (listed even when the build has no hypre, so that a case asking for it gets a clear error).
SolverKind solverKindFromWord(const std::string& word);
std::vector<std::string> solverKindWords();
/// True when the build has the hypre BoomerAMG backend (CMake found libhypre-dev).
bool boomerAmgAvailable();

}  // namespace mlpgr::linalg
