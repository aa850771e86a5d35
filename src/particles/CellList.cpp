#include "particles/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Error.hpp"
#include "core/Threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mlpgr::particles {

void CellList::build(const std::vector<Vec2>& points, double cellSize) {
  if (!(cellSize > 0.0)) throw NumericalError("cell list: cell size must be positive");
  points_ = &points;
  cellSize_ = cellSize;
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin, zmin = xmin, zmax = -xmin;
  for (const Vec2& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      throw NumericalError("cell list: a particle position is not finite");
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    zmin = std::min(zmin, p.y());
    zmax = std::max(zmax, p.y());
  }
  if (points.empty()) xmin = xmax = zmin = zmax = 0.0;
  x0_ = xmin;
  z0_ = zmin;
  nx_ = static_cast<int>((xmax - xmin) / cellSize) + 1;
  nz_ = static_cast<int>((zmax - zmin) / cellSize) + 1;
  const double cells = static_cast<double>(nx_) * static_cast<double>(nz_);
  if (cells > 4.0e8)
    throw NumericalError("cell list: particles spread over too many cells (domain blew up?)");
  const std::size_t ncell = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(nz_);
  cellStart_.assign(ncell + 1, 0);
  cellOfPoint_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int c = cellCoordZ(points[i].y()) * nx_ + cellCoordX(points[i].x());
    cellOfPoint_[i] = c;
    ++cellStart_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cellStart_[c + 1] += cellStart_[c];
  sorted_.resize(points.size());
  sortedPoints_.resize(points.size());
  cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto slot = static_cast<std::size_t>(cursor_[static_cast<std::size_t>(cellOfPoint_[i])]++);
    sorted_[slot] = static_cast<std::int32_t>(i);
    sortedPoints_[slot] = points[i];
  }
}

void NeighbourList::markNearBarriers(const std::vector<Vec2>& points,
                                     const std::vector<geometry::Barrier>& barriers) {
  // A pair closer than the radius with a barrier between them has both points within the radius of
  // the barrier, so inside its bounding box widened by the radius (with a margin for round-off).
  const double widen = radius_ * (1.0 + 1e-9) + 1e-12;
  near_.assign(points.size(), 0);
  for (const geometry::Barrier& barrier : barriers)
    for (std::size_t i = 0; i < points.size(); ++i)
      if (barrier.bounds().contains(points[i], widen)) near_[i] = 1;
}

void NeighbourList::build(const CellList& cells, double radius,
                          const std::vector<geometry::Barrier>& barriers) {
  if (radius > cells.cellSize() * (1.0 + 1e-12))
    throw NumericalError("neighbour list: radius larger than the cell size");
  radius_ = radius;
  const auto& pts = cells.points();
  const std::size_t n = pts.size();
  const bool filtered = !barriers.empty();
  if (filtered) markNearBarriers(pts, barriers);
  // Whether j is hidden from i, a point near a barrier (j == i is never hidden).
  const auto hidden = [&](std::size_t i, std::int32_t j) {
    if (static_cast<std::size_t>(j) == i || !near_[static_cast<std::size_t>(j)]) return false;
    for (const geometry::Barrier& barrier : barriers)
      if (barrier.blocks(pts[i], pts[static_cast<std::size_t>(j)])) return true;
    return false;
  };
  // One pass: each thread lists a contiguous block of rows into its own buffer, its offsets counted
  // from the block's start; then each block is shifted and copied behind the ones before it.
  offsets_.assign(n + 1, 0);
  blockIndices_.resize(static_cast<std::size_t>(threadCount()));
  blockCount_.resize(blockIndices_.size());
  std::size_t hiddenCount = 0;
#pragma omp parallel num_threads(static_cast<int>(blockIndices_.size())) reduction(+ : hiddenCount)
  {
#ifdef _OPENMP
    const auto team = static_cast<std::size_t>(omp_get_num_threads());
    const auto me = static_cast<std::size_t>(omp_get_thread_num());
#else
    const std::size_t team = 1, me = 0;
#endif
    const std::size_t first = n * me / team, last = n * (me + 1) / team;
    std::vector<std::int32_t>& block = blockIndices_[me];  // its size is its capacity
    std::size_t count = 0;
    for (std::size_t i = first; i < last; ++i) {
      if (filtered && near_[i]) {
        cells.forEachWithin(pts[i], radius, [&](std::int32_t j, double, double, double) {
          if (hidden(i, j)) {
            ++hiddenCount;
            return;
          }
          if (count == block.size()) block.resize(std::max<std::size_t>(64, 2 * block.size()));
          block[count++] = j;
        });
      } else {
        count = cells.appendWithin(pts[i], radius, block, count);
      }
      offsets_[i + 1] = static_cast<std::int64_t>(count);
    }
    blockCount_[me] = count;
#pragma omp barrier
#pragma omp single
    {
      std::size_t total = 0;
      for (std::size_t b = 0; b < team; ++b) total += blockCount_[b];
      indices_.resize(total);
    }  // implied barrier: indices_ sized
    std::int64_t base = 0;
    for (std::size_t b = 0; b < me; ++b) base += static_cast<std::int64_t>(blockCount_[b]);
    for (std::size_t i = first; i < last; ++i) offsets_[i + 1] += base;
    std::copy_n(block.begin(), count, indices_.begin() + base);
  }
  hidden_ = hiddenCount;
}

}  // namespace mlpgr::particles
