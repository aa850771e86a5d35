#pragma once
// Polylines in the x-z plane [m]: walls, paddles and plate faces before they become particles.
#include <cstddef>
#include <vector>

#include "core/Types.hpp"
#include "geometry/BoundingBox.hpp"

namespace mlpgr::geometry {

/// A chain of straight segments through `points` [m]; when closed, the last point joins the first
/// (the first point is not repeated). "Left" and "right" refer to the direction of travel with x to
/// the right and z up; the left normal is the unit tangent turned by +90 degrees.
class Polyline {
 public:
  /// Throws InputError if there are fewer than 2 points (3 when closed).
  explicit Polyline(std::vector<Vec2> points, bool closed = false);

  const std::vector<Vec2>& points() const { return points_; }
  bool closed() const { return closed_; }
  std::size_t segmentCount() const { return closed_ ? points_.size() : points_.size() - 1; }
  const Vec2& segmentStart(std::size_t s) const { return points_[s]; }
  const Vec2& segmentEnd(std::size_t s) const { return points_[(s + 1) % points_.size()]; }
  double segmentLength(std::size_t s) const { return (segmentEnd(s) - segmentStart(s)).norm(); }
  /// Unit tangent of segment s in the direction of travel (zero for a zero-length segment).
  Vec2 segmentTangent(std::size_t s) const;
  /// Unit left normal of segment s (tangent turned counter-clockwise).
  Vec2 segmentLeftNormal(std::size_t s) const;
  /// Total length [m].
  double length() const;
  /// Index of the shortest segment.
  std::size_t shortestSegment() const;
  BoundingBox bounds() const;

  /// Point at arc length s [m] from the first point (clamped to [0, length()]).
  Vec2 pointAtArcLength(double s) const;

  /// Closest point of the polyline to a query point.
  struct Closest {
    Vec2 point;
    std::size_t segment = 0;
    double parameter = 0.0;  ///< position along the segment in [0, 1]
    double distance = 0.0;   ///< [m]
    bool atOpenEnd = false;  ///< the closest point is the first or last point of an open polyline
  };
  Closest closest(const Vec2& p) const;
  /// Distance [m] of p to the polyline.
  double distance(const Vec2& p) const { return closest(p).distance; }
  /// Distance [m] with a sign: positive left of the polyline, negative right, judged at the closest
  /// point (at a vertex with the sum of the adjacent left normals, so a corner has no blind wedge).
  double signedDistance(const Vec2& p) const;

  /// One sampled point: position, unit left normal (at an interior vertex the normalised sum of the
  /// adjacent segments' left normals), and whether it is an end point of an open polyline.
  struct Sample {
    Vec2 position;
    Vec2 leftNormal;
    bool endPoint = false;
  };
  /// Points along the polyline, each segment divided into max(1, round(L/spacing)) equal parts so
  /// that every vertex is a sample; a vertex shared by two segments appears once.
  std::vector<Sample> sample(double spacing) const;

 private:
  /// Unit normalised sum of the left normals of the segments meeting at vertex v.
  Vec2 vertexLeftNormal(std::size_t v) const;
  std::vector<Vec2> points_;
  bool closed_ = false;
};

}  // namespace mlpgr::geometry
