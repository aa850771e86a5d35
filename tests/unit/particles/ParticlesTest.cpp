// Unit tests of the particle module: cell-list neighbour search against brute force, and
// free-surface identification on a still tank (exactly the top layer) and on a droplet (all surface).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "../../support/TankParticles.hpp"
#include "core/Threads.hpp"
#include "geometry/Barrier.hpp"
#include "particles/CellList.hpp"
#include "particles/FreeSurface.hpp"
#include "particles/ParticleSet.hpp"

using namespace mlpgr;
using namespace mlpgr::particles;

using mlpgr::testsupport::stillTank;

namespace {

/// Neighbour lists (radius 3 dx) and wet/dry flags of a particle set, as the solver builds them.
struct Scene {
  CellList cells;
  NeighbourList list;
  std::vector<std::uint8_t> active;
  Scene(const ParticleSet& set, double dx) {
    cells.build(set.position, 3.0 * dx);
    list.build(cells, 3.0 * dx);
    markActive(set, set.position, list, dx, 2.0, active);
  }
};

/// Every fluid particle but `skip` is a surface particle exactly when it is in the top layer.
void expectTopLayerFlagged(const ParticleSet& set, double depth, std::size_t skip) {
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!isFluid(set.kind[i]) || i == skip) continue;
    EXPECT_EQ(set.kind[i] == Kind::FreeSurface, std::abs(set.position[i].y() - depth) < 1e-9)
        << "particle at " << set.position[i].transpose();
  }
}

}  // namespace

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

TEST(NeighbourList, RowsAreTheCellListsVisitsInOrderOnAnyNumberOfThreads) {
  // The list is built in one pass, each thread's region of rows in its own room of one buffer,
  // then the regions are moved together (a build whose rooms were too small runs again): every row
  // must be exactly forEachWithin's visits (same order, which the sums of the solver depend on),
  // whatever the team size, with and without a barrier, at the first build (no room yet) and when the
  // same list is rebuilt for a denser and a sparser cloud.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double radius = 0.07;
  const geometry::Barrier barrier({{0.5, 0.1}, {0.5, 0.6}});
  NeighbourList list;
  const int threadsBefore = threadCount();
  for (const std::size_t size : {std::size_t{3000}, std::size_t{5000}, std::size_t{700}}) {
    std::vector<Vec2> pts(size);
    for (auto& p : pts) p = Vec2(u(rng), 0.7 * u(rng));
    CellList cells;
    cells.build(pts, radius);
    for (const bool withBarrier : {false, true}) {
      std::vector<geometry::Barrier> barriers;
      if (withBarrier) barriers.push_back(barrier);
      for (const int threads : {1, 2, 3}) {
        setThreadCount(threads);
        list.build(cells, radius, barriers);
        std::size_t pairs = 0, hidden = 0;
        for (std::size_t i = 0; i < pts.size(); ++i) {
          std::vector<std::int32_t> expected;
          cells.forEachWithin(pts[i], radius, [&](std::int32_t j, double, double, double) {
            if (withBarrier && static_cast<std::size_t>(j) != i && barrier.blocks(pts[i], pts[static_cast<std::size_t>(j)]))
              ++hidden;
            else
              expected.push_back(j);
          });
          pairs += expected.size();
          ASSERT_EQ(std::vector<std::int32_t>(list.begin(i), list.end(i)), expected)
              << size << " points, barrier " << withBarrier << ", " << threads << " threads, row " << i;
        }
        EXPECT_EQ(list.totalPairs(), pairs);
        EXPECT_EQ(list.hiddenPairs(), hidden);
        if (withBarrier) {
          EXPECT_GT(hidden, 100u);  // the barrier cuts real pairs
        }
      }
    }
  }
  setThreadCount(threadsBefore);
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

TEST(FreeSurface, ADropletAboveTheSurfaceHidesItUnlessDropletsAreIgnored) {
  // A spray particle 1.2 dx above the middle of a still tank's top layer: it has three neighbours
  // (a droplet, below minNeighbours 7) and sits in the 45-degree cone above the top-layer particle
  // under it, which the cone test then calls inner (as a breaking wave's backwash particle at -80 kPa
  // was). With ignoreDroplets the droplet does not count and the flags are those of the still tank.
  const double dx = 0.05, depth = 1.0;
  ParticleSet set = stillTank(1.0, depth, dx, 10);
  const std::size_t below = [&] {
    for (std::size_t i = 0; i < set.size(); ++i)
      if (isFluid(set.kind[i]) && (set.position[i] - Vec2(0.5, depth)).norm() < 1e-9) return i;
    return set.size();
  }();
  ASSERT_LT(below, set.size());
  const std::size_t droplet = set.add(Vec2(0.5, depth + 1.2 * dx), Kind::Inner);
  const Scene scene(set, dx);
  FreeSurfaceDetector plain;
  plain.identify(set, set.position, scene.list, dx, scene.active.data());
  EXPECT_EQ(set.kind[below], Kind::Inner);
  EXPECT_EQ(set.kind[droplet], Kind::FreeSurface);
  FreeSurfaceConfig config;
  config.ignoreDroplets = true;
  FreeSurfaceDetector ignoring(config);
  ignoring.identify(set, set.position, scene.list, dx, scene.active.data());
  EXPECT_EQ(set.kind[droplet], Kind::FreeSurface);
  expectTopLayerFlagged(set, depth, droplet);
}

TEST(FreeSurface, UpwardScanKeepsTheStillTankTopLayerOnly) {
  // With the upward scan every interior lattice particle has the particle above it (at dx, in the
  // 45-degree cone): the flags must be exactly those of the imbalance test.
  const double dx = 0.05, depth = 1.0;
  ParticleSet set = stillTank(1.0, depth, dx, 10);
  const Scene scene(set, dx);
  FreeSurfaceConfig config;
  config.upwardScan = true;
  FreeSurfaceDetector detector(config);
  detector.identify(set, set.position, scene.list, dx, scene.active.data());
  expectTopLayerFlagged(set, depth, set.size());
}

TEST(FreeSurface, UpwardScanFlagsAThinLayerOnASlope) {
  // The tip of the water wedge on the 1:15 beach of solitaryWaveSlope (dx = 0.05 m, t = 0.53 s, the
  // positions of that run relative to the middle particle, in m): one layer of fluid particles
  // 0.6 dx above the bed, bunched on one side. The imbalance of the middle particle points sideways,
  // its cone holds the lone left neighbour, so without the upward scan it was flagged inner (and got
  // 2.2 kPa where the water is 0.6 dx deep; the run broke down 0.05 s later).
  const double dx = 0.05;
  ParticleSet set;
  const Vec2 wallNormal = Vec2(1.0, -15.0).normalized();
  const double walls[][2] = {{-0.207, -0.044}, {-0.157, -0.040}, {-0.107, -0.037}, {-0.057, -0.034},
                             {-0.008, -0.030}, {0.042, -0.027},  {0.092, -0.024},  {0.142, -0.021}};
  for (const auto& w : walls) set.add(Vec2(w[0], w[1]), Kind::Wall, wallNormal, 0);
  const std::size_t middle = set.add(Vec2(0.0, 0.0), Kind::Inner);
  const double fluid[][2] = {{-0.110, -0.012}, {-0.053, -0.008}, {0.033, -0.001},
                             {0.057, -0.001},  {0.078, 0.001},   {0.101, 0.002}};
  for (const auto& f : fluid) set.add(Vec2(f[0], f[1]), Kind::Inner);
  CellList cells;
  cells.build(set.position, 3.0 * dx);
  NeighbourList list;
  list.build(cells, 3.0 * dx);
  std::vector<std::uint8_t> active(set.size(), 1);
  FreeSurfaceDetector plain;
  plain.identify(set, set.position, list, dx, active.data());
  EXPECT_EQ(set.kind[middle], Kind::Inner);  // the misflag the scan corrects
  FreeSurfaceConfig config;
  config.upwardScan = true;
  FreeSurfaceDetector withScan(config);
  EXPECT_EQ(withScan.identify(set, set.position, list, dx, active.data()), 7u);  // every fluid particle
}
