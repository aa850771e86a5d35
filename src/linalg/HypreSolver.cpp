// Algebraic-multigrid backend: hypre's restarted GMRES preconditioned by one BoomerAMG V-cycle per
// iteration, on one MPI rank (MPI_COMM_SELF). compute() writes A into a hypre ParCSR matrix and
// builds the AMG hierarchy; solve() reuses both for any number of right-hand sides, starting from
// the x it is given (warm start). Convergence is judged on the true residual |A x - b| / |b|.
// Built only when CMake finds hypre (MLPGR_HAVE_HYPRE); otherwise asking for it is an InputError.
//
// Memory (the pressure solve is the largest user per particle; bytes per particle, 19 non-zeros per
// row): the ParCSR copy of A (12 per non-zero, ~230), the AMG hierarchy (operator complexity ~1.5),
// and the k + 1 GMRES basis vectors (8 each, 408 at k = 50). The matrix is written straight from
// Eigen's column-major arrays into hypre's CSR arrays (no row-major copy, no IJ interface with its
// auxiliary copy), and the sparsity pattern is compared with the live hypre matrix while writing
// (no copy of the pattern); the vectors are plain ParCSR vectors filled by copy.
// Settings and why: AmgSettings below, and GMRES(50) in setUpSolvers(). Measured alternatives with
// less memory (measured 2026-12-13, Release, 1 thread): GMRES(20), LGMRES(10-20, 3-5)
// and FlexGMRES(15) stagnated on the damBreak template; BiCGSTAB (~7 vectors, 0.36 KB/particle less)
// converged there but cost 6-15 % more CPU per step (two V-cycles per iteration); one level of
// aggressive coarsening with GMRES(30) (0.33 KB/particle less) converged there too but cost 7-20 %
// more (24 instead of 15.5 iterations on the tank). So the default stays GMRES(50), standard HMIS.
#include <string>

#include "core/Error.hpp"
#include "linalg/SolverBackends.hpp"

#ifdef MLPGR_HAVE_HYPRE

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_parcsr_mv.h>
#include <_hypre_parcsr_mv.h>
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

/// A hypre ParCSR vector of n entries on this rank (no IJ layer), created once per pattern.
class HypreVector {
 public:
  HypreVector() = default;
  HypreVector(const HypreVector&) = delete;
  HypreVector& operator=(const HypreVector&) = delete;
  ~HypreVector() { reset(); }

  void create(int n) {
    reset();
    HYPRE_BigInt partitioning[2] = {0, n};
    check(HYPRE_ParVectorCreate(MPI_COMM_SELF, n, partitioning, &vector_), "HYPRE_ParVectorCreate");
    check(HYPRE_ParVectorInitialize(vector_), "HYPRE_ParVectorInitialize");
  }

  int size() const { return vector_ == nullptr ? -1 : static_cast<int>(local()->size); }
  double* data() const { return hypre_VectorData(local()); }
  HYPRE_ParVector par() const { return vector_; }

 private:
  hypre_Vector* local() const { return hypre_ParVectorLocalVector(vector_); }

  void reset() {
    if (vector_ != nullptr) HYPRE_ParVectorDestroy(vector_);
    vector_ = nullptr;
  }

  HYPRE_ParVector vector_ = nullptr;
};

/// The pressure matrix as a hypre ParCSR matrix on one rank, written straight from the compressed
/// column-major Eigen matrix (no row-major copy, no IJ interface with its auxiliary copy): rows in
/// CSR order, the diagonal first in each row (hypre's smoothers read it there), the other entries in
/// increasing column order. The storage is reused while the row sizes stay the same; whether the
/// sparsity pattern changed is found by comparing with the live matrix while writing (no copy of it).
class HypreMatrix {
 public:
  HypreMatrix() = default;
  HypreMatrix(const HypreMatrix&) = delete;
  HypreMatrix& operator=(const HypreMatrix&) = delete;
  ~HypreMatrix() { reset(); }

  /// Copies the compressed square matrix A; returns true when its sparsity pattern differs from the
  /// previous one (or there was none).
  bool assign(const SparseMatrix& A) {
    const int n = static_cast<int>(A.rows());
    rowPointers(A, slots_);  // n + 1 entries, the only scratch array (kept: no allocation per step)
    const bool sameRows =
        matrix_ != nullptr && rows() == n && std::equal(slots_.begin(), slots_.end(), rowStart());
    if (!sameRows) {
      create(n, static_cast<int>(A.nonZeros()));
      std::copy(slots_.begin(), slots_.end(), rowStart());
    }
    firstFreeSlots(A, slots_);
    const bool sameColumns = scatter(A, slots_);
    return !(sameRows && sameColumns);
  }

  /// Row `row` of the CSR matrix: its entries are [begin, end) of columns() and values().
  int rows() const { return static_cast<int>(hypre_CSRMatrixNumRows(diag())); }
  const HYPRE_Int* rowStart() const { return hypre_CSRMatrixI(diag()); }
  const HYPRE_Int* columns() const { return hypre_CSRMatrixJ(diag()); }
  const double* values() const { return hypre_CSRMatrixData(diag()); }
  HYPRE_ParCSRMatrix par() const { return matrix_; }

  void reset() {
    if (matrix_ != nullptr) HYPRE_ParCSRMatrixDestroy(matrix_);
    matrix_ = nullptr;
  }

 private:
  hypre_CSRMatrix* diag() const { return hypre_ParCSRMatrixDiag(matrix_); }
  HYPRE_Int* rowStart() { return hypre_CSRMatrixI(diag()); }

  /// CSR row pointers of A (column-major) into `start`: a count of the entries in each row, then a
  /// prefix sum.
  static void rowPointers(const SparseMatrix& A, std::vector<HYPRE_Int>& start) {
    start.assign(static_cast<std::size_t>(A.rows()) + 1, 0);
    const int* inner = A.innerIndexPtr();
    for (Eigen::Index k = 0; k < A.nonZeros(); ++k) ++start[static_cast<std::size_t>(inner[k]) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
  }

  /// A new n x n matrix with nonZeros entries, all on this rank (no off-diagonal block).
  void create(int n, int nonZeros) {
    reset();
    HYPRE_BigInt starts[2] = {0, n};
    check(HYPRE_ParCSRMatrixCreate(MPI_COMM_SELF, n, n, starts, starts, 0, nonZeros, 0, &matrix_),
          "HYPRE_ParCSRMatrixCreate");
    check(HYPRE_ParCSRMatrixInitialize(matrix_), "HYPRE_ParCSRMatrixInitialize");
  }

  /// slots[row] = where the first entry of the row other than the diagonal goes: after the diagonal
  /// when the row stores one (entry (row, row) is in column row of A).
  void firstFreeSlots(const SparseMatrix& A, std::vector<HYPRE_Int>& slots) const {
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    for (int col = 0; col < A.outerSize(); ++col) {
      const bool hasDiagonal =
          std::find(inner + outer[col], inner + outer[col + 1], col) != inner + outer[col + 1];
      slots[static_cast<std::size_t>(col)] = rowStart()[col] + (hasDiagonal ? 1 : 0);
    }
  }

  /// Writes every entry of A to its CSR position; returns true when each column index was already
  /// there (the same pattern as the matrix held before).
  bool scatter(const SparseMatrix& A, std::vector<HYPRE_Int>& slots) {
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const double* value = A.valuePtr();
    HYPRE_Int* column = hypre_CSRMatrixJ(diag());
    double* data = hypre_CSRMatrixData(diag());
    bool same = true;
    for (int col = 0; col < A.outerSize(); ++col) {
      for (int k = outer[col]; k < outer[col + 1]; ++k) {
        const int row = inner[k];
        const HYPRE_Int position = row == col ? rowStart()[row] : slots[static_cast<std::size_t>(row)]++;
        same = same && column[position] == col;
        column[position] = col;
        data[position] = value[k];
      }
    }
    hypre_ParCSRMatrixSetNumNonzeros(matrix_);
    hypre_ParCSRMatrixSetDNumNonzeros(matrix_);
    return same;
  }

  HYPRE_ParCSRMatrix matrix_ = nullptr;
  std::vector<HYPRE_Int> slots_;  ///< row pointers of the incoming matrix, then each row's fill cursor
};

/// hypre GMRES(k) with a BoomerAMG preconditioner on a hypre copy of the pressure matrix.
class BoomerAmgSolver final : public LinearSolver {
 public:
  // MPI and hypre start with the first compute(): a dry run or checkCase that only builds the
  // solver does not start them.
  explicit BoomerAmgSolver(const LinearSolverConfig& config) : config_(config) {}
  BoomerAmgSolver(const BoomerAmgSolver&) = delete;
  BoomerAmgSolver& operator=(const BoomerAmgSolver&) = delete;
  ~BoomerAmgSolver() override { destroySolvers(); }

  void compute(const SparseMatrix& A) override {
    ensureMpiAndHypre();
    matrix_ = nullptr;
    destroySolvers();
    requireSquare(A, kName);
    const SparseMatrix& M = compressedView(A, storage_);
    if (hypreMatrix_.assign(M)) ++analysisCount_;
    requireUsableDiagonal();
    if (rhs_.size() != M.rows()) {
      rhs_.create(static_cast<int>(M.rows()));
      solution_.create(static_cast<int>(M.rows()));
    }
    setUpSolvers();
    ++factorisationCount_;
    matrix_ = &M;
  }

  SolveStats solve(const Vector& b, Vector& x) override {
    requireComputed(matrix_, b, kName);
    if (x.size() != b.size()) x = Vector::Zero(b.size());
    if (b.norm() == 0.0) x.setZero();  // the exact solution; hypre's relative test needs |b| > 0
    std::copy(b.data(), b.data() + b.size(), rhs_.data());
    return iterateToTolerance(*matrix_, b, x, config_, kName, [&](int remaining, double, Vector& guess) {
      return runGmres(remaining, guess);
    });
  }

  std::string name() const override { return kName; }

 private:
  /// The AMG smoothers divide by the diagonal: a zero row is a singular matrix, a zero diagonal in a
  /// non-zero row is a matrix this backend cannot precondition. Read from the hypre copy (diagonal
  /// first in each row that stores one).
  void requireUsableDiagonal() const {
    const HYPRE_Int* start = hypreMatrix_.rowStart();
    const HYPRE_Int* column = hypreMatrix_.columns();
    const double* value = hypreMatrix_.values();
    for (int row = 0; row < hypreMatrix_.rows(); ++row) {
      const bool empty =
          std::all_of(value + start[row], value + start[row + 1], [](double v) { return v == 0.0; });
      if (empty) throw NumericalError(singularMessage(kName, "row " + std::to_string(row) + " is zero"));
      if (column[start[row]] != row || value[start[row]] == 0.0) {
        throw NumericalError(kName + ": zero diagonal in row " + std::to_string(row) +
                             " (the AMG smoothers need a non-zero diagonal; use UMFPACK or KLU)");
      }
    }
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
    // t = 0.3 s (residual 1e-2 after 1000 iterations), with 50 every step converged (at most 76
    // iterations). hypre allocates and zeroes the k + 1 basis vectors at set-up: 8 (k + 1) bytes per
    // particle (0.41 KB at k = 50), whatever the iterations.
    HYPRE_ParCSRGMRESSetKDim(krylov_, std::min(config_.gmresRestart, config_.maxIterations));
    HYPRE_ParCSRGMRESSetPrintLevel(krylov_, 0);
    HYPRE_ParCSRGMRESSetLogging(krylov_, 0);
    HYPRE_ParCSRGMRESSetAbsoluteTol(krylov_, 0.0);
    HYPRE_ParCSRGMRESSetPrecond(krylov_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg_);
    check(HYPRE_ParCSRGMRESSetup(krylov_, hypreMatrix_.par(), rhs_.par(), solution_.par()),
          "BoomerAMG set-up");
  }

  /// One GMRES run from x of at most maxIterations iterations to the configured relative residual
  /// (hypre's test is |r| <= tol |b| on the true residual of right-preconditioned GMRES). Returns the
  /// iterations done; x holds the new iterate.
  int runGmres(int maxIterations, Vector& x) {
    std::copy(x.data(), x.data() + x.size(), solution_.data());
    HYPRE_ParCSRGMRESSetTol(krylov_, config_.tolerance);
    HYPRE_ParCSRGMRESSetMaxIter(krylov_, maxIterations);
    check(HYPRE_ParCSRGMRESSolve(krylov_, hypreMatrix_.par(), rhs_.par(), solution_.par()),
          "HYPRE_ParCSRGMRESSolve");
    HYPRE_Int iterations = 0;
    HYPRE_ParCSRGMRESGetNumIterations(krylov_, &iterations);
    std::copy(solution_.data(), solution_.data() + x.size(), x.data());
    return iterations;
  }

  void destroySolvers() {
    if (krylov_ != nullptr) HYPRE_ParCSRGMRESDestroy(krylov_);
    if (amg_ != nullptr) HYPRE_BoomerAMGDestroy(amg_);
    krylov_ = nullptr;
    amg_ = nullptr;
  }

  LinearSolverConfig config_;
  SparseMatrix storage_;
  const SparseMatrix* matrix_ = nullptr;
  HypreMatrix hypreMatrix_;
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
