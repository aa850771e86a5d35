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

/// The Krylov method around the BoomerAMG preconditioner (key krylovSolver): GMRES(gmresRestart), or
/// BiCGSTAB (7 work vectors instead of gmresRestart + 2, two V-cycles per iteration).
enum class AmgKrylov { Gmres, BiCgStab };

/// The smoother of the BoomerAMG V-cycle (key smoother, OpenFOAM's words): hybrid Gauss-Seidel forward
/// on the way down and backward on the way up, or symmetric (a forward and a backward sweep each way).
enum class AmgSmoother { GaussSeidel, SymGaussSeidel };

class AssembledMatrix;

struct LinearSolverConfig {
  SolverKind kind = SolverKind::UmfPack;
  /// relative residual for Krylov solvers (BiCGSTAB, GMRES, BoomerAMG) and for the GMRES solves of
  /// UMFPACK and KLU preconditioned with a kept LU (reuseFactorisation > 0)
  double tolerance = 1e-10;
  int maxIterations = 1000;  ///< Krylov iterations (BoomerAMG: of its preconditioned Krylov method)
  double ilutDropTolerance = 1e-4;
  int ilutFillFactor = 10;
  int gmresRestart = 50;                   ///< restart length of GMRES (ILUT) and of BoomerAMG's GMRES
  AmgKrylov amgKrylov = AmgKrylov::Gmres;  ///< BoomerAMG only: its Krylov method
  AmgSmoother amgSmoother = AmgSmoother::GaussSeidel;  ///< BoomerAMG only: its smoother
  /// UMFPACK and KLU: a numeric LU may serve up to this many later compute() calls as the
  /// preconditioner of GMRES on their matrices; BoomerAMG: the AMG hierarchy may (HypreSolver.cpp).
  /// 0: factorise or set up in every compute()
  int reuseFactorisation = 0;
  /// a solve with a kept LU or hierarchy that needs more iterations than this makes the next
  /// compute() start afresh; such a solve may take at most max(2 reuseIterations, 10) iterations
  int reuseIterations = 5;
  /// UMFPACK and KLU with reuseFactorisation: a kept LU due for renewal serves one more matrix while
  /// that matrix is factorised on a thread of its own, whose LU then serves from the next compute()
  bool backgroundFactorisation = true;
};

/// Statistics of the last solve, logged every step.
struct SolveStats {
  int iterations = 0;             ///< 1 for direct solvers
  double relativeResidual = 0.0;  ///< |A x - b| / |b| (|b| = 0: absolute)
  bool converged = false;
  /// UMFPACK and KLU: numeric factorisations done by the solver so far, this solve included
  /// (factorisationCount(); with reuseFactorisation it shows which steps refactorised); BoomerAMG:
  /// its hierarchy set-ups; others: 0
  int factorisations = 0;
  /// UMFPACK and KLU with backgroundFactorisation: an LU of this matrix is being made on another
  /// thread (not counted in `factorisations` until the next compute() adopts it)
  bool factorisingInBackground = false;
};

/// What a solve must reach besides the configured tolerance. With relTol > 0 a solve that iterates
/// (Krylov solvers, BoomerAMG, the GMRES of a kept LU) stops as soon as |A x - b| <= max(tolerance |b|,
/// relTol |A x0 - b|), x0 its guess: OpenFOAM's relTol of fvSolution. The NSCP re-solves of a coupling
/// iteration use it, where b changed only in the moved plate's rows (an inexact solve whose error is a
/// fraction of the change, as the forcing terms of Eisenstat & Walker 1996). Direct solves ignore it.
struct SolveTarget {
  double relTol = 0.0;  ///< [-] in [0, 1); 0: the tolerance alone
};

/// Interface of every backend. Throws NumericalError when A is singular or a solve fails.
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// Factorises or preconditions A; A must stay alive and unchanged until the next compute().
  /// UMFPACK and KLU with reuseFactorisation > 0 may instead keep the previous LU (DirectSolvers.cpp),
  /// BoomerAMG its previous hierarchy (HypreSolver.cpp).
  virtual void compute(const SparseMatrix& A) = 0;
  /// The same for a matrix held as compressed rows by its assembler (PressureEquation): a backend
  /// that reads rows uses them in place (BoomerAMG: no copy of the matrix), the others its
  /// column-major form A.csc(), built on their first request. A must stay alive and unchanged until
  /// the next compute().
  void compute(const AssembledMatrix& A) { computeAssembled(A); }
  /// Solves A x = b with the factorisation of the last compute(); x is the initial guess for
  /// Krylov solvers (and for a direct solver's GMRES with a kept LU). Returns the statistics
  /// (residual measured explicitly).
  SolveStats solve(const Vector& b, Vector& x) { return solve(b, x, SolveTarget{}); }
  /// The same, stopping at `target` when that comes first (SolveTarget).
  virtual SolveStats solve(const Vector& b, Vector& x, const SolveTarget& target) = 0;
  virtual std::string name() const = 0;
  /// Drops what compute() may carry over to later matrices (a kept LU, a pattern analysis): the next
  /// compute() works as that of a new solver. Called where a restart could begin, so that a run and
  /// its restart solve alike. Default: nothing is carried over.
  virtual void startAfresh() {}
  /// startAfresh() will come after `computes` more compute() calls, the next one included (0: not
  /// known). A set-up due for renewal may then serve on instead of being renewed for a few calls.
  virtual void expectStartAfresh(long long computes) { (void)computes; }
  /// Whether this backend converges better on rows of one scale and sign (PressureEquationSettings::
  /// equilibrateRows; the answer is the same). BoomerAMG: yes. The direct solvers scale the rows
  /// themselves, and GMRES's tolerance on a kept LU was chosen on the assembled rows: no.
  virtual bool wantsEquilibratedRows() const { return false; }

  /// Symbolic analyses and numeric factorisations (preconditioner builds for Krylov solvers) done
  /// by compute() so far: an unchanged sparsity pattern skips the analysis, solve() does neither
  /// (except a direct solver whose GMRES with a kept LU failed: it factorises the current matrix).
  int analysisCount() const { return analysisCount_; }
  int factorisationCount() const { return factorisationCount_; }

 protected:
  /// compute(const AssembledMatrix&); by default compute(A.csc()).
  virtual void computeAssembled(const AssembledMatrix& A);

  int analysisCount_ = 0;
  int factorisationCount_ = 0;
};

/// Throws InputError for an invalid config, or for BoomerAmg when the build has no hypre.
std::unique_ptr<LinearSolver> makeLinearSolver(const LinearSolverConfig& config);
/// "UMFPACK" -> UmfPack etc.; the dictionary words are UMFPACK, KLU, BiCGSTAB, GMRES, BoomerAMG
/// (listed even when the build has no hypre, so that a case asking for it gets a clear error).
SolverKind solverKindFromWord(const std::string& word);
std::vector<std::string> solverKindWords();
/// Why config.reuseFactorisation cannot be used with config.kind (it needs UMFPACK or KLU); empty when
/// it can. makeLinearSolver() throws it as an InputError; the dictionary reader reports it at its key.
std::string reuseFactorisationProblem(const LinearSolverConfig& config);
/// "GMRES" -> AmgKrylov::Gmres, "BiCGSTAB" -> AmgKrylov::BiCgStab (the words of key krylovSolver);
/// InputError listing the choices otherwise.
AmgKrylov amgKrylovFromWord(const std::string& word);
std::vector<std::string> amgKrylovWords();
/// Why config.amgKrylov cannot be used with config.kind (a Krylov method other than GMRES needs
/// BoomerAMG); empty when it can. makeLinearSolver() throws it; the dictionary reader reports it.
std::string amgKrylovProblem(const LinearSolverConfig& config);
/// "GaussSeidel" -> AmgSmoother::GaussSeidel, "symGaussSeidel" -> SymGaussSeidel (key smoother);
/// InputError listing the choices otherwise.
AmgSmoother amgSmootherFromWord(const std::string& word);
std::vector<std::string> amgSmootherWords();
/// Why config.amgSmoother cannot be used with config.kind (a smoother other than GaussSeidel needs
/// BoomerAMG); empty when it can.
std::string amgSmootherProblem(const LinearSolverConfig& config);
/// True when the build has the hypre BoomerAMG backend (CMake found libhypre-dev).
bool boomerAmgAvailable();

}  // namespace mlpgr::linalg
