#include "geometry/PointGrid.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace mlpgr::geometry {

PointGrid::PointGrid(double cellSize) : cellSize_(cellSize) {
  if (!(cellSize > 0.0)) throw InputError("point grid cell size must be positive");
}

std::int64_t PointGrid::coord(double v) const { return static_cast<std::int64_t>(std::floor(v / cellSize_)); }

std::size_t PointGrid::add(const Vec2& p, std::int64_t tag) {
  cells_[cellKey(coord(p.x()), coord(p.y()))].push_back(points_.size());
  points_.push_back(p);
  tags_.push_back(tag);
  return points_.size();
}

}  // namespace mlpgr::geometry
