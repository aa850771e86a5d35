#include "particles/CellList.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/Error.hpp"
#include "core/Threads.hpp"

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
  cursor_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto c = static_cast<std::size_t>(cellOfPoint_[i]);
    sorted_[static_cast<std::size_t>(cursor_[c]++)] = static_cast<std::int32_t>(i);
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
  const bool filtered = !barriers.empty();
  if (filtered) markNearBarriers(pts, barriers);
  // Whether j is hidden from i, a point near a barrier (j == i is never hidden).
  const auto hidden = [&](std::size_t i, std::int32_t j) {
    if (static_cast<std::size_t>(j) == i || !near_[static_cast<std::size_t>(j)]) return false;
    for (const geometry::Barrier& barrier : barriers)
      if (barrier.blocks(pts[i], pts[static_cast<std::size_t>(j)])) return true;
    return false;
  };
  // One pass (the distances once): the rows fall into one region of consecutive rows per thread,
  // each listed into its own room of indices_, sized by the last build's pairs per row; then the
  // regions are moved together. A region that runs out of room makes the whole build run again
  // with rooms for what it found (at the first build and when the particles crowd).
  std::size_t hiddenCount = 0;
  while (!fillRegions(cells, radius, filtered, hidden, hiddenCount)) hiddenCount = 0;
  hidden_ = hiddenCount;
  joinRegions();
}

template <class Hidden>
bool NeighbourList::fillRegions(const CellList& cells, double radius, bool filtered, const Hidden& hidden,
                                std::size_t& hiddenCount) {
  const auto& pts = cells.points();
  const std::size_t n = pts.size();
  const auto regions = static_cast<std::size_t>(threadCount());
  const auto firstRow = [n, regions](std::size_t b) { return firstRowOf(b, n, regions); };
  regionStart_.assign(regions + 1, 0);
  for (std::size_t b = 0; b < regions; ++b) {
    const auto rows = static_cast<double>(firstRow(b + 1) - firstRow(b));
    regionStart_[b + 1] = regionStart_[b] + static_cast<std::size_t>(rows * 1.03 * pairsPerRow_) + 64;
  }
  if (indices_.size() < regionStart_[regions]) indices_.resize(regionStart_[regions]);
  regionFill_.assign(regions, 0);
  offsets_.assign(n + 1, 0);
  std::size_t hiddenHere = 0;
#pragma omp parallel for schedule(static, 1) num_threads(static_cast<int>(regions)) reduction(+ : hiddenHere)
  for (std::size_t b = 0; b < regions; ++b) {
    const std::size_t room = regionStart_[b + 1] - regionStart_[b];
    std::int32_t* const out = indices_.data() + regionStart_[b];
    std::size_t fill = 0;  // offsets_ hold each row's end, counted from the region's start
    for (std::size_t i = firstRow(b); i < firstRow(b + 1); ++i) {
      const bool test = filtered && near_[i];
      cells.forEachWithin(pts[i], radius, [&](std::int32_t j, double, double, double) {
        if (test && hidden(i, j)) {
          ++hiddenHere;
          return;
        }
        if (fill < room) out[fill] = j;
        ++fill;
      });
      offsets_[i + 1] = static_cast<std::int64_t>(fill);
    }
    regionFill_[b] = fill;
  }
  hiddenCount = hiddenHere;
  bool fits = true;
  double busiest = 0.0;
  for (std::size_t b = 0; b < regions; ++b) {
    const std::size_t rows = firstRow(b + 1) - firstRow(b);
    if (rows > 0)
      busiest = std::max(busiest, static_cast<double>(regionFill_[b]) / static_cast<double>(rows));
    fits = fits && regionFill_[b] <= regionStart_[b + 1] - regionStart_[b];
  }
  pairsPerRow_ = busiest;  // the next rooms: the most crowded region's pairs per row, 3 % more
  return fits;
}

void NeighbourList::joinRegions() {
  const std::size_t n = offsets_.size() - 1, regions = regionFill_.size();
  std::size_t joined = 0;  // entries of the regions before b, now at the front of indices_
  for (std::size_t b = 0; b < regions; ++b) {
    const std::size_t first = firstRowOf(b, n, regions), last = firstRowOf(b + 1, n, regions);
    if (joined != regionStart_[b])
      std::memmove(indices_.data() + joined, indices_.data() + regionStart_[b],
                   regionFill_[b] * sizeof(std::int32_t));
    for (std::size_t i = first; i < last; ++i) offsets_[i + 1] += static_cast<std::int64_t>(joined);
    joined += regionFill_[b];
  }
}

}  // namespace mlpgr::particles
