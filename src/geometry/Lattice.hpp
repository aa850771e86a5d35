#pragma once
// Seeding lattices: the square lattice of fluid particles and the evenly spaced water columns.
#include <cstdint>
#include <functional>
#include <vector>

#include "core/Types.hpp"
#include "geometry/BoundingBox.hpp"

namespace mlpgr::geometry {

/// Inclusive range of lattice indices [first, last]; empty when last < first.
struct IndexRange {
  std::int64_t first = 0;
  std::int64_t last = -1;
  bool empty() const { return last < first; }
  std::int64_t count() const { return empty() ? 0 : last - first + 1; }
};

/// The square lattice origin + (i dx, j dx) for integer i, j; origin and spacing dx in [m].
class SquareLattice {
 public:
  /// Throws InputError unless spacing > 0.
  SquareLattice(const Vec2& origin, double spacing);

  const Vec2& origin() const { return origin_; }
  double spacing() const { return spacing_; }
  /// The lattice point (i, j), computed directly (no accumulated round-off).
  Vec2 point(std::int64_t i, std::int64_t j) const;
  double x(std::int64_t i) const { return origin_.x() + static_cast<double>(i) * spacing_; }
  double z(std::int64_t j) const { return origin_.y() + static_cast<double>(j) * spacing_; }
  /// Indices i with lo - tolerance <= x(i) <= hi + tolerance.
  IndexRange xIndices(double lo, double hi, double tolerance) const;
  IndexRange zIndices(double lo, double hi, double tolerance) const;
  /// Lattice points in the box (inclusive, widened by tolerance [m]), rows of increasing z, each by x.
  std::vector<Vec2> pointsInBox(const BoundingBox& box, double tolerance) const;
  /// Lattice points in the box for which `inside` is true, in the same order.
  std::vector<Vec2> pointsWhere(const BoundingBox& box, double tolerance,
                                const std::function<bool(const Vec2&)>& inside) const;

 private:
  IndexRange indices(double origin, double lo, double hi, double tolerance) const;
  Vec2 origin_;
  double spacing_;
};

/// Heights of a column of n = round((top - bottom)/spacing) particles evenly spaced above `bottom`
/// [m]: bottom + k (top - bottom)/n for k = 1..n, the last exactly `top`. Empty when n < 1.
std::vector<double> columnLevels(double bottom, double top, double spacing);

}  // namespace mlpgr::geometry
