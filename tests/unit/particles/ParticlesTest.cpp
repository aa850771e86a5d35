// Unit tests of the particle module: cell-list neighbour search against brute force, and
// free-surface identification on a still tank (exactly the top layer) and on a droplet (all surface).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "../../support/TankParticles.hpp"
#include "particles/CellList.hpp"
#include "particles/FreeSurface.hpp"
#include "particles/ParticleSet.hpp"

using namespace mlpgr;
using namespace mlpgr::particles;

using mlpgr::testsupport::stillTank;

TEST(CellList, MatchesBruteForceOnRandomCloud) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 3.0);
  std::vector<Vec2> pts(2000);
  for (auto& p : pts) p = Vec2(u(rng), 0.5 * u(rng));
  CellList cells;
  const double radius = 0.13;
  cells.build(pts, radius);
  NeighbourList list;
  list.build(cells, radius);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    std::vector<std::int32_t> expected;
    for (std::size_t j = 0; j < pts.size(); ++j)
      if ((pts[j] - pts[i]).squaredNorm() < radius * radius) expected.push_back(static_cast<std::int32_t>(j));
    std::vector<std::int32_t> got(list.begin(i), list.end(i));
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected) << "point " << i;
  }
}

TEST(FreeSurface, StillTankFlagsExactlyTheTopLayer) {
  const double dx = 0.05, depth = 1.0;
  ParticleSet set = stillTank(1.0, depth, dx, 10);
  CellList cells;
  cells.build(set.position, 3.0 * dx);
  NeighbourList list;
  list.build(cells, 3.0 * dx);
  std::vector<std::uint8_t> active;  // the wall above the water line is dry and does not count
  markActive(set, set.position, list, dx, 2.0, active);
  FreeSurfaceDetector detector;
  const std::size_t surface = detector.identify(set, set.position, list, dx, active.data());
  std::size_t topLayer = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!isFluid(set.kind[i])) continue;
    const bool top = std::abs(set.position[i].y() - depth) < 1e-9;
    topLayer += top ? 1 : 0;
    EXPECT_EQ(set.kind[i] == Kind::FreeSurface, top) << "particle at " << set.position[i].transpose();
  }
  EXPECT_EQ(surface, topLayer);
  EXPECT_EQ(topLayer, 19u);
}

TEST(FreeSurface, WallAboveTheWaterLineIsDryAndCornersUnderWaterAreWet) {
  const double dx = 0.05;
  ParticleSet set = stillTank(1.0, 1.0, dx, 10);
  CellList cells;
  cells.build(set.position, 3.0 * dx);
  NeighbourList list;
  list.build(cells, 3.0 * dx);
  std::vector<std::uint8_t> active;
  markActive(set, set.position, list, dx, 2.0, active);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!isBoundary(set.kind[i])) continue;
    const bool underWater = set.position[i].y() <= 1.0 + 1e-9;  // includes the bottom corners
    EXPECT_EQ(active[i] != 0, underWater) << "wall particle at " << set.position[i].transpose();
  }
}

TEST(FreeSurface, IsolatedDropletIsAllSurface) {
  const double dx = 0.05;
  ParticleSet set;
  // A droplet of seven particles (a hexagon around one), far from everything else.
  set.add(Vec2(2.0, 2.0), Kind::Inner);
  for (int k = 0; k < 6; ++k)
    set.add(
        Vec2(2.0 + dx * std::cos(k * 3.14159265358979 / 3), 2.0 + dx * std::sin(k * 3.14159265358979 / 3)),
        Kind::Inner);
  // ... and a second droplet of two particles.
  set.add(Vec2(3.0, 1.0), Kind::Inner);
  set.add(Vec2(3.0 + dx, 1.0), Kind::Inner);
  CellList cells;
  cells.build(set.position, 3.0 * dx);
  NeighbourList list;
  list.build(cells, 3.0 * dx);
  FreeSurfaceDetector detector;
  EXPECT_EQ(detector.identify(set, set.position, list, dx), set.size());
}
