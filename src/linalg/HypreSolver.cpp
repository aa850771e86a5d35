// Algebraic-multigrid backend: hypre's restarted GMRES preconditioned by one BoomerAMG V-cycle per
// iteration, on one MPI rank (MPI_COMM_SELF). compute() copies A into a hypre IJ (ParCSR) matrix and
// builds the AMG hierarchy; solve() reuses both for any number of right-hand sides, starting from
// the x it is given (warm start). Convergence is judged on the true residual |A x - b| / |b|.
// Built only when CMake finds hypre (MLPGR_HAVE_HYPRE); otherwise asking for it is an InputError.
#include <string>

#include "core/Error.hpp"
#include "linalg/SolverBackends.hpp"

#ifdef MLPGR_HAVE_HYPRE

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#if defined(__SANITIZE_ADDRESS__)
#define MLPGR_HAVE_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MLPGR_HAVE_LSAN 1
#endif
#endif
#ifdef MLPGR_HAVE_LSAN
#include <sanitizer/lsan_interface.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <numeric>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

namespace mlpgr::linalg {

bool boomerAmgAvailable() { return true; }

namespace detail {

namespace {

static_assert(std::is_same_v<HYPRE_Int, int> && std::is_same_v<HYPRE_BigInt, int>,
              "the BoomerAMG backend needs hypre with 32-bit indices (Debian libhypre-dev)");
static_assert(std::is_same_v<HYPRE_Complex, double>, "the BoomerAMG backend needs real double hypre");

const std::string kName = "GMRES/BoomerAMG";

/// BoomerAMG settings for the 2D pressure matrix (a non-symmetric Poisson-like operator with ~20
/// non-zeros per row, Dirichlet rows p = 0 at the surface, gradient rows at the walls): HMIS
/// coarsening with extended+i interpolation truncated to 4 entries per row keeps the coarse
/// operators sparse (operator complexity 1.52 at 1e4 particles); Falgout coarsening with classical
/// interpolation stagnated on this matrix (residual 0.99 after 1000 iterations at 1e5 particles).
/// Hybrid Gauss-Seidel smoothing (plain Gauss-Seidel on one rank), strength threshold 0.25 (the 2D
/// value). Measurements in benchmarks/README.md, "Algebraic multigrid (hypre BoomerAMG)".
struct AmgSettings {
  int coarsening = 10;    ///< HMIS
  int interpolation = 6;  ///< extended+i
  int maxInterpolationElements = 4;
  double strongThreshold = 0.25;
  int relaxDown = 3;      ///< hybrid Gauss-Seidel, forward, on the way down
  int relaxUp = 4;        ///< hybrid Gauss-Seidel, backward, on the way up
  int relaxCoarsest = 9;  ///< Gaussian elimination on the coarsest level
  int sweeps = 1;
  int maxCoarseSize = 9;
};

/// LeakSanitizer does not track what OpenMPI allocates inside MPI_Init and MPI_Finalize: OpenMPI
/// keeps part of it until exit (some in MCA components it dlopens and closes) and does not free it
/// all in MPI_Finalize. Those are not leaks of ours; everything else (our code, hypre) stays checked.
class IgnoreMpiAllocations {
#ifdef MLPGR_HAVE_LSAN
  __lsan::ScopedDisabler disabler_;
#endif
};

/// MPI (singleton, one rank) and hypre, initialised once on first use; finalised at exit if we did.
void finaliseHypreAndMpi() {
  HYPRE_Finalize();
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (finalised) return;
  [[maybe_unused]] const IgnoreMpiAllocations ignore;
  MPI_Finalize();
}

void finaliseHypre() { HYPRE_Finalize(); }

void ensureMpiAndHypre() {
  static std::once_flag once;
  std::call_once(once, [] {
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised) {
      [[maybe_unused]] const IgnoreMpiAllocations ignore;
      if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) {
        throw NumericalError(kName + ": MPI_Init failed (hypre is built with MPI)");
      }
    }
    HYPRE_Init();
    std::atexit(initialised ? finaliseHypre : finaliseHypreAndMpi);
  });
}

/// Throws NumericalError when a hypre call returned an error code (other than non-convergence).
void check(HYPRE_Int code, const char* call) {
  if (code == 0) return;
  const HYPRE_Int withoutConvergence = code & ~HYPRE_ERROR_CONV;
  HYPRE_ClearAllErrors();
  if (withoutConvergence == 0) return;
  char description[256] = {};
  HYPRE_DescribeError(withoutConvergence, description);
  throw NumericalError(kName + ": " + call + " failed (hypre error " + std::to_string(withoutConvergence) +
                       ": " + description + ")");
}

/// A hypre IJ vector of n entries on this rank, created once and refilled by every solve.
class HypreVector {
 public:
  HypreVector() = default;
  HypreVector(const HypreVector&) = delete;
  HypreVector& operator=(const HypreVector&) = delete;
  ~HypreVector() { reset(); }

  void create(int n) {
    reset();
    check(HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &vector_), "HYPRE_IJVectorCreate");
    check(HYPRE_IJVectorSetObjectType(vector_, HYPRE_PARCSR), "HYPRE_IJVectorSetObjectType");
    check(HYPRE_IJVectorInitialize(vector_), "HYPRE_IJVectorInitialize");
    check(HYPRE_IJVectorAssemble(vector_), "HYPRE_IJVectorAssemble");
    void* object = nullptr;
    check(HYPRE_IJVectorGetObject(vector_, &object), "HYPRE_IJVectorGetObject");
    par_ = static_cast<HYPRE_ParVector>(object);
  }

  /// Copies values (n entries at rows indices) into the vector.
  void assign(const std::vector<HYPRE_BigInt>& indices, const double* values) {
    check(HYPRE_IJVectorInitialize(vector_), "HYPRE_IJVectorInitialize");
    check(HYPRE_IJVectorSetValues(vector_, static_cast<HYPRE_Int>(indices.size()), indices.data(), values),
          "HYPRE_IJVectorSetValues");
    check(HYPRE_IJVectorAssemble(vector_), "HYPRE_IJVectorAssemble");
  }

  void copyTo(const std::vector<HYPRE_BigInt>& indices, double* values) const {
    check(HYPRE_IJVectorGetValues(vector_, static_cast<HYPRE_Int>(indices.size()), indices.data(), values),
          "HYPRE_IJVectorGetValues");
  }

  HYPRE_ParVector par() const { return par_; }

 private:
  void reset() {
    if (vector_ != nullptr) HYPRE_IJVectorDestroy(vector_);
    vector_ = nullptr;
    par_ = nullptr;
  }

  HYPRE_IJVector vector_ = nullptr;
  HYPRE_ParVector par_ = nullptr;
};

/// hypre GMRES(k) with a BoomerAMG preconditioner on a hypre copy of the pressure matrix.
class BoomerAmgSolver final : public LinearSolver {
  using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

 public:
  // MPI and hypre start with the first compute(): a dry run or checkCase that only builds the
  // solver does not start them.
  explicit BoomerAmgSolver(const LinearSolverConfig& config) : config_(config) {}
  BoomerAmgSolver(const BoomerAmgSolver&) = delete;
  BoomerAmgSolver& operator=(const BoomerAmgSolver&) = delete;
  ~BoomerAmgSolver() override {
    destroySolvers();
    destroyMatrix();
  }

  void compute(const SparseMatrix& A) override {
    ensureMpiAndHypre();
    matrix_ = nullptr;
    destroySolvers();
    requireSquare(A, kName);
    const SparseMatrix& M = compressedView(A, storage_);
    {
      // hypre takes rows (CSR); the row-major copy is freed before the AMG set-up, the peak of memory.
      const RowMajorMatrix rows = M;
      requireUsableDiagonal(rows);
      if (!pattern_.matches(M)) createMatrix(rows, M);
      fillMatrix(rows);
    }
    setUpSolvers();
    ++factorisationCount_;
    matrix_ = &M;
  }

  SolveStats solve(const Vector& b, Vector& x) override {
    requireComputed(matrix_, b, kName);
    if (x.size() != b.size()) x = Vector::Zero(b.size());
    if (b.norm() == 0.0) x.setZero();  // the exact solution; hypre's relative test needs |b| > 0
    rhs_.assign(indices_, b.data());
    return iterateToTolerance(*matrix_, b, x, config_, kName, [&](int remaining, double, Vector& guess) {
      return runGmres(remaining, guess);
    });
  }

  std::string name() const override { return kName; }

 private:
  /// The AMG smoothers divide by the diagonal: a zero row is a singular matrix, a zero diagonal in a
  /// non-zero row is a matrix this backend cannot precondition.
  static void requireUsableDiagonal(const RowMajorMatrix& rows) {
    for (int row = 0; row < rows.outerSize(); ++row) {
      double diagonal = 0.0;
      bool empty = true;
      for (RowMajorMatrix::InnerIterator entry(rows, row); entry; ++entry) {
        if (entry.value() != 0.0) empty = false;
        if (entry.col() == row) diagonal = entry.value();
      }
      if (empty) throw NumericalError(singularMessage(kName, "row " + std::to_string(row) + " is zero"));
      if (diagonal == 0.0) {
        throw NumericalError(kName + ": zero diagonal in row " + std::to_string(row) +
                             " (the AMG smoothers need a non-zero diagonal; use UMFPACK or KLU)");
      }
    }
  }

  /// A new sparsity pattern: a new IJ matrix with the row sizes, and the vectors.
  void createMatrix(const RowMajorMatrix& rows, const SparseMatrix& M) {
    pattern_.clear();
    destroyMatrix();
    const int n = static_cast<int>(rows.rows());
    indices_.resize(static_cast<std::size_t>(n));
    std::iota(indices_.begin(), indices_.end(), 0);
    rowSizes_.resize(static_cast<std::size_t>(n));
    for (int row = 0; row < n; ++row) {
      rowSizes_[static_cast<std::size_t>(row)] = rows.outerIndexPtr()[row + 1] - rows.outerIndexPtr()[row];
    }
    check(HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &ijMatrix_), "HYPRE_IJMatrixCreate");
    check(HYPRE_IJMatrixSetObjectType(ijMatrix_, HYPRE_PARCSR), "HYPRE_IJMatrixSetObjectType");
    check(HYPRE_IJMatrixSetRowSizes(ijMatrix_, rowSizes_.data()), "HYPRE_IJMatrixSetRowSizes");
    rhs_.create(n);
    solution_.create(n);
    ++analysisCount_;
    pattern_.assign(M);
  }

  /// (Re)sets every coefficient of the IJ matrix; with a known pattern the storage is reused.
  void fillMatrix(const RowMajorMatrix& rows) {
    check(HYPRE_IJMatrixInitialize(ijMatrix_), "HYPRE_IJMatrixInitialize");
    check(HYPRE_IJMatrixSetValues(ijMatrix_, static_cast<HYPRE_Int>(indices_.size()), rowSizes_.data(),
                                  indices_.data(), rows.innerIndexPtr(), rows.valuePtr()),
          "HYPRE_IJMatrixSetValues");
    check(HYPRE_IJMatrixAssemble(ijMatrix_), "HYPRE_IJMatrixAssemble");
    void* object = nullptr;
    check(HYPRE_IJMatrixGetObject(ijMatrix_, &object), "HYPRE_IJMatrixGetObject");
    parMatrix_ = static_cast<HYPRE_ParCSRMatrix>(object);
  }

  /// BoomerAMG as a preconditioner (one V-cycle, no own tolerance) inside GMRES; the GMRES set-up
  /// builds the AMG hierarchy.
  void setUpSolvers() {
    const AmgSettings amg;
    check(HYPRE_BoomerAMGCreate(&amg_), "HYPRE_BoomerAMGCreate");
    HYPRE_BoomerAMGSetPrintLevel(amg_, 0);
    HYPRE_BoomerAMGSetCoarsenType(amg_, amg.coarsening);
    HYPRE_BoomerAMGSetInterpType(amg_, amg.interpolation);
    HYPRE_BoomerAMGSetPMaxElmts(amg_, amg.maxInterpolationElements);
    HYPRE_BoomerAMGSetStrongThreshold(amg_, amg.strongThreshold);
    HYPRE_BoomerAMGSetCycleRelaxType(amg_, amg.relaxDown, 1);
    HYPRE_BoomerAMGSetCycleRelaxType(amg_, amg.relaxUp, 2);
    HYPRE_BoomerAMGSetCycleRelaxType(amg_, amg.relaxCoarsest, 3);
    HYPRE_BoomerAMGSetNumSweeps(amg_, amg.sweeps);
    HYPRE_BoomerAMGSetMaxCoarseSize(amg_, amg.maxCoarseSize);
    HYPRE_BoomerAMGSetMaxIter(amg_, 1);
    HYPRE_BoomerAMGSetTol(amg_, 0.0);
    check(HYPRE_ParCSRGMRESCreate(MPI_COMM_SELF, &krylov_), "HYPRE_ParCSRGMRESCreate");
    // Restart length gmresRestart (default 50): with 20 GMRES stagnated on the damBreak template at
    // t = 0.325 s (residual 1e-2 after 1000 iterations), with 50 every step converged (at most 75
    // iterations). hypre allocates the k + 1 basis vectors at set-up: 8 (k + 1) bytes per particle.
    HYPRE_ParCSRGMRESSetKDim(krylov_, std::min(config_.gmresRestart, config_.maxIterations));
    HYPRE_ParCSRGMRESSetPrintLevel(krylov_, 0);
    HYPRE_ParCSRGMRESSetLogging(krylov_, 0);
    HYPRE_ParCSRGMRESSetAbsoluteTol(krylov_, 0.0);
    HYPRE_ParCSRGMRESSetPrecond(krylov_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg_);
    check(HYPRE_ParCSRGMRESSetup(krylov_, parMatrix_, rhs_.par(), solution_.par()), "BoomerAMG set-up");
  }

  /// One GMRES run from x of at most maxIterations iterations to the configured relative residual
  /// (hypre's test is |r| <= tol |b| on the true residual of right-preconditioned GMRES). Returns the
  /// iterations done; x holds the new iterate.
  int runGmres(int maxIterations, Vector& x) {
    solution_.assign(indices_, x.data());
    HYPRE_ParCSRGMRESSetTol(krylov_, config_.tolerance);
    HYPRE_ParCSRGMRESSetMaxIter(krylov_, maxIterations);
    check(HYPRE_ParCSRGMRESSolve(krylov_, parMatrix_, rhs_.par(), solution_.par()), "HYPRE_ParCSRGMRESSolve");
    HYPRE_Int iterations = 0;
    HYPRE_ParCSRGMRESGetNumIterations(krylov_, &iterations);
    solution_.copyTo(indices_, x.data());
    return iterations;
  }

  void destroySolvers() {
    if (krylov_ != nullptr) HYPRE_ParCSRGMRESDestroy(krylov_);
    if (amg_ != nullptr) HYPRE_BoomerAMGDestroy(amg_);
    krylov_ = nullptr;
    amg_ = nullptr;
  }

  void destroyMatrix() {
    if (ijMatrix_ != nullptr) HYPRE_IJMatrixDestroy(ijMatrix_);
    ijMatrix_ = nullptr;
    parMatrix_ = nullptr;
  }

  LinearSolverConfig config_;
  SparsityPattern pattern_;
  SparseMatrix storage_;
  const SparseMatrix* matrix_ = nullptr;
  std::vector<HYPRE_BigInt> indices_;  ///< 0, 1, ..., n - 1: the rows of this rank
  std::vector<HYPRE_Int> rowSizes_;    ///< non-zeros per row
  HYPRE_IJMatrix ijMatrix_ = nullptr;
  HYPRE_ParCSRMatrix parMatrix_ = nullptr;
  HypreVector rhs_;
  HypreVector solution_;
  HYPRE_Solver amg_ = nullptr;
  HYPRE_Solver krylov_ = nullptr;
};

}  // namespace

std::unique_ptr<LinearSolver> makeBoomerAmgSolver(const LinearSolverConfig& config) {
  return std::make_unique<BoomerAmgSolver>(config);
}

}  // namespace detail
}  // namespace mlpgr::linalg

#else  // no hypre in this build

namespace mlpgr::linalg {

bool boomerAmgAvailable() { return false; }

namespace detail {

std::unique_ptr<LinearSolver> makeBoomerAmgSolver(const LinearSolverConfig&) {
  throw InputError(
      "linear solver 'BoomerAMG' is not available: this build has no hypre (install the Debian package "
      "libhypre-dev and configure again)");
}

}  // namespace detail
}  // namespace mlpgr::linalg

#endif
