// Unit tests of the geometry primitives against hand-computed values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/Error.hpp"
#include "geometry/Lattice.hpp"
#include "geometry/PointGrid.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/Polyline.hpp"
#include "geometry/SurfaceProfile.hpp"

namespace mlpgr::geometry {
namespace {

// Round-off tolerance for quantities of order 1 computed by a handful of flops.
constexpr double tight = 1e-12;

TEST(Polygon, AreaAndOrientationOfUnitSquare) {
  const Polygon ccw({{0, 0}, {2, 0}, {2, 1}, {0, 1}});
  EXPECT_NEAR(ccw.signedArea(), 2.0, tight);
  EXPECT_TRUE(ccw.isCounterClockwise());
  const Polygon cw({{0, 0}, {0, 1}, {2, 1}, {2, 0}});
  EXPECT_NEAR(cw.signedArea(), -2.0, tight);
  EXPECT_NEAR(cw.area(), 2.0, tight);
  EXPECT_FALSE(cw.isCounterClockwise());
}

TEST(Polygon, PointInPolygonWithBoundaryTolerance) {
  // An L-shaped (non-convex) polygon.
  const Polygon l({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_TRUE(l.contains({0.5, 1.5}));
  EXPECT_TRUE(l.contains({1.5, 0.5}));
  EXPECT_FALSE(l.contains({1.5, 1.5}));  // the notch
  EXPECT_FALSE(l.contains({-0.1, 0.5}));
  // On the edge x = 2: excluded or included depending on the tolerance.
  EXPECT_FALSE(l.contains({2.0 + 1e-6, 0.5}, 0.0));
  EXPECT_TRUE(l.contains({2.0 + 1e-6, 0.5}, 1e-5));
  EXPECT_NEAR(l.distanceToBoundary({1.5, 1.5}), 0.5, tight);
}

TEST(Polygon, CirclePolygonAreaConvergesToPiR2) {
  const Circle c{{1.0, -2.0}, 0.5};
  // Area of the inscribed regular n-gon is n/2 R^2 sin(2 pi/n) exactly.
  for (std::size_t n : {3u, 8u, 100u}) {
    const Polygon p = circlePolygon(c, n);
    const double exact = 0.5 * static_cast<double>(n) * 0.25 * std::sin(2.0 * pi / static_cast<double>(n));
    EXPECT_NEAR(p.area(), exact, tight);
    EXPECT_TRUE(p.isCounterClockwise());
    for (const Vec2& v : p.vertices()) EXPECT_NEAR((v - c.centre).norm(), 0.5, tight);
  }
  EXPECT_EQ(c.pointCountForSpacing(0.1), 31u);  // 2 pi 0.5 / 0.1 = 31.4
  EXPECT_NEAR(c.distanceToBoundary({1.0, -1.0}), 0.5, tight);
  EXPECT_THROW(circlePolygon(c, 2), InputError);
}

TEST(Polyline, LengthNormalsAndDistance) {
  const Polyline tank({{0, 2}, {0, 0}, {4, 0}, {4, 2}});
  EXPECT_EQ(tank.segmentCount(), 3u);
  EXPECT_NEAR(tank.length(), 8.0, tight);
  // Going down the left wall, the left normal points to +x (into the tank).
  EXPECT_NEAR((tank.segmentLeftNormal(0) - Vec2(1, 0)).norm(), 0.0, tight);
  EXPECT_NEAR((tank.segmentLeftNormal(1) - Vec2(0, 1)).norm(), 0.0, tight);
  EXPECT_NEAR(tank.distance({2, 1}), 1.0, tight);
  EXPECT_NEAR(tank.signedDistance({2, 0.5}), 0.5, tight);    // inside: left
  EXPECT_NEAR(tank.signedDistance({2, -0.5}), -0.5, tight);  // below the floor: right
  // Near the corner (0, 0), outside: the vertex pseudo-normal gives "right".
  EXPECT_LT(tank.signedDistance({-0.1, -0.1}), 0.0);
  EXPECT_GT(tank.signedDistance({0.1, 0.1}), 0.0);
  const auto c = tank.closest({5, 3});
  EXPECT_TRUE(c.atOpenEnd);
  EXPECT_NEAR(c.distance, std::sqrt(2.0), tight);
  EXPECT_NEAR((tank.pointAtArcLength(3.0) - Vec2(1, 0)).norm(), 0.0, tight);
  EXPECT_THROW(Polyline({{0, 0}}), InputError);
}

TEST(Polyline, SamplingHitsCornersAndBisectsNormals) {
  // Segments of length 1.0 and 0.33 at spacing 0.1: 10 and 3 parts (0.33/0.1 rounds to 3).
  const Polyline line({{0, 1}, {0, 0}, {0.33, 0}});
  const auto samples = line.sample(0.1);
  ASSERT_EQ(samples.size(), 10u + 3u + 1u);
  EXPECT_TRUE(samples.front().endPoint);
  EXPECT_TRUE(samples.back().endPoint);
  EXPECT_NEAR((samples[10].position - Vec2(0, 0)).norm(), 0.0, tight);  // the corner, once
  EXPECT_NEAR((samples[10].leftNormal - Vec2(1, 1).normalized()).norm(), 0.0, tight);
  EXPECT_NEAR((samples[12].position - Vec2(0.22, 0)).norm(), 0.0, tight);
  EXPECT_NEAR((samples.back().position - Vec2(0.33, 0)).norm(), 0.0, tight);
  for (const auto& s : samples) EXPECT_NEAR(s.leftNormal.norm(), 1.0, tight);
}

TEST(Polyline, ClosedSamplingHasNoDuplicateStart) {
  const Polyline square({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
  const auto samples = square.sample(0.25);
  ASSERT_EQ(samples.size(), 16u);
  // Counter-clockwise square: left normals point inwards; at (0, 0) along (1, 1)/sqrt(2).
  EXPECT_NEAR((samples[0].leftNormal - Vec2(1, 1).normalized()).norm(), 0.0, tight);
  EXPECT_FALSE(samples[0].endPoint);
}

TEST(SurfaceProfile, AnalyticValues) {
  const CosineHumpProfile hump(0.05, 0.7, 0.5);
  EXPECT_NEAR(hump(0.7), 0.05, tight);
  EXPECT_NEAR(hump(0.95), 0.025, tight);  // cos(pi/2) = 0
  EXPECT_NEAR(hump(1.2), 0.0, tight);
  EXPECT_NEAR(hump(2.0), 0.0, tight);
  const CosineProfile cosine(0.1, 1.0, 4.0);
  EXPECT_NEAR(cosine(1.0), 0.1, tight);
  EXPECT_NEAR(cosine(3.0), -0.1, tight);
  EXPECT_NEAR(cosine(2.0), 0.0, tight);
  const SolitaryProfile solitary(0.3, 1.0, 5.0);
  EXPECT_NEAR(solitary(5.0), 0.3, tight);
  const double k = std::sqrt(3.0 * 0.3 / 4.0);
  EXPECT_NEAR(solitary(6.0), 0.3 / std::pow(std::cosh(k), 2), tight);
  EXPECT_NEAR(FlatProfile()(3.0), 0.0, tight);
  EXPECT_THROW(CosineHumpProfile(0.05, 0.7, 0.0), InputError);
  EXPECT_THROW(SolitaryProfile(0.3, 0.0, 0.0), InputError);
}

TEST(SurfaceProfile, TableInterpolatesAndClamps) {
  const TableProfile table({{0.0, 0.0}, {1.0, 0.2}, {3.0, -0.2}});
  EXPECT_NEAR(table(0.5), 0.1, tight);
  EXPECT_NEAR(table(2.0), 0.0, tight);
  EXPECT_NEAR(table(1.0), 0.2, tight);
  EXPECT_NEAR(table(-1.0), 0.0, tight);
  EXPECT_NEAR(table(10.0), -0.2, tight);
  EXPECT_THROW(TableProfile({{0.0, 0.0}, {0.0, 1.0}}), InputError);
  EXPECT_THROW(TableProfile({}), InputError);
}

TEST(Lattice, IndexRangesIncludeBoundsWithinTolerance) {
  const SquareLattice lattice({0.0, 0.0}, 0.05);
  const IndexRange r = lattice.xIndices(0.0, 1.0, 1e-9 * 0.05);
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.last, 20);  // 1.0 / 0.05 = 20 (to round-off) is included
  const IndexRange shifted = SquareLattice({0.025, 0.0}, 0.05).xIndices(0.0, 1.0, 0.0);
  EXPECT_EQ(shifted.count(), 20);
  const auto points = lattice.pointsInBox({{0.0, 0.0}, {0.5, 0.25}}, 1e-11);
  EXPECT_EQ(points.size(), 11u * 6u);
  EXPECT_NEAR((points[12] - Vec2(0.05, 0.05)).norm(), 0.0, tight);  // row 1, column 1
  EXPECT_THROW(SquareLattice({0, 0}, 0.0), InputError);
}

TEST(Lattice, ColumnLevelsEndExactlyAtTop) {
  const double top = 1.0 + 0.05 * 0.37;
  const auto levels = columnLevels(0.0, top, 0.05);
  ASSERT_EQ(levels.size(), 20u);           // round(20.37) = 20
  EXPECT_NEAR(levels.back(), top, 1e-15);  // exact by construction (top - 0 * h)
  EXPECT_NEAR(levels.front(), top / 20.0, tight);
  EXPECT_TRUE(columnLevels(0.0, 0.02, 0.05).empty());  // round(0.4) = 0 layers
  EXPECT_TRUE(columnLevels(1.0, 0.5, 0.05).empty());
}

TEST(PointGrid, FindsExactlyThePointsWithinRadius) {
  PointGrid grid(0.1);
  grid.add({0.0, 0.0}, 0);
  grid.add({0.05, 0.0}, 1);
  grid.add({0.0, 0.099}, 2);
  grid.add({0.3, 0.3}, 3);
  grid.add({-0.02, -0.02}, 4);
  std::vector<std::int64_t> found;
  grid.forEachWithin({0.0, 0.0}, 0.06, [&](std::int64_t tag, const Vec2&, double) { found.push_back(tag); });
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::int64_t>{0, 1, 4}));
}

}  // namespace
}  // namespace mlpgr::geometry
