#pragma once
// Simple polygons in the x-z plane [m]: fluid regions, obstacles, circles approximated by chords.
#include <cstddef>
#include <vector>

#include "core/Types.hpp"
#include "geometry/BoundingBox.hpp"
#include "geometry/Polyline.hpp"

namespace mlpgr::geometry {

/// A simple (non-self-intersecting) polygon; the last vertex joins the first, which is not repeated.
/// Orientation: counter-clockwise with x to the right and z up has positive signed area.
class Polygon {
 public:
  /// Throws InputError with fewer than 3 vertices.
  explicit Polygon(std::vector<Vec2> vertices);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  /// Shoelace area [m^2], positive for counter-clockwise vertices.
  double signedArea() const;
  double area() const;
  bool isCounterClockwise() const { return signedArea() > 0.0; }
  /// Inside (even-odd rule) or within `tolerance` [m] of the boundary.
  bool contains(const Vec2& p, double tolerance = 0.0) const;
  /// Distance [m] of p to the polygon's boundary.
  double distanceToBoundary(const Vec2& p) const;
  BoundingBox bounds() const;
  /// The boundary as a closed polyline in vertex order.
  Polyline boundary() const { return Polyline(vertices_, true); }

 private:
  std::vector<Vec2> vertices_;
};

/// A circle: centre [m], radius [m].
struct Circle {
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;

  /// Inside or within `tolerance` [m] of the circle.
  bool contains(const Vec2& p, double tolerance = 0.0) const {
    return (p - centre).norm() <= radius + tolerance;
  }
  double distanceToBoundary(const Vec2& p) const;
  double circumference() const { return 2.0 * pi * radius; }
  /// Number of points that space the circumference closest to `spacing` (at least 3).
  std::size_t pointCountForSpacing(double spacing) const;
  /// The point at angle 2 pi k / n from +x, counter-clockwise.
  Vec2 pointAt(std::size_t k, std::size_t n) const;
};

/// The circle as a counter-clockwise polygon of n >= 3 vertices on the circle (vertex k at angle 2 pi k/n).
Polygon circlePolygon(const Circle& circle, std::size_t n);

}  // namespace mlpgr::geometry
