#include "geometry/Polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "geometry/Segment.hpp"

namespace mlpgr::geometry {

Polygon::Polygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  if (vertices_.size() < 3)
    throw InputError("a polygon needs at least 3 points, got " + std::to_string(vertices_.size()));
}

double Polygon::signedArea() const {
  double twice = 0.0;
  for (std::size_t i = 0; i < size(); ++i) twice += cross(vertices_[i], vertices_[(i + 1) % size()]);
  return 0.5 * twice;
}

double Polygon::area() const { return std::abs(signedArea()); }

double Polygon::distanceToBoundary(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < size(); ++i)
    best = std::min(best, distanceToSegment(p, vertices_[i], vertices_[(i + 1) % size()]));
  return best;
}

bool Polygon::contains(const Vec2& p, double tolerance) const {
  if (tolerance > 0.0 && distanceToBoundary(p) <= tolerance) return true;
  // Even-odd ray casting along +x.
  bool inside = false;
  for (std::size_t i = 0, j = size() - 1; i < size(); j = i++) {
    const Vec2& a = vertices_[i];
    const Vec2& b = vertices_[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double xCross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < xCross) inside = !inside;
    }
  }
  return inside;
}

BoundingBox Polygon::bounds() const {
  BoundingBox box;
  for (const Vec2& v : vertices_) box.extend(v);
  return box;
}

double Circle::distanceToBoundary(const Vec2& p) const { return std::abs((p - centre).norm() - radius); }

std::size_t Circle::pointCountForSpacing(double spacing) const {
  return static_cast<std::size_t>(std::max(3L, std::lround(circumference() / spacing)));
}

Vec2 Circle::pointAt(std::size_t k, std::size_t n) const {
  const double angle = 2.0 * pi * static_cast<double>(k) / static_cast<double>(n);
  return centre + radius * Vec2(std::cos(angle), std::sin(angle));
}

Polygon circlePolygon(const Circle& circle, std::size_t n) {
  if (n < 3) throw InputError("a circle polygon needs at least 3 vertices");
  std::vector<Vec2> vertices;
  vertices.reserve(n);
  for (std::size_t k = 0; k < n; ++k) vertices.push_back(circle.pointAt(k, n));
  return Polygon(std::move(vertices));
}

}  // namespace mlpgr::geometry
