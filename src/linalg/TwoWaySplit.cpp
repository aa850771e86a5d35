#include "linalg/TwoWaySplit.hpp"

#include <camd.h>

#include <algorithm>
#include <cstddef>

namespace mlpgr::linalg::detail {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

/// The pattern of A + A^T without its diagonal, compressed by columns (ascending, no duplicates), from
/// a compressed A with ascending rows in each column.
struct Graph {
  std::vector<int> start, adjacent;
  int vertices() const { return static_cast<int>(start.size()) - 1; }
};

Graph symmetricPattern(const SparseMatrix& A) {
  const int n = static_cast<int>(A.cols());
  // A's rows by a counting sort of its columns: the transpose's columns.
  std::vector<int> rowStart(at(n) + 1, 0), rowColumns(static_cast<std::size_t>(A.nonZeros()));
  for (int j = 0; j < n; ++j)
    for (SparseMatrix::InnerIterator entry(A, j); entry; ++entry)
      ++rowStart[at(static_cast<int>(entry.row())) + 1];
  for (int i = 0; i < n; ++i) rowStart[at(i) + 1] += rowStart[at(i)];
  std::vector<int> next(rowStart.begin(), rowStart.end() - 1);
  for (int j = 0; j < n; ++j)
    for (SparseMatrix::InnerIterator entry(A, j); entry; ++entry)
      rowColumns[at(next[at(static_cast<int>(entry.row()))]++)] = j;
  // Column j of A + A^T: the merge of column j and row j of A (both ascending), no diagonal.
  Graph g;
  g.start.assign(at(n) + 1, 0);
  g.adjacent.reserve(2 * static_cast<std::size_t>(A.nonZeros()));
  const int* const columnStart = A.outerIndexPtr();
  const int* const rows = A.innerIndexPtr();
  for (int j = 0; j < n; ++j) {
    int p = columnStart[j], q = rowStart[at(j)];
    const int pEnd = columnStart[j + 1], qEnd = rowStart[at(j) + 1];
    while (p < pEnd || q < qEnd) {
      const int fromColumn = p < pEnd ? rows[p] : n, fromRow = q < qEnd ? rowColumns[at(q)] : n;
      const int v = std::min(fromColumn, fromRow);
      p += fromColumn == v;
      q += fromRow == v;
      if (v != j) g.adjacent.push_back(v);
    }
    g.start[at(j) + 1] = static_cast<int>(g.adjacent.size());
  }
  return g;
}

/// Breadth-first levels from `root` (-1: not reached); `farthest` is set to a vertex of the last level.
std::vector<int> levelsFrom(const Graph& g, int root, int& farthest) {
  std::vector<int> level(at(g.vertices()), -1), queue;
  queue.reserve(level.size());
  level[at(root)] = 0;
  queue.push_back(root);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int v = queue[head];
    for (int p = g.start[at(v)]; p < g.start[at(v) + 1]; ++p) {
      const int w = g.adjacent[at(p)];
      if (level[at(w)] >= 0) continue;
      level[at(w)] = level[at(v)] + 1;
      queue.push_back(w);
    }
  }
  farthest = queue.back();
  return level;
}

}  // namespace

std::optional<TwoWaySplit> twoWaySplit(const SparseMatrix& A) {
  const int n = static_cast<int>(A.cols());
  if (n < 20 || A.rows() != A.cols()) return std::nullopt;
  const Graph g = symmetricPattern(A);
  int peripheral = 0, farthest = 0;
  levelsFrom(g, 0, peripheral);  // the end of a longest path from 0: a pseudo-peripheral vertex
  const std::vector<int> level = levelsFrom(g, peripheral, farthest);
  const int deepest = *std::max_element(level.begin(), level.end());
  std::vector<int> perLevel(at(deepest) + 1, 0);
  for (const int l : level)
    if (l >= 0) ++perLevel[at(l)];
  int middle = 0;
  for (int reached = 0; middle <= deepest; ++middle) {
    reached += perLevel[at(middle)];
    if (2 * reached >= n) break;
  }
  TwoWaySplit split;
  split.part.resize(at(n));
  int first = 0, separator = 0;
  for (std::size_t v = 0; v < split.part.size(); ++v) {
    const int l = level[v];  // another component (-1) goes with the first half: it links to neither
    split.part[v] = l == middle  ? TwoWaySplit::Separator
                    : l > middle ? TwoWaySplit::Second
                                 : TwoWaySplit::First;
    first += split.part[v] == TwoWaySplit::First;
    separator += split.part[v] == TwoWaySplit::Separator;
  }
  const int second = n - first - separator;
  if (10 * separator > n || 10 * std::min(first, second) < n) return std::nullopt;
  std::vector<int> constraint(split.part.size());
  for (std::size_t v = 0; v < constraint.size(); ++v) constraint[v] = split.part[v] == TwoWaySplit::Separator;
  double control[CAMD_CONTROL], info[CAMD_INFO];
  camd_defaults(control);
  split.order.resize(at(n));
  const int status =
      camd_order(n, g.start.data(), g.adjacent.data(), split.order.data(), control, info, constraint.data());
  if (status != CAMD_OK && status != CAMD_OK_BUT_JUMBLED) return std::nullopt;
  return split;
}

}  // namespace mlpgr::linalg::detail
