#pragma once
// Elementary operations on points and straight segments in the x-z plane [m].
#include <algorithm>

#include "core/Types.hpp"

namespace mlpgr::geometry {

/// z-component of the 3D cross product of two in-plane vectors: > 0 when b is counter-clockwise of a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The vector rotated by +90 degrees (counter-clockwise, x right, z up): the left normal of a direction.
inline Vec2 rotateLeft(const Vec2& v) { return Vec2(-v.y(), v.x()); }

/// Parameter t in [0, 1] of the point of segment a-b closest to p (0 for a degenerate segment).
inline double closestParameterOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return 0.0;
  return std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
}

/// Euclidean distance [m] of p to the segment a-b.
inline double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double t = closestParameterOnSegment(p, a, b);
  return (p - (a + t * (b - a))).norm();
}

}  // namespace mlpgr::geometry
