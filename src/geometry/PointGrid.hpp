#pragma once
// A sparse hash grid of points for one-off proximity queries while building geometry (seeding,
// overlap checks). The solver's per-step neighbour search is particles::CellList.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/Types.hpp"

namespace mlpgr::geometry {

/// Points binned into square cells of side `cellSize` [m]; points may be added one by one.
class PointGrid {
 public:
  explicit PointGrid(double cellSize);
  /// Adds a point with a caller-chosen tag (e.g. its index); returns the number of points so far.
  std::size_t add(const Vec2& p, std::int64_t tag);
  /// Calls f(tag, point, distance) for every stored point closer than `radius` (<= cellSize) to p.
  template <class F>
  void forEachWithin(const Vec2& p, double radius, F&& f) const;
  std::size_t size() const { return points_.size(); }

 private:
  std::int64_t cellKey(std::int64_t cx, std::int64_t cz) const { return cx * 0x100000007LL + cz; }
  std::int64_t coord(double v) const;
  double cellSize_;
  std::vector<Vec2> points_;
  std::vector<std::int64_t> tags_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

template <class F>
void PointGrid::forEachWithin(const Vec2& p, double radius, F&& f) const {
  const std::int64_t cx = coord(p.x());
  const std::int64_t cz = coord(p.y());
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      const auto it = cells_.find(cellKey(cx + dx, cz + dz));
      if (it == cells_.end()) continue;
      for (std::size_t k : it->second) {
        const double d = (points_[k] - p).norm();
        if (d < radius) f(tags_[k], points_[k], d);
      }
    }
}

}  // namespace mlpgr::geometry
