// Particle shifting (Lind et al. 2012) against properties it must have: no shift of an ordered
// lattice, a displaced particle pushed back towards its lattice site, no shift across the free
// surface or into a wall, the velocity carried to the new position exactly for a linear field, and
// spray (fewer than minNeighbours fluid neighbours) left in place, and no velocity outside the range
// of the particle's neighbourhood.
#include <gtest/gtest.h>

#include <vector>

#include "mlpgr/ParticleShifting.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

using namespace mlpgr;
using mlpgr::particles::Kind;

namespace {

constexpr double dx = 0.1, dt = 0.01;

/// A 21 x 21 lattice of fluid particles (unit-free test geometry, lengths in m), the top row
/// flagged FreeSurface, no walls; every particle moving with `velocity(r)`.
template <class Velocity>
particles::ParticleSet lattice(Velocity velocity) {
  particles::ParticleSet set;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const std::size_t p = set.add(Vec2(i * dx, j * dx), j == 20 ? Kind::FreeSurface : Kind::Inner);
      set.velocity[p] = velocity(set.position[p]);
    }
  return set;
}

particles::NeighbourList neighboursOf(const particles::ParticleSet& set) {
  particles::CellList cells;
  cells.build(set.position, 3.0 * dx);
  particles::NeighbourList list;
  list.build(cells, 3.0 * dx);
  return list;
}

std::size_t indexAt(const particles::ParticleSet& set, const Vec2& r) {
  for (std::size_t i = 0; i < set.size(); ++i)
    if ((set.position[i] - r).norm() < 1e-9) return i;
  return set.size();
}

method::ShiftingSettings lindSettings() {
  method::ShiftingSettings s;
  s.coefficient = 2.0;
  return s;
}

}  // namespace

TEST(ParticleShifting, LeavesAnOrderedLatticeInUniformMotionInPlace) {
  auto set = lattice([](const Vec2&) { return Vec2(1.0, 0.5); });
  const auto before = set.position;
  std::vector<std::uint8_t> active(set.size(), 1);
  method::ParticleShifting shifting(lindSettings());
  const auto stats = shifting.apply(set, neighboursOf(set), active, dx, dt);
  // Interior and surface away from the side edges: grad C = 0 or normal to the surface by symmetry
  // (round-off only). The free side edges of this test lattice (no walls) do shift, and so do the
  // surface particles whose smoothed normal feels the corner.
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Vec2 r = before[i];
    const double margin = r.y() > 19.5 * dx ? 4.5 * dx : 2.5 * dx;
    const bool interior = r.x() > margin && r.x() < 20 * dx - margin && r.y() > 2.5 * dx;
    if (interior) {
      EXPECT_LT((set.position[i] - r).norm(), 1e-12 * dx) << r.transpose();
    }
  }
  EXPECT_LE(stats.maxShift, lindSettings().maxShift + 1e-12);
}

TEST(ParticleShifting, PushesADisplacedParticleBackTowardsItsSite) {
  auto set = lattice([](const Vec2&) { return Vec2(1.0, 0.0); });
  const Vec2 site(10 * dx, 10 * dx), offset(0.2 * dx, 0.1 * dx);
  const std::size_t p = indexAt(set, site);
  set.position[p] += offset;
  std::vector<std::uint8_t> active(set.size(), 1);
  method::ParticleShifting shifting(lindSettings());
  shifting.apply(set, neighboursOf(set), active, dx, dt);
  const Vec2 moved = set.position[p] - (site + offset);
  // Down the concentration gradient = back towards the hole it left: the shift points against the
  // offset (cosine < -0.9) and does not overshoot the site.
  EXPECT_LT(moved.dot(offset) / (moved.norm() * offset.norm()), -0.9);
  EXPECT_LT(moved.norm(), offset.norm());
}

TEST(ParticleShifting, MovesSurfaceParticlesOnlyAlongTheSurface) {
  auto set = lattice([](const Vec2&) { return Vec2(1.0, 0.0); });
  const std::size_t p = indexAt(set, Vec2(10 * dx, 20 * dx));
  set.position[p].x() += 0.3 * dx;  // bunched towards its right-hand neighbour
  const double height = set.position[p].y();
  std::vector<std::uint8_t> active(set.size(), 1);
  method::ParticleShifting shifting(lindSettings());
  shifting.apply(set, neighboursOf(set), active, dx, dt);
  // The surface normal is nearly (0, 1) (smoothed over the surface neighbours, tilted slightly by
  // the displaced particle itself): the shift is back towards the gap and at most 1 % of dx normal.
  EXPECT_NEAR(set.position[p].y(), height, 0.01 * dx);
  EXPECT_LT(set.position[p].x(), 10.3 * dx - 0.02 * dx);
}

TEST(ParticleShifting, DoesNotShiftTowardsAWall) {
  auto set = lattice([](const Vec2&) { return Vec2(0.0, 1.0); });
  for (int i = 0; i <= 20; ++i) set.add(Vec2(i * dx, -dx), Kind::Wall, Vec2(0, -1));
  const std::size_t p = indexAt(set, Vec2(10 * dx, 0));
  set.position[p] += Vec2(0.2 * dx, 0.2 * dx);
  const double height = set.position[p].y();
  std::vector<std::uint8_t> active(set.size(), 1);
  method::ParticleShifting shifting(lindSettings());
  shifting.apply(set, neighboursOf(set), active, dx, dt);
  EXPECT_NEAR(set.position[p].y(), height, 1e-12);  // the wall normal component is removed
}

TEST(ParticleShifting, CarriesALinearVelocityFieldExactly) {
  // u = (a + b x, c z): the SFDI gradient is exact for linear fields, so u(r + dr) is recovered.
  const auto field = [](const Vec2& r) { return Vec2(1.0 + 0.5 * r.x(), 0.3 * r.y()); };
  auto set = lattice(field);
  const std::size_t p = indexAt(set, Vec2(10 * dx, 10 * dx)), q = indexAt(set, Vec2(11 * dx, 10 * dx));
  set.position[p] += Vec2(0.15 * dx, -0.1 * dx);
  set.velocity[p] = field(set.position[p]);
  std::vector<std::uint8_t> active(set.size(), 1);
  method::ParticleShifting shifting(lindSettings());
  shifting.apply(set, neighboursOf(set), active, dx, dt);
  EXPECT_GT((set.position[p] - Vec2(10.15 * dx, 9.9 * dx)).norm(), 0.01 * dx);  // it did move
  for (std::size_t i : {p, q})
    EXPECT_NEAR((set.velocity[i] - field(set.position[i])).norm(), 0.0, 1e-12) << i;
}

TEST(ParticleShifting, LeavesSprayAlongAWallInPlace) {
  // Two surface particles running up a wall (the breaking wave's plate, 2026-12-22): 0.5 dx in front
  // of a column of wall particles, 0.8 dx apart, at 20 and 10 m/s. Each has one fluid neighbour.
  // Shifted, the lower one moved along the wall and its velocity took the Taylor term of the
  // two-particle gradient (-125 1/s here); in the run that fed back through D ~ |u| to 48 m/s.
  particles::ParticleSet set;
  for (int j = -4; j <= 6; ++j) set.add(Vec2(0.5 * dx, j * dx), Kind::Wall, Vec2(1, 0));
  const std::size_t low = set.add(Vec2(0, 0), Kind::FreeSurface);
  const std::size_t high = set.add(Vec2(0, 0.8 * dx), Kind::FreeSurface);
  set.velocity[low] = Vec2(0, 20.0);
  set.velocity[high] = Vec2(0, 10.0);
  std::vector<std::uint8_t> active(set.size(), 1);
  const auto neighbours = neighboursOf(set);

  auto shifted = set;
  method::ParticleShifting(lindSettings()).apply(shifted, neighbours, active, dx, dt);
  for (std::size_t i : {low, high}) {
    EXPECT_EQ(shifted.position[i], set.position[i]) << i;
    EXPECT_EQ(shifted.velocity[i], set.velocity[i]) << i;
  }
  // Counted as a body of water (no neighbour minimum) the same pair is shifted along the wall, and
  // the velocity limiter alone keeps each within the pair's range of 10-20 m/s.
  method::ShiftingSettings everyParticle = lindSettings();
  everyParticle.minNeighbours = 0;
  auto unguarded = set;
  method::ParticleShifting(everyParticle).apply(unguarded, neighbours, active, dx, dt);
  EXPECT_GT((unguarded.position[low] - set.position[low]).norm(), 0.1 * dx);
  for (std::size_t i : {low, high}) {
    EXPECT_EQ(unguarded.velocity[i].x(), 0.0) << i;
    EXPECT_GE(unguarded.velocity[i].y(), 10.0) << i;
    EXPECT_LE(unguarded.velocity[i].y(), 20.0) << i;
  }
}

TEST(ParticleShifting, NeverTakesAVelocityOutsideItsNeighbourhoodsRange) {
  // A disordered lattice (positions displaced by up to 0.3 dx) with a noisy velocity field: the
  // SFDI gradient of noise overshoots, and the Taylor term u_i += (grad u)^T dr_i would then create
  // new extremes. After the shift each component of every particle's velocity must lie within the
  // range of its own and its fluid neighbours' velocities before it (round-off aside).
  auto set = lattice([](const Vec2&) { return Vec2::Zero(); });
  unsigned state = 12345u;
  const auto uniform = [&state]() {  // deterministic, in [-1, 1)
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 8388608.0 - 1.0;
  };
  for (std::size_t i = 0; i < set.size(); ++i) {
    set.position[i] += 0.3 * dx * Vec2(uniform(), uniform());
    set.velocity[i] = Vec2(2.0 + uniform(), 0.5 * uniform());
  }
  std::vector<std::uint8_t> active(set.size(), 1);
  const auto neighbours = neighboursOf(set);
  auto shifted = set;
  const auto stats = method::ParticleShifting(lindSettings()).apply(shifted, neighbours, active, dx, dt);
  ASSERT_GT(stats.shifted, set.size() / 2);  // the disorder is shifted
  const double reach = lindSettings().support * dx;
  for (std::size_t i = 0; i < set.size(); ++i) {
    Vec2 low = set.velocity[i], high = set.velocity[i];
    for (const std::int32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j)
      if ((set.position[*j] - set.position[i]).norm() < reach) {
        low = low.cwiseMin(set.velocity[*j]);
        high = high.cwiseMax(set.velocity[*j]);
      }
    for (int c = 0; c < 2; ++c) {
      EXPECT_GE(shifted.velocity[i][c], low[c] - 1e-12) << i;
      EXPECT_LE(shifted.velocity[i][c], high[c] + 1e-12) << i;
    }
  }
}
