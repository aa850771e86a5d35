#include "linalg/UmfPackLu.hpp"

#include <umfpack.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <exception>
#include <mutex>
#include <optional>
#include <string>

#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "linalg/TwoWaySplit.hpp"

namespace mlpgr::linalg::detail {

static_assert(UMFPACK_CONTROL == UmfPackLu::kControlEntries, "the size of UMFPACK's Control array changed");

namespace {

/// UMFPACK's numeric factorisation and solve call the BLAS (dgemm, dtrsv, ...), and Debian's OpenMP
/// build of OpenBLAS hands out its work buffers from one pool: valgrind --tool=helgrind reports races
/// on it (blas_memory_alloc, no lock held) when a background factorisation (DirectSolvers.cpp) and
/// another solver's factorisation run at once. OpenBLAS documents its OpenMP build for callers inside
/// one OpenMP team, so whether or not the pool is guarded in a way helgrind cannot see, those calls
/// take turns here (no contention in a run: only the background thread factorises meanwhile).
std::mutex& blasCalls() {
  static std::mutex calls;
  return calls;
}

}  // namespace

UmfPackLu::UmfPackLu() {
  umfpack_di_defaults(control_);
  control_[UMFPACK_IRSTEP] = 0;
}

UmfPackLu::~UmfPackLu() {
  freeNumeric();
  freeSymbolic();
}

void UmfPackLu::freeNumeric() {
  if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
  numeric_ = nullptr;
  factorsCopied_ = false;  // the copy is of these factors
  for (auto& rows : sweepRows_) rows.clear();
}

void UmfPackLu::freeSymbolic() {
  if (symbolic_ != nullptr) umfpack_di_free_symbolic(&symbolic_);
  symbolic_ = nullptr;
}

bool UmfPackLu::analyse(const SparseMatrix& A) {
  freeNumeric();
  freeSymbolic();
  n_ = static_cast<int>(A.rows());
  columnPart_.clear();
  std::optional<TwoWaySplit> split;
  if (splitOrdering_) split = twoWaySplit(A);
  if (split) {  // the split's order for the columns, and the diagonal preferred as pivot
    double control[kControlEntries];
    std::copy(control_, control_ + kControlEntries, control);
    control[UMFPACK_ORDERING] = UMFPACK_ORDERING_GIVEN;
    control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
    status_ = umfpack_di_qsymbolic(n_, n_, A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(),
                                   split->order.data(), &symbolic_, control, nullptr);
    columnPart_ = std::move(split->part);
  } else {
    status_ = umfpack_di_symbolic(n_, n_, A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), &symbolic_,
                                  control_, nullptr);
  }
  if (status_ != UMFPACK_OK) {
    freeSymbolic();
    return false;
  }
  return true;
}

bool UmfPackLu::factorise(const SparseMatrix& A) {
  freeNumeric();
  if (symbolic_ == nullptr || A.rows() != n_) return false;
  const std::lock_guard<std::mutex> turn(blasCalls());
  status_ =
      umfpack_di_numeric(A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), symbolic_, &numeric_, control_, nullptr);
  if (status_ != UMFPACK_OK) {  // UMFPACK_WARNING_singular_matrix included
    freeNumeric();
    return false;
  }
  return true;
}

bool UmfPackLu::solve(const double* b, double* x) {
  if (numeric_ == nullptr) return false;
  solveIndexWork_.resize(static_cast<std::size_t>(n_));
  solveWork_.resize(5 * static_cast<std::size_t>(n_));
  // Iterative refinement is off, so UMFPACK reads neither A's arrays nor needs them (umfpack_solve.h).
  const std::lock_guard<std::mutex> turn(blasCalls());
  status_ = umfpack_di_wsolve(UMFPACK_A, nullptr, nullptr, nullptr, x, b, numeric_, control_, nullptr,
                              solveIndexWork_.data(), solveWork_.data());
  return status_ == UMFPACK_OK;
}

bool UmfPackLu::outOfMemory() const { return status_ == UMFPACK_ERROR_out_of_memory; }

std::string UmfPackLu::failure() const {
  switch (status_) {
    case UMFPACK_OK: return "";
    case UMFPACK_WARNING_singular_matrix: return "the matrix is singular";
    case UMFPACK_ERROR_out_of_memory:
      return "UMFPACK ran out of memory: the LU's fill exceeds the machine's memory or the 32-bit sizes of "
             "UMFPACK's int interface (UMFPACK_ERROR_out_of_memory)";
    default: return "UMFPACK status " + std::to_string(status_);
  }
}

namespace {

/// Drops the last entry of each of the n compressed rows (or columns) of `start`, `indices` and
/// `values`, which must be the diagonal, and rounds the others to single precision into `offDiagonal`.
/// Returns false when a row does not end with its diagonal.
bool splitOffDiagonal(std::vector<int>& start, std::vector<int>& indices, const std::vector<double>& values,
                      std::vector<float>& offDiagonal) {
  const std::size_t n = start.size() - 1;
  if (indices.size() < n) return false;
  offDiagonal.resize(indices.size() - n);
  int kept = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int begin = start[k], last = start[k + 1] - 1;
    if (last < begin || indices[static_cast<std::size_t>(last)] != static_cast<int>(k)) return false;
    start[k] = kept;
    for (int p = begin; p < last; ++p, ++kept) {
      indices[static_cast<std::size_t>(kept)] = indices[static_cast<std::size_t>(p)];
      offDiagonal[static_cast<std::size_t>(kept)] = static_cast<float>(values[static_cast<std::size_t>(p)]);
    }
  }
  start[n] = kept;
  indices.resize(static_cast<std::size_t>(kept));
  return true;
}

/// The strictly upper U by columns (start, rows, values) as the same entries by rows, into
/// rowStart / columns / rowValues (a counting sort; within a row the columns ascend).
void columnsToRows(const std::vector<int>& start, const std::vector<int>& rows, const std::vector<float>& values,
                   std::vector<int>& rowStart, std::vector<int>& columns, std::vector<float>& rowValues) {
  const std::size_t n = start.size() - 1;
  rowStart.assign(n + 1, 0);
  for (const int r : rows) ++rowStart[static_cast<std::size_t>(r) + 1];
  for (std::size_t k = 0; k < n; ++k) rowStart[k + 1] += rowStart[k];
  columns.resize(rows.size());
  rowValues.resize(rows.size());
  std::vector<int> next(rowStart.begin(), rowStart.end() - 1);
  for (std::size_t c = 0; c < n; ++c)
    for (int p = start[c]; p < start[c + 1]; ++p) {
      const auto slot = static_cast<std::size_t>(next[static_cast<std::size_t>(rows[static_cast<std::size_t>(p)])]++);
      columns[slot] = static_cast<int>(c);
      rowValues[slot] = values[static_cast<std::size_t>(p)];
    }
}

/// sum_p values[p] x[indices[p]] over [begin, end), in four interleaved partial sums: the sweeps'
/// rows are long (about 45 entries in the 16,841-particle benchmark), and one running sum would
/// wait on every addition. The order of the additions is not that of a plain loop (the sweeps are
/// a preconditioner held in single precision: their rounding is far above this one's).
double sparseDot(const float* values, const int* indices, int begin, int end, const double* x) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int p = begin;
  for (; p + 3 < end; p += 4) {
    s0 += double(values[p]) * x[indices[p]];
    s1 += double(values[p + 1]) * x[indices[p + 1]];
    s2 += double(values[p + 2]) * x[indices[p + 2]];
    s3 += double(values[p + 3]) * x[indices[p + 3]];
  }
  for (; p < end; ++p) s0 += double(values[p]) * x[indices[p]];
  return (s0 + s1) + (s2 + s3);
}

}  // namespace

void UmfPackLu::copyFactors() {
  int lEntries = 0, uEntries = 0, rows = 0, cols = 0, uDiagonalEntries = 0;
  if (umfpack_di_get_lunz(&lEntries, &uEntries, &rows, &cols, &uDiagonalEntries, numeric_) != UMFPACK_OK ||
      rows != n_ || cols != n_ || uDiagonalEntries != n_) {
    throw NumericalError("UMFPACK: the factors cannot be read back (umfpack_di_get_lunz)");
  }
  const auto n = static_cast<std::size_t>(n_);
  workspace_.resize(n);
  // L and U are read back independently (each umfpack_di_get_numeric call walks the factors, which
  // it only reads: valgrind --tool=helgrind finds no race between two calls on one Numeric from two
  // std::threads): on two threads when the caller's OpenMP regions have them (a factorisation done in
  // place; the background one runs single-threaded). 16,845 rows: 20 ms serial, 15 ms on two.
  // No exception may leave a section (std::bad_alloc): each is carried out and rethrown here.
  bool lowerCopied = false, upperCopied = false;
  std::exception_ptr lowerFailure, upperFailure;
  int reciprocal = 0;
#pragma omp parallel sections num_threads(2) if (threadCount() > 1)
  {
#pragma omp section
    try {
      lowerCopied = copyLower(lEntries, reciprocal);
    } catch (...) {
      lowerFailure = std::current_exception();
    }
#pragma omp section
    try {
      upperCopied = copyUpper(uEntries);
    } catch (...) {
      upperFailure = std::current_exception();
    }
  }
  if (lowerFailure) std::rethrow_exception(lowerFailure);
  if (upperFailure) std::rethrow_exception(upperFailure);
  if (!lowerCopied || !upperCopied)
    throw NumericalError("UMFPACK: the factors cannot be read back (umfpack_di_get_numeric)");
  const std::vector<double>& rowScale = workspace_;  // R, by original row (copyLower)
  pivotRowScale_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double scale = rowScale[static_cast<std::size_t>(rowPivots_[k])];
    pivotRowScale_[k] = reciprocal != 0 ? scale : 1.0 / scale;
  }
  planSweepsInTwo();
  factorsCopied_ = true;
}

void UmfPackLu::planSweepsInTwo() {
  for (auto& rows : sweepRows_) rows.clear();  // until the plan below holds: one thread
  if (columnPart_.size() != static_cast<std::size_t>(n_)) return;
  const auto n = static_cast<std::size_t>(n_);
  std::vector<signed char> pivotPart(n);
  for (std::size_t k = 0; k < n; ++k) pivotPart[k] = columnPart_[static_cast<std::size_t>(columnPivots_[k])];
  const auto firstSeparator = std::find(pivotPart.begin(), pivotPart.end(), TwoWaySplit::Separator);
  const auto start = static_cast<std::size_t>(firstSeparator - pivotPart.begin());
  // Pivots delayed past the separator (numerical pivoting) are swept with it. Before it, no entry of
  // L or U may link the halves, not even an explicit zero of a frontal matrix that held a separator
  // row: each half's pivot rows only read their own half (and, in U, the separator). A pivot row of
  // the other half (off-diagonal pivoting) fails at once.
  for (std::size_t k = 0; k < start; ++k) {
    if (columnPart_[static_cast<std::size_t>(rowPivots_[k])] != pivotPart[k]) return;
    for (int p = lRowStart_[k]; p < lRowStart_[k + 1]; ++p)
      if (pivotPart[static_cast<std::size_t>(lColumns_[static_cast<std::size_t>(p)])] != pivotPart[k]) return;
    for (int p = uRowStart_[k]; p < uRowStart_[k + 1]; ++p) {
      const auto j = static_cast<std::size_t>(uColumns_[static_cast<std::size_t>(p)]);
      if (j < start && pivotPart[j] != pivotPart[k]) return;
    }
  }
  std::vector<int> halves[2];
  for (std::size_t k = 0; k < start; ++k)
    halves[pivotPart[k] == TwoWaySplit::First ? 0 : 1].push_back(static_cast<int>(k));
  if (halves[0].empty() || halves[1].empty()) return;
  for (int half = 0; half < 2; ++half) sweepRows_[half] = std::move(halves[half]);
  separatorStart_ = static_cast<int>(start);
}

bool UmfPackLu::copyLower(int entries, int& reciprocal) {
  const auto n = static_cast<std::size_t>(n_);
  lRowStart_.resize(n + 1);
  lColumns_.resize(static_cast<std::size_t>(entries));
  rowPivots_.resize(n);
  columnPivots_.resize(n);
  uDiagonal_.resize(n);
  std::vector<double> staging(static_cast<std::size_t>(entries));  // UMFPACK returns double
  std::vector<double>& rowScale = workspace_;  // free until a solve
  // umfpack_get_numeric.h: the last entry of each row of L is its unit diagonal.
  return umfpack_di_get_numeric(lRowStart_.data(), lColumns_.data(), staging.data(), nullptr, nullptr,
                                nullptr, rowPivots_.data(), columnPivots_.data(), uDiagonal_.data(),
                                &reciprocal, rowScale.data(), numeric_) == UMFPACK_OK &&
         splitOffDiagonal(lRowStart_, lColumns_, staging, lOffDiagonal_);
}

bool UmfPackLu::copyUpper(int entries) {
  // U comes by columns; it is kept by rows only (the columns are staging, freed on return). The last
  // entry of each column is its diagonal (nonzero: a singular matrix fails factorise()).
  std::vector<int> columnStart(static_cast<std::size_t>(n_) + 1), rows(static_cast<std::size_t>(entries));
  std::vector<double> staging(static_cast<std::size_t>(entries));
  std::vector<float> offDiagonal;
  if (umfpack_di_get_numeric(nullptr, nullptr, nullptr, columnStart.data(), rows.data(), staging.data(),
                             nullptr, nullptr, nullptr, nullptr, nullptr, numeric_) != UMFPACK_OK ||
      !splitOffDiagonal(columnStart, rows, staging, offDiagonal))
    return false;
  columnsToRows(columnStart, rows, offDiagonal, uRowStart_, uColumns_, uRowOffDiagonal_);
  return true;
}

void UmfPackLu::prepareApproximateSolves() {
  if (numeric_ != nullptr && !factorsCopied_) copyFactors();
}

void UmfPackLu::approximateSolve(const double* b, double* x, int threads) {
  if (!factorsCopied_) copyFactors();
  double* y = workspace_.data();
  const auto forward = [&](int k) {  // L y = P R^-1 b, L by rows
    y[k] = pivotRowScale_[k] * b[rowPivots_[k]] -
           sparseDot(lOffDiagonal_.data(), lColumns_.data(), lRowStart_[k], lRowStart_[k + 1], y);
  };
  const auto backward = [&](int k) {  // U z = y in place, U by rows (reads only: no store to wait on)
    y[k] = (y[k] - sparseDot(uRowOffDiagonal_.data(), uColumns_.data(), uRowStart_[k], uRowStart_[k + 1], y)) /
           uDiagonal_[k];
    x[columnPivots_[k]] = y[k];
  };
  if (threads < 2 || !sweepsInTwo()) {
    for (int k = 0; k < n_; ++k) forward(k);
    for (int k = n_ - 1; k >= 0; --k) backward(k);
    return;
  }
#pragma omp parallel num_threads(2)
  {
#ifdef _OPENMP
    const int team = omp_get_num_threads(), me = omp_get_thread_num();
#else
    const int team = 1, me = 0;
#endif
    for (int half = me; half < 2; half += team)
      for (const int k : sweepRows_[half]) forward(k);
#pragma omp barrier
#pragma omp single
    {
      for (int k = separatorStart_; k < n_; ++k) forward(k);
      for (int k = n_ - 1; k >= separatorStart_; --k) backward(k);
    }  // implied barrier: the halves' rows of U read the separator's z
    for (int half = me; half < 2; half += team)
      for (auto k = sweepRows_[half].rbegin(); k != sweepRows_[half].rend(); ++k) backward(*k);
  }
}

}  // namespace mlpgr::linalg::detail
