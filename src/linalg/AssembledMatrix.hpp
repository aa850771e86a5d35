#pragma once
// AssembledMatrix: a square sparse matrix held once, as compressed rows (CSR), by the code that
// assembles it. Rows are written in parallel into slots of a capacity known beforehand (row i by one
// thread), then compacted in place; the arrays keep their capacity from one assembly to the next (no
// allocation once the largest matrix has been seen). A backend that reads rows (hypre) uses the CSR
// arrays in place; one that needs columns (UMFPACK, KLU, Eigen's Krylov solvers) gets the
// column-major form csc(), built on its first request after an assembly and kept (so a run whose
// backend reads rows never holds a second copy of the matrix). Dimensionless container: the values
// carry the units of the equations they hold.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/Error.hpp"
#include "linalg/LinearSolver.hpp"

namespace mlpgr::linalg {

/// Read-only compressed rows of an n x n matrix: row r holds entries [rowStart[r], rowStart[r + 1])
/// of columns and values; the diagonal, when the row stores it, comes first.
struct CsrView {
  int rows = 0;
  const int* rowStart = nullptr;  ///< rows + 1 entries
  const int* columns = nullptr;
  const double* values = nullptr;
  int nonZeros() const { return rows == 0 ? 0 : rowStart[rows]; }
  /// start + sum_k A(r, k) x_k, the entries added in stored order.
  double rowProduct(int r, const double* x, double start = 0.0) const {
    for (int k = rowStart[r]; k < rowStart[r + 1]; ++k) start += values[k] * x[columns[k]];
    return start;
  }
};

class AssembledMatrix {
 public:
  /// Starts an n x n assembly in which row i takes at most capacity(i) entries. Throws NumericalError
  /// when the entries would not fit 32-bit indices.
  template <class Capacity>
  void beginRows(std::size_t n, Capacity&& capacity) {
    start_.resize(n + 1);
    std::int64_t total = 0;
    for (std::size_t i = 0; i < n; ++i) {
      start_[i] = static_cast<int>(total);
      total += static_cast<std::int64_t>(capacity(i));
      if (total > maxEntries) throw tooLarge(total);
    }
    start_[n] = static_cast<int>(total);
    allocateSlots(n);
  }

  /// Where row i is written (capacity(i) entries; any order, one entry per column); thread-safe
  /// across distinct rows. setRowSize() then says how many were written.
  int* rowColumns(std::size_t i) { return columns_.data() + start_[i]; }
  double* rowValues(std::size_t i) { return values_.data() + start_[i]; }
  void setRowSize(std::size_t i, int size) {
    assert(size >= 0 && size <= start_[i + 1] - start_[i]);  // within the row's slot
    rowSize_[i] = size;
  }

  /// Ends the assembly: compacts the rows into CSR in place (each row's diagonal moved first, the
  /// other entries in the order written) and drops the previous column-major form.
  void finishRows();

  Eigen::Index rows() const { return static_cast<Eigen::Index>(rowSize_.size()); }
  Eigen::Index cols() const { return rows(); }
  Eigen::Index nonZeros() const { return start_.empty() ? 0 : start_.back(); }
  int rowSize(std::size_t i) const { return rowSize_[i]; }
  CsrView csr() const;

  /// The same matrix column-major (compressed; row indices ascending in each column), built from the
  /// rows on the first call after finishRows() into storage kept from call to call. Valid until the
  /// next beginRows().
  const SparseMatrix& csc() const;

 private:
  static constexpr std::int64_t maxEntries = 2147483647;  ///< int indices (Eigen's and hypre's)
  static NumericalError tooLarge(std::int64_t entries);
  void allocateSlots(std::size_t n);

  /// n + 1 offsets: of the slots while rows are written, the CSR row pointers after finishRows()
  std::vector<int> start_;
  std::vector<int> rowSize_;  ///< entries written in each row
  std::vector<int> columns_;
  std::vector<double> values_;
  mutable SparseMatrix csc_;
  mutable bool cscCurrent_ = false;
};

}  // namespace mlpgr::linalg
