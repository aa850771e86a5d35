#include "geometry/Polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/Error.hpp"
#include "geometry/Segment.hpp"

namespace mlpgr::geometry {

Polyline::Polyline(std::vector<Vec2> points, bool closed) : points_(std::move(points)), closed_(closed) {
  const std::size_t needed = closed_ ? 3 : 2;
  if (points_.size() < needed)
    throw InputError("a " + std::string(closed_ ? "closed" : "open") + " polyline needs at least " +
                     std::to_string(needed) + " points, got " + std::to_string(points_.size()));
}

Vec2 Polyline::segmentTangent(std::size_t s) const {
  const Vec2 d = segmentEnd(s) - segmentStart(s);
  const double n = d.norm();
  return n > 0.0 ? Vec2(d / n) : Vec2(Vec2::Zero());
}

Vec2 Polyline::segmentLeftNormal(std::size_t s) const { return rotateLeft(segmentTangent(s)); }

double Polyline::length() const {
  double total = 0.0;
  for (std::size_t s = 0; s < segmentCount(); ++s) total += segmentLength(s);
  return total;
}

std::size_t Polyline::shortestSegment() const {
  std::size_t best = 0;
  for (std::size_t s = 1; s < segmentCount(); ++s)
    if (segmentLength(s) < segmentLength(best)) best = s;
  return best;
}

BoundingBox Polyline::bounds() const {
  BoundingBox box;
  for (const Vec2& p : points_) box.extend(p);
  return box;
}

Vec2 Polyline::pointAtArcLength(double s) const {
  double remaining = std::max(0.0, s);
  for (std::size_t k = 0; k < segmentCount(); ++k) {
    const double l = segmentLength(k);
    if (remaining <= l && l > 0.0) {
      return segmentStart(k) + (remaining / l) * (segmentEnd(k) - segmentStart(k));
    }
    remaining -= l;
  }
  return segmentEnd(segmentCount() - 1);
}

Polyline::Closest Polyline::closest(const Vec2& p) const {
  Closest best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < segmentCount(); ++s) {
    const Vec2& a = segmentStart(s);
    const Vec2& b = segmentEnd(s);
    const double t = closestParameterOnSegment(p, a, b);
    const Vec2 q = a + t * (b - a);
    const double d = (p - q).norm();
    if (d < best.distance) {
      best.point = q;
      best.segment = s;
      best.parameter = t;
      best.distance = d;
    }
  }
  const bool first = best.segment == 0 && best.parameter == 0.0;
  const bool last = best.segment + 1 == segmentCount() && best.parameter == 1.0;
  best.atOpenEnd = !closed_ && (first || last);
  return best;
}

Vec2 Polyline::vertexLeftNormal(std::size_t v) const {
  const std::size_t segments = segmentCount();
  if (!closed_ && v == 0) return segmentLeftNormal(0);
  if (!closed_ && v + 1 == points_.size()) return segmentLeftNormal(segments - 1);
  const std::size_t incoming = (v + segments - 1) % segments;
  const std::size_t outgoing = v % segments;
  const Vec2 sum = segmentLeftNormal(incoming) + segmentLeftNormal(outgoing);
  const double n = sum.norm();
  // A polyline that turns back on itself has no bisector: the tip's outward direction is the
  // incoming tangent.
  if (n < 1e-12) return segmentTangent(incoming);
  return sum / n;
}

double Polyline::signedDistance(const Vec2& p) const {
  const Closest c = closest(p);
  const Vec2 offset = p - c.point;
  double side = 0.0;
  if (c.parameter > 0.0 && c.parameter < 1.0) {
    side = offset.dot(segmentLeftNormal(c.segment));
  } else {
    const std::size_t vertex = c.parameter == 0.0 ? c.segment : (c.segment + 1) % points_.size();
    side = offset.dot(vertexLeftNormal(vertex));
  }
  return side < 0.0 ? -c.distance : c.distance;
}

std::vector<Polyline::Sample> Polyline::sample(double spacing) const {
  std::vector<Sample> samples;
  const std::size_t segments = segmentCount();
  for (std::size_t s = 0; s < segments; ++s) {
    const Vec2& a = segmentStart(s);
    const Vec2& b = segmentEnd(s);
    const long parts = std::max(1L, std::lround(segmentLength(s) / spacing));
    samples.push_back({a, vertexLeftNormal(s), !closed_ && s == 0});
    const Vec2 normal = segmentLeftNormal(s);
    for (long k = 1; k < parts; ++k) {
      const double t = static_cast<double>(k) / static_cast<double>(parts);
      samples.push_back({a + t * (b - a), normal, false});
    }
  }
  if (!closed_) samples.push_back({points_.back(), vertexLeftNormal(points_.size() - 1), true});
  return samples;
}

}  // namespace mlpgr::geometry
