#include "geometry/Lattice.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace mlpgr::geometry {

SquareLattice::SquareLattice(const Vec2& origin, double spacing) : origin_(origin), spacing_(spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) throw InputError("lattice spacing must be positive");
}

Vec2 SquareLattice::point(std::int64_t i, std::int64_t j) const { return Vec2(x(i), z(j)); }

IndexRange SquareLattice::indices(double origin, double lo, double hi, double tolerance) const {
  IndexRange range;
  if (!(hi >= lo)) return range;
  range.first = static_cast<std::int64_t>(std::ceil((lo - tolerance - origin) / spacing_));
  range.last = static_cast<std::int64_t>(std::floor((hi + tolerance - origin) / spacing_));
  return range;
}

IndexRange SquareLattice::xIndices(double lo, double hi, double tolerance) const {
  return indices(origin_.x(), lo, hi, tolerance);
}

IndexRange SquareLattice::zIndices(double lo, double hi, double tolerance) const {
  return indices(origin_.y(), lo, hi, tolerance);
}

std::vector<Vec2> SquareLattice::pointsInBox(const BoundingBox& box, double tolerance) const {
  return pointsWhere(box, tolerance, [](const Vec2&) { return true; });
}

std::vector<Vec2> SquareLattice::pointsWhere(const BoundingBox& box, double tolerance,
                                             const std::function<bool(const Vec2&)>& inside) const {
  std::vector<Vec2> points;
  if (box.empty()) return points;
  const IndexRange is = xIndices(box.min.x(), box.max.x(), tolerance);
  const IndexRange js = zIndices(box.min.y(), box.max.y(), tolerance);
  for (std::int64_t j = js.first; j <= js.last; ++j)
    for (std::int64_t i = is.first; i <= is.last; ++i) {
      const Vec2 p = point(i, j);
      if (inside(p)) points.push_back(p);
    }
  return points;
}

std::vector<double> columnLevels(double bottom, double top, double spacing) {
  std::vector<double> levels;
  if (!(top > bottom) || !(spacing > 0.0)) return levels;
  const long n = std::lround((top - bottom) / spacing);
  if (n < 1) return levels;
  const double h = (top - bottom) / static_cast<double>(n);
  levels.reserve(static_cast<std::size_t>(n));
  // Counted down from the top so that the last level is `top` exactly.
  for (long k = 1; k <= n; ++k) levels.push_back(top - static_cast<double>(n - k) * h);
  return levels;
}

}  // namespace mlpgr::geometry
