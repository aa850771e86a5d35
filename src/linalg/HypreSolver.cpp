// Algebraic-multigrid backend: hypre's restarted GMRES (or BiCGSTAB, krylovSolver) preconditioned by
// one BoomerAMG V-cycle per iteration, on one MPI rank (MPI_COMM_SELF). compute() hands A to hypre as
// a ParCSR matrix and builds the AMG hierarchy; solve() reuses both for any number of right-hand
// sides, starting from the x it is given (warm start). Convergence is judged on the true residual
// |A x - b| / |b|. Built only when CMake finds hypre (MLPGR_HAVE_HYPRE); otherwise asking for it is
// an InputError.
//
// Memory (the pressure solve is the largest user per particle; bytes per particle, 19 non-zeros per
// row): no copy of A: hypre's ParCSR matrix points at the compressed rows of an AssembledMatrix
// (PressureEquation's, diagonal first in each row), which then never builds its column-major form;
// only compute(const SparseMatrix&) makes a row copy (12 per non-zero). hypre's vectors b and x
// point at the caller's. What hypre allocates: the AMG hierarchy (operator complexity ~1.5) and the
// Krylov vectors, k + 1 GMRES basis vectors (8 each, 408 at k = 50) or BiCGSTAB's 7.
// Settings and why: AmgSettings below, and GMRES(50) in setUpSolvers(). Measured alternatives with
// less memory (2026-12-13, Release, 1 thread): GMRES(20), LGMRES(10-20, 3-5) and FlexGMRES(15)
// stagnated on the damBreak template; BiCGSTAB (krylovSolver BiCGSTAB, 0.37 KB/particle less)
// converges on the damBreak and solitaryWaveFlatBed templates, pressures as GMRES's to 2e-9, but its
// iterations are erratic (up to 177, two V-cycles each, where GMRES needs at most 75) and it costs
// about 20 % more CPU there; one level of aggressive coarsening with GMRES(30) (0.33 KB/particle
// less) cost 7-20 % more. So the default stays GMRES(50), standard HMIS.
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

/// hypre's relax type 6: hybrid symmetric Gauss-Seidel (a forward then a backward sweep), used down
/// and up with smoother symGaussSeidel.
constexpr int kSymmetricGaussSeidel = 6;

/// BoomerAMG settings for the 2D pressure matrix (a non-symmetric Poisson-like operator with ~20
/// non-zeros per row, Dirichlet rows p = 0 at the surface, gradient rows at the walls): HMIS
/// coarsening with extended+i interpolation truncated to 4 entries per row keeps the coarse
/// operators sparse (operator complexity 1.52 at 1e4 particles); Falgout coarsening with classical
/// interpolation stagnated on this matrix (residual 0.99 after 1000 iterations at 1e5 particles).
/// Hybrid Gauss-Seidel smoothing (plain Gauss-Seidel on one rank), strength threshold 0.25 (the 2D
/// value; `smoother symGaussSeidel` replaces both sweeps by kSymmetricGaussSeidel). Measurements in
/// benchmarks/README.md, "Algebraic multigrid (hypre BoomerAMG)".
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
        throw NumericalError("BoomerAMG: MPI_Init failed (hypre is built with MPI)");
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
  throw NumericalError(std::string("BoomerAMG: ") + call + " failed (hypre error " +
                       std::to_string(withoutConvergence) + ": " + description + ")");
}

/// A hypre ParCSR vector of n entries on this rank (no IJ layer) over an array held elsewhere (no
/// copy, hypre frees nothing): the caller's right-hand side and iterate during a solve, no array
/// (null) during the set-up, which uses the vectors' sizes only. Created once per size.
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
    hypre_VectorOwnsData(local()) = 0;  // no hypre_ParVectorInitialize: it would allocate the array
  }

  /// Points the vector at n entries from `data` (non-const for hypre; a right-hand side is only read).
  void attach(double* data) { hypre_VectorData(local()) = data; }
  int size() const { return vector_ == nullptr ? -1 : static_cast<int>(local()->size); }
  HYPRE_ParVector par() const { return vector_; }

 private:
  hypre_Vector* local() const { return hypre_ParVectorLocalVector(vector_); }

  void reset() {
    if (vector_ != nullptr) {
      attach(nullptr);
      HYPRE_ParVectorDestroy(vector_);
    }
    vector_ = nullptr;
  }

  HYPRE_ParVector vector_ = nullptr;
};

/// A hypre ParCSR matrix on one rank whose diagonal block points at compressed-row arrays held
/// elsewhere (no copy): hypre reads them in place and frees none of them. The arrays must have each
/// row's diagonal first (hypre's smoothers read it there) and stay alive and unchanged while the
/// matrix is in use.
class HypreMatrix {
 public:
  HypreMatrix() = default;
  HypreMatrix(const HypreMatrix&) = delete;
  HypreMatrix& operator=(const HypreMatrix&) = delete;
  ~HypreMatrix() { reset(); }

  /// Points the matrix at A's arrays (a new hypre matrix only when the size changes).
  void point(const CsrView& A) {
    if (matrix_ == nullptr || rows() != A.rows) create(A);
    hypre_CSRMatrix* d = diag();
    attachRows(d, A);
    hypre_CSRMatrixNumNonzeros(d) = A.nonZeros();
    forgetRowsWithEntries(d);
    hypre_ParCSRMatrixSetNumNonzeros(matrix_);
    hypre_ParCSRMatrixSetDNumNonzeros(matrix_);
  }

  int rows() const { return static_cast<int>(hypre_CSRMatrixNumRows(diag())); }
  HYPRE_ParCSRMatrix par() const { return matrix_; }

  void reset() {
    if (matrix_ == nullptr) return;
    // hypre_CSRMatrixDestroy frees the row pointers even when it does not own the data: they are ours.
    hypre_CSRMatrix* d = diag();
    hypre_CSRMatrixI(d) = nullptr;
    hypre_CSRMatrixJ(d) = nullptr;
    hypre_CSRMatrixData(d) = nullptr;
    HYPRE_ParCSRMatrixDestroy(matrix_);
    matrix_ = nullptr;
  }

 private:
  hypre_CSRMatrix* diag() const { return hypre_ParCSRMatrixDiag(matrix_); }

  /// A new n x n matrix, all on this rank (no off-diagonal block); its diagonal block gets A's arrays
  /// before hypre initialises it, so hypre allocates none for them.
  void create(const CsrView& A) {
    reset();
    HYPRE_BigInt starts[2] = {0, A.rows};
    check(
        HYPRE_ParCSRMatrixCreate(MPI_COMM_SELF, A.rows, A.rows, starts, starts, 0, A.nonZeros(), 0, &matrix_),
        "HYPRE_ParCSRMatrixCreate");
    attachRows(diag(), A);
    check(HYPRE_ParCSRMatrixInitialize(matrix_), "HYPRE_ParCSRMatrixInitialize");
  }

  /// Points the block d at A's arrays, which hypre must not free. hypre takes non-const pointers; it
  /// only reads A (test UsesTheAssembledRowsInPlaceAndLeavesThemUnchanged).
  static void attachRows(hypre_CSRMatrix* d, const CsrView& A) {
    hypre_CSRMatrixI(d) = const_cast<HYPRE_Int*>(A.rowStart);
    hypre_CSRMatrixJ(d) = const_cast<HYPRE_Int*>(A.columns);
    hypre_CSRMatrixData(d) = const_cast<double*>(A.values);
    hypre_CSRMatrixOwnsData(d) = 0;
  }

  /// A list of the non-empty rows hypre may have kept from the previous pattern is dropped.
  static void forgetRowsWithEntries(hypre_CSRMatrix* d) {
    if (hypre_CSRMatrixRownnz(d) != nullptr) hypre_TFree(hypre_CSRMatrixRownnz(d), HYPRE_MEMORY_HOST);
    hypre_CSRMatrixRownnz(d) = nullptr;
    hypre_CSRMatrixNumRownnz(d) = hypre_CSRMatrixNumRows(d);
  }

  HYPRE_ParCSRMatrix matrix_ = nullptr;
};

/// Compressed rows of a column-major Eigen matrix, diagonal first in each row and the other entries
/// in increasing column order: the copy that compute(const SparseMatrix&) hands to hypre (an
/// AssembledMatrix needs none). Its arrays keep their capacity from one call to the next.
class RowCopy {
 public:
  CsrView assign(const SparseMatrix& A) {
    rowPointers(A);
    columns_.resize(static_cast<std::size_t>(A.nonZeros()));
    values_.resize(columns_.size());
    firstFreeSlots(A);
    scatter(A);
    return CsrView{static_cast<int>(A.rows()), start_.data(), columns_.data(), values_.data()};
  }

 private:
  /// CSR row pointers of A: a count of the entries in each row, then a prefix sum.
  void rowPointers(const SparseMatrix& A) {
    start_.assign(static_cast<std::size_t>(A.rows()) + 1, 0);
    const int* inner = A.innerIndexPtr();
    for (Eigen::Index k = 0; k < A.nonZeros(); ++k) ++start_[static_cast<std::size_t>(inner[k]) + 1];
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
  }

  /// slots_[row] = where the first entry of the row other than the diagonal goes: after the diagonal
  /// when the row stores one (entry (row, row) is in column row of A).
  void firstFreeSlots(const SparseMatrix& A) {
    slots_.resize(static_cast<std::size_t>(A.rows()));
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    for (int col = 0; col < A.outerSize(); ++col) {
      const bool hasDiagonal =
          std::find(inner + outer[col], inner + outer[col + 1], col) != inner + outer[col + 1];
      slots_[static_cast<std::size_t>(col)] = start_[static_cast<std::size_t>(col)] + (hasDiagonal ? 1 : 0);
    }
  }

  /// Writes every entry of A to its CSR position (columns visited in order: increasing within a row).
  void scatter(const SparseMatrix& A) {
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const double* value = A.valuePtr();
    for (int col = 0; col < A.outerSize(); ++col) {
      for (int k = outer[col]; k < outer[col + 1]; ++k) {
        const auto row = static_cast<std::size_t>(inner[k]);
        const auto position =
            static_cast<std::size_t>(row == static_cast<std::size_t>(col) ? start_[row] : slots_[row]++);
        columns_[position] = col;
        values_[position] = value[k];
      }
    }
  }

  std::vector<HYPRE_Int> start_;
  std::vector<HYPRE_Int> slots_;  ///< each row's fill cursor
  std::vector<HYPRE_Int> columns_;
  std::vector<double> values_;
};

/// The hypre Krylov method around BoomerAMG: GMRES(k) or BiCGSTAB, through the same calls.
struct HypreKrylov {
  using SetUpOrSolve = HYPRE_Int (*)(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector);
  std::string name;
  HYPRE_Int (*create)(MPI_Comm, HYPRE_Solver*);
  HYPRE_Int (*destroy)(HYPRE_Solver);
  SetUpOrSolve setUp;
  SetUpOrSolve solve;
  HYPRE_Int (*setTolerance)(HYPRE_Solver, HYPRE_Real);
  HYPRE_Int (*setAbsoluteTolerance)(HYPRE_Solver, HYPRE_Real);
  HYPRE_Int (*setMaxIterations)(HYPRE_Solver, HYPRE_Int);
  HYPRE_Int (*setPreconditioner)(HYPRE_Solver, HYPRE_PtrToParSolverFcn, HYPRE_PtrToParSolverFcn,
                                 HYPRE_Solver);
  HYPRE_Int (*setPrintLevel)(HYPRE_Solver, HYPRE_Int);
  HYPRE_Int (*setLogging)(HYPRE_Solver, HYPRE_Int);
  HYPRE_Int (*iterations)(HYPRE_Solver, HYPRE_Int*);
};

const HypreKrylov& hypreKrylov(AmgKrylov kind) {
  static const HypreKrylov gmres{"GMRES",
                                 HYPRE_ParCSRGMRESCreate,
                                 HYPRE_ParCSRGMRESDestroy,
                                 HYPRE_ParCSRGMRESSetup,
                                 HYPRE_ParCSRGMRESSolve,
                                 HYPRE_ParCSRGMRESSetTol,
                                 HYPRE_ParCSRGMRESSetAbsoluteTol,
                                 HYPRE_ParCSRGMRESSetMaxIter,
                                 HYPRE_ParCSRGMRESSetPrecond,
                                 HYPRE_ParCSRGMRESSetPrintLevel,
                                 HYPRE_ParCSRGMRESSetLogging,
                                 HYPRE_ParCSRGMRESGetNumIterations};
  static const HypreKrylov bicgstab{"BiCGSTAB",
                                    HYPRE_ParCSRBiCGSTABCreate,
                                    HYPRE_ParCSRBiCGSTABDestroy,
                                    HYPRE_ParCSRBiCGSTABSetup,
                                    HYPRE_ParCSRBiCGSTABSolve,
                                    HYPRE_ParCSRBiCGSTABSetTol,
                                    HYPRE_ParCSRBiCGSTABSetAbsoluteTol,
                                    HYPRE_ParCSRBiCGSTABSetMaxIter,
                                    HYPRE_ParCSRBiCGSTABSetPrecond,
                                    HYPRE_ParCSRBiCGSTABSetPrintLevel,
                                    HYPRE_ParCSRBiCGSTABSetLogging,
                                    HYPRE_ParCSRBiCGSTABGetNumIterations};
  return kind == AmgKrylov::BiCgStab ? bicgstab : gmres;
}

/// hypre GMRES(k) or BiCGSTAB with a BoomerAMG preconditioner, on the caller's compressed rows
/// (AssembledMatrix) or on a row copy of a column-major matrix.
///
/// With reuseFactorisation N > 0 a hierarchy serves up to N later compute() calls of matrices of its
/// size, as the kept LU of the direct solvers does: the hypre matrix that is the hierarchy's finest
/// level is pointed at the new rows, so the Krylov method and the finest smoother work on the new
/// matrix, and only the interpolation and the coarse operators are those of the old one. The set-up
/// (coarsening, interpolation, Galerkin products) is most of a BoomerAMG step on large particle sets
/// (about 35 % of the breakingWaveElasticPlate step at 86,600 particles, perf). It is rebuilt after N
/// calls, after a solve needing more than reuseIterations, at once when a solve fails within
/// max(2 reuseIterations, 10) iterations (the solve then starts again from the caller's guess), and
/// for a matrix of another size.
class BoomerAmgSolver final : public LinearSolver {
 public:
  // MPI and hypre start with the first compute(): a dry run or checkCase that only builds the
  // solver does not start them.
  explicit BoomerAmgSolver(const LinearSolverConfig& config)
      : config_(config),
        krylov_(hypreKrylov(config.amgKrylov)),
        name_(krylov_.name + "/BoomerAMG"),
        kept_(config),
        laggedConfig_(laggedConfig(config, kept_)) {}
  BoomerAmgSolver(const BoomerAmgSolver&) = delete;
  BoomerAmgSolver& operator=(const BoomerAmgSolver&) = delete;
  ~BoomerAmgSolver() override { destroySolvers(); }

  void compute(const SparseMatrix& A) override {
    prepare();
    requireSquare(A, name_);
    const SparseMatrix& M = compressedView(A, storage_);
    setUp(rowCopy_.assign(M));
  }

  using LinearSolver::solve;
  SolveStats solve(const Vector& b, Vector& x, const SolveTarget& target) override {
    requireComputed(computed_, rows_.rows, b, name_);
    if (x.size() != b.size()) x = Vector::Zero(b.size());
    if (b.norm() == 0.0) x.setZero();  // the exact solution; hypre's relative test needs |b| > 0
    SolveStats stats =
        kept_.lagging() ? solveWithKeptHierarchy(b, x, target) : krylovSolve(b, x, config_, target);
    stats.factorisations = factorisationCount_;  // the AMG set-ups so far
    return stats;
  }

  std::string name() const override { return name_; }

  /// Its coarse operators P^T A P add fine rows: on the raw MLPG_R rows (inner rows of order -16/dx^2,
  /// Neumann rows of order +1/dx) the wall and plate rows are lost in their sums. elasticGate's impact
  /// (t = 0.05 s, tolerance 1e-10): 29 GMRES iterations per solve raw, 16 equilibrated (11 against 20
  /// with smoother symGaussSeidel).
  bool wantsEquilibratedRows() const override { return true; }

  void startAfresh() override {
    kept_.renewNext();  // a kept hierarchy serves no later matrix
    pattern_.clear();
  }

 protected:
  void computeAssembled(const AssembledMatrix& A) override {
    prepare();
    if (A.rows() == 0) throw NumericalError(name_ + ": the matrix must be square and non-empty, got 0 x 0");
    setUp(A.csr());
  }

 private:
  void prepare() {
    ensureMpiAndHypre();
    computed_ = false;
  }

  /// The configuration of a solve with a kept hierarchy: at most the kept set-up's lagged limit of
  /// iterations, as the direct solvers' GMRES on a kept LU (and no more than maxIterations).
  static LinearSolverConfig laggedConfig(const LinearSolverConfig& config, const KeptSetUp& kept) {
    LinearSolverConfig lagged = config;
    lagged.maxIterations = std::min(config.maxIterations, kept.laggedIterationLimit());
    return lagged;
  }

  /// Points hypre at the rows A (kept until the next compute()), checks the diagonal, and builds the
  /// AMG hierarchy, or keeps the previous one (reuseFactorisation: its coarse levels then come from
  /// an earlier matrix, while its finest level, the smoother and the Krylov method use A).
  void setUp(const CsrView& A) {
    const bool keep = kept_.mayServe(A.rows);
    if (!keep) destroySolvers();  // before the matrix it points at may be re-created
    rows_ = A;
    if (!pattern_.matches(A)) {
      ++analysisCount_;
      pattern_.assign(A);
    }
    requireUsableDiagonal();
    hypreMatrix_.point(A);  // the same hypre matrix for the same size: a kept hierarchy's finest level
    if (rhs_.size() != A.rows) {
      rhs_.create(A.rows);
      solution_.create(A.rows);
    }
    if (keep)
      kept_.serve();
    else
      buildHierarchy();
    computed_ = true;
  }

  void buildHierarchy() {
    kept_.discard();
    destroySolvers();
    setUpSolvers();
    ++factorisationCount_;
    kept_.made(rows_.rows);
  }

  /// A solve with a kept hierarchy (reuseFactorisation): one that needs more than reuseIterations
  /// makes the next compute() build afresh; one that fails within the lagged limit rebuilds now, on
  /// this matrix, and starts again from the caller's guess.
  SolveStats solveWithKeptHierarchy(const Vector& b, Vector& x, const SolveTarget& target) {
    guess_ = x;
    try {
      const SolveStats stats = krylovSolve(b, x, laggedConfig_, target);
      kept_.laggedSolveTook(stats.iterations);
      return stats;
    } catch (const NumericalError&) {
      x = guess_;
      buildHierarchy();
    }
    return krylovSolve(b, x, config_, target);
  }

  /// The Krylov method to config's tolerance (or target) within its maxIterations (throws when not
  /// converged).
  SolveStats krylovSolve(const Vector& b, Vector& x, const LinearSolverConfig& config,
                         const SolveTarget& target) {
    rhs_.attach(const_cast<double*>(b.data()));  // hypre's Krylov methods only read b
    struct Detach {
      HypreVector& v;
      ~Detach() { v.attach(nullptr); }
    } detach{rhs_};
    // GMRES runs one restart cycle a pass, so that an iterate gone non-finite (a V-cycle that
    // overflows) stops the solve after one cycle rather than after maxIterations: hypre's GMRES does
    // not test its residual norm for NaN. A pass ends where hypre would restart anyway.
    const int passLimit = config_.amgKrylov == AmgKrylov::Gmres ? config_.gmresRestart : config.maxIterations;
    return iterateToTolerance(rows_, b, x, config, target, name_,
                              [&](int remaining, double, double stop, Vector& guess) {
      return runKrylov(std::min(remaining, passLimit), stop, guess);
    });
  }

  /// The AMG smoothers divide by the diagonal: a zero row is a singular matrix, a zero diagonal in a
  /// non-zero row (or none stored first in the row) is a matrix this backend cannot precondition.
  void requireUsableDiagonal() const {
    for (int row = 0; row < rows_.rows; ++row) {
      const double* first = rows_.values + rows_.rowStart[row];
      const double* last = rows_.values + rows_.rowStart[row + 1];
      if (std::all_of(first, last, [](double v) { return v == 0.0; }))
        throw NumericalError(singularMessage(name_, "row " + std::to_string(row) + " is zero"));
      if (rows_.columns[rows_.rowStart[row]] != row || *first == 0.0) {
        throw NumericalError(name_ + ": zero diagonal in row " + std::to_string(row) +
                             " (the AMG smoothers need a non-zero diagonal; use UMFPACK or KLU)");
      }
    }
  }

  /// BoomerAMG as a preconditioner (one V-cycle, no own tolerance) inside the Krylov method; the
  /// Krylov set-up builds the AMG hierarchy.
  void setUpSolvers() {
    AmgSettings amg;
    if (config_.amgSmoother == AmgSmoother::SymGaussSeidel)
      amg.relaxDown = amg.relaxUp = kSymmetricGaussSeidel;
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
    check(krylov_.create(MPI_COMM_SELF, &solver_), "HYPRE Krylov create");
    if (config_.amgKrylov == AmgKrylov::Gmres) {
      // Restart length gmresRestart (default 50): with 20 GMRES stagnated on the damBreak template at
      // t = 0.3 s (residual 1e-2 after 1000 iterations), with 50 every step converged (at most 76
      // iterations). hypre allocates and zeroes the k + 1 basis vectors at set-up: 8 (k + 1) bytes
      // per particle (0.41 KB at k = 50), whatever the iterations. BiCGSTAB keeps 7 vectors.
      HYPRE_ParCSRGMRESSetKDim(solver_, std::min(config_.gmresRestart, config_.maxIterations));
    }
    krylov_.setPrintLevel(solver_, 0);
    krylov_.setLogging(solver_, 0);
    krylov_.setAbsoluteTolerance(solver_, 0.0);
    krylov_.setPreconditioner(solver_, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg_);
    check(krylov_.setUp(solver_, hypreMatrix_.par(), rhs_.par(), solution_.par()), "BoomerAMG set-up");
  }

  /// One Krylov run from x of at most maxIterations iterations, in place, to the configured relative
  /// residual (hypre's test is |r| <= tol |b|, on the true residual for right-preconditioned GMRES and on
  /// BiCGSTAB's recursive one; iterateToTolerance judges the true one). Returns the iterations done;
  /// x holds the new iterate.
  int runKrylov(int maxIterations, double tolerance, Vector& x) {
    solution_.attach(x.data());  // hypre iterates in x itself
    krylov_.setTolerance(solver_, tolerance);
    krylov_.setMaxIterations(solver_, maxIterations);
    check(krylov_.solve(solver_, hypreMatrix_.par(), rhs_.par(), solution_.par()), "HYPRE Krylov solve");
    HYPRE_Int iterations = 0;
    krylov_.iterations(solver_, &iterations);
    solution_.attach(nullptr);
    return iterations;
  }

  void destroySolvers() {
    if (solver_ != nullptr) krylov_.destroy(solver_);
    if (amg_ != nullptr) HYPRE_BoomerAMGDestroy(amg_);
    solver_ = nullptr;
    amg_ = nullptr;
  }

  LinearSolverConfig config_;
  const HypreKrylov& krylov_;
  std::string name_;
  SparseMatrix storage_;     ///< compressed copy of an uncompressed column-major input
  RowCopy rowCopy_;          ///< rows of a column-major input
  CsrView rows_;             ///< the rows hypre reads (the caller's or rowCopy_'s)
  SparsityPattern pattern_;  ///< of rows_, to count the analyses
  bool computed_ = false;
  HypreMatrix hypreMatrix_;
  HypreVector rhs_;       ///< over the right-hand side of the current solve
  HypreVector solution_;  ///< over the iterate of the current solve
  HYPRE_Solver amg_ = nullptr;
  HYPRE_Solver solver_ = nullptr;
  KeptSetUp kept_;                   ///< whether the hierarchy may serve the next matrix
  LinearSolverConfig laggedConfig_;  ///< solves with a kept hierarchy
  Vector guess_;                     ///< the caller's guess, for a solve restarted after a rebuild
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
