#pragma once
// Internal to linalg: a column ordering of a sparse matrix whose LU splits into two independent
// halves and a small separator, so that the triangular sweeps over a kept LU (UmfPackLu) can run on
// two threads. The graph of A + A^T is bisected by one level set of a breadth-first search from a
// pseudo-peripheral vertex (George & Liu 1981): in a long tank the levels are slices across the
// water, and the middle one separates the two halves (BFS levels only link to adjacent levels).
// CAMD (constrained approximate minimum degree, SuiteSparse) orders all vertices with the separator
// last, so each half is ordered as AMD would order it. On the solitary-wave template's matrix
// (16,845 rows): a 42-row separator, 1.60e6 entries in L + U against 1.53e6 with UMFPACK's own AMD
// order, 0.89e8 flops against 0.81e8.
#include <optional>
#include <vector>

#include "linalg/LinearSolver.hpp"

namespace mlpgr::linalg::detail {

struct TwoWaySplit {
  enum Part : signed char { First = 0, Second = 1, Separator = 2 };
  std::vector<int> order;         ///< order[k]: the column eliminated k-th (CAMD's permutation)
  std::vector<signed char> part;  ///< the Part of each column
};

/// The split of the square matrix A's graph, or nothing when it does not split well (a separator
/// over a tenth of the rows, or a half under a tenth: a compact domain, not a long one).
std::optional<TwoWaySplit> twoWaySplit(const SparseMatrix& A);

}  // namespace mlpgr::linalg::detail
