// The pure sampling functions (solvers/Sampling.hpp) against analytic particle fields.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "SamplingTestUtil.hpp"
#include "solvers/Sampling.hpp"

namespace mlpgr::solvers {
namespace {

using namespace mlpgr::testing;

constexpr double dx = 0.02;
constexpr int nx = 100;  // x in [0, 2]: one wavelength of Surface{}

/// Gauge positions on and between the columns, away from the ends.
std::vector<double> gaugePositions() {
  std::vector<double> xs;
  for (double x = 0.1; x < 1.9; x += 0.0137) xs.push_back(x);
  return xs;
}

TEST(SurfaceElevation, ColumnsOnTheSurfaceGiveTheLinearInterpolationError) {
  // Top particles lie on eta, so the linear interpolation between neighbouring columns is off by at
  // most max|eta''| dx^2 / 8 = a k^2 dx^2 / 8 (the interpolation error bound), ~1.2e-5 m here.
  const Surface eta;
  const auto set = columnsBelow(eta, dx, nx);
  const double bound = eta.a * eta.k * eta.k * dx * dx / 8.0 + 1e-12;
  double worstOurs = 0.0, worstMax = 0.0;
  for (double x : gaugePositions()) {
    const double z = surfaceElevation(set, x, gaugeHalfWidthFactor * dx);
    EXPECT_NEAR(z, eta(x), bound) << "x = " << x;
    // The CaseRunner reference (max within 0.75 dx) is within slope * 0.75 dx of eta, so the two
    // agree within a k 0.75 dx + bound, well inside dx / 2.
    const double top = maxHeightAt(set, x, 0.75 * dx);
    EXPECT_NEAR(z, top, eta.a * eta.k * 0.75 * dx + bound) << "x = " << x;
    worstOurs = std::max(worstOurs, std::abs(z - eta(x)));
    worstMax = std::max(worstMax, std::abs(top - eta(x)));
  }
  EXPECT_LT(worstOurs, 0.1 * worstMax);  // the interpolation is the better estimate
}

TEST(SurfaceElevation, SquareLatticeIsWithinOneSpacingBelowTheSurface) {
  // Column tops lie in (eta(x_i) - dx, eta(x_i)]; the interpolation between two of them therefore
  // lies in (eta(x) - dx - e, eta(x) + e] with e = a k^2 dx^2 / 8 the interpolation error.
  const Surface eta;
  const auto set = latticeBelow(eta, dx, nx);
  const double e = eta.a * eta.k * eta.k * dx * dx / 8.0 + 1e-12;
  for (double x : gaugePositions()) {
    const double z = surfaceElevation(set, x, gaugeHalfWidthFactor * dx);
    EXPECT_LE(z, eta(x) + e) << "x = " << x;
    EXPECT_GT(z, eta(x) - dx - e) << "x = " << x;
    // Against the max over 0.75 dx both are made of the same column tops (which differ by at most
    // one lattice step here): never more than dx apart.
    EXPECT_LE(std::abs(z - maxHeightAt(set, x, 0.75 * dx)), dx + 1e-12) << "x = " << x;
  }
}

TEST(SurfaceElevation, FlatLatticeGivesTheDepthExactly) {
  // Still water on the lattice: every column top is at h, so is every interpolation (as the max).
  const Surface flat{0.6, 0.0, 1.0};
  const auto set = latticeBelow(flat, dx, nx);
  for (double x : gaugePositions()) EXPECT_NEAR(surfaceElevation(set, x, dx), 0.6, 1e-12) << x;
}

TEST(SurfaceElevation, OneSidedWindowAndEmptyWindow) {
  const Surface eta;
  const auto set = columnsBelow(eta, dx, nx);
  // Half a spacing beyond the last column: only its top is in the window.
  EXPECT_DOUBLE_EQ(surfaceElevation(set, nx * dx + 0.5 * dx, dx), eta(nx * dx));
  // No fluid in the window: NaN.
  EXPECT_TRUE(std::isnan(surfaceElevation(set, 5.0, dx)));
  // Boundary particles do not count as fluid.
  particles::ParticleSet walls;
  walls.add(Vec2(1.0, 2.0), Kind::Wall, Vec2(1, 0), -1);
  EXPECT_TRUE(std::isnan(surfaceElevation(walls, 1.0, dx)));
}

TEST(SurfaceElevation, ManyGaugesInOnePassEqualOneAtATime) {
  // The one-pass version must give exactly the per-gauge result, for unsorted and repeated gauges.
  const Surface eta;
  const auto set = latticeBelow(eta, dx, nx);
  const std::vector<double> xs{1.31, 0.2, 0.2, 5.0, 0.99, 0.0101, 1.0};
  const auto heights = surfaceElevations(set, xs, dx);
  ASSERT_EQ(heights.size(), xs.size());
  for (std::size_t g = 0; g < xs.size(); ++g) {
    const double one = surfaceElevation(set, xs[g], dx);
    if (std::isnan(one))
      EXPECT_TRUE(std::isnan(heights[g])) << xs[g];
    else
      EXPECT_EQ(heights[g], one) << xs[g];
  }
  EXPECT_TRUE(std::isnan(heights[3]));
}

TEST(SurfaceElevation, OverturningWaveGivesTheHighestCrossing) {
  // Water up to z = 0.5 and a tongue of fluid one particle thick at z = 0.9 reaching over the same
  // line: the top of the tongue.
  particles::ParticleSet set;
  for (int j = 1; j <= 25; ++j) set.add(Vec2(1.0, j * dx), Kind::Inner);
  for (int i = -5; i <= 5; ++i) set.add(Vec2(1.0 + i * dx, 0.9), Kind::FreeSurface);
  EXPECT_DOUBLE_EQ(surfaceElevation(set, 1.0, dx), 0.9);
}

TEST(SurfaceElevation, DetachedDropsAboveTheWaterDoNotCount) {
  // Water columns up to z = 0.5 on both sides of the gauge, then a single drop and a pair of drops
  // high above it (fewer than two other fluid particles within 1.5 dx): the gauge reads the water.
  particles::ParticleSet set;
  for (double x : {1.0 - 0.5 * dx, 1.0 + 0.5 * dx})
    for (int j = 1; j <= 25; ++j) set.add(Vec2(x, j * dx), Kind::Inner);
  set.add(Vec2(1.0, 1.5), Kind::FreeSurface);
  set.add(Vec2(1.0 - 0.3 * dx, 1.2), Kind::FreeSurface);
  set.add(Vec2(1.0 + 0.6 * dx, 1.2), Kind::FreeSurface);
  EXPECT_DOUBLE_EQ(surfaceElevation(set, 1.0, dx), 25 * dx);
  // A third particle next to the pair makes it a small body of water: it counts.
  set.add(Vec2(1.0 + 0.15 * dx, 1.2 + 0.8 * dx), Kind::FreeSurface);
  EXPECT_NEAR(surfaceElevation(set, 1.0, dx), 1.2 + 0.8 * dx, 0.5 * dx);
}

TEST(SurfaceElevation, ASideWithoutSurfaceParticlesTakesTheNextSurfaceParticle) {
  // The initialElevationElasticPlate gauge (x = 0.7 m, dx = halfWidth = 0.033 m) at t = 4.004 s: the
  // surface row, flagged FreeSurface near z = 1, is stretched to 1.17 dx, so the window's left side
  // holds only interior particles, the highest one a spacing below the surface. The topmost-fluid
  // rule interpolates it with the right side's top (0.980 m: the dips of the README's gauge plot);
  // SurfaceFirst takes the next surface particle to the left, within twice the window, and reads
  // the surface between the two tops (to their 0.7 mm difference).
  const double h = 0.033, x = 0.7;
  particles::ParticleSet set;
  const std::vector<std::array<double, 2>> surface{
      {0.5879, 1.0017}, {0.6260, 1.0010}, {0.6641, 1.0003}, {0.7027, 0.9996}, {0.7412, 0.9990}, {0.7800, 0.9985}};
  const std::vector<std::array<double, 2>> inner{
      {0.5846, 0.9709}, {0.6201, 0.9709}, {0.6575, 0.9712}, {0.6988, 0.9710}, {0.7462, 0.9712}, {0.7856, 0.9690},
      {0.6032, 0.9412}, {0.6390, 0.9418}, {0.6741, 0.9427}, {0.7055, 0.9401}, {0.7344, 0.9439}, {0.7679, 0.9410}};
  for (const auto& r : surface) set.add(Vec2(r[0], r[1]), Kind::FreeSurface);
  for (const auto& r : inner) set.add(Vec2(r[0], r[1]), Kind::Inner);
  const double between = 1.0003 + (x - 0.6641) / (0.7027 - 0.6641) * (0.9996 - 1.0003);
  EXPECT_NEAR(surfaceElevation(set, x, h, SideTops::SurfaceFirst), between, 1e-12);
  const double dip = surfaceElevation(set, x, h, SideTops::TopmostFluid);
  EXPECT_NEAR(dip, 0.9710 + (x - 0.6988) / (0.7027 - 0.6988) * (0.9996 - 0.9710), 1e-12);
  EXPECT_LT(dip, between - 0.015);
  // Where both sides of the window hold a flagged top both rules agree; with no flags at all too.
  EXPECT_NEAR(surfaceElevation(set, 0.72, h, SideTops::SurfaceFirst),
              surfaceElevation(set, 0.72, h, SideTops::TopmostFluid), 1e-12);
  for (auto& kind : set.kind) kind = Kind::Inner;
  EXPECT_EQ(surfaceElevation(set, x, h, SideTops::SurfaceFirst), dip);
}

/// Lattice particles in [0, 1] x [0, 1] jittered by up to 0.3 dx, walls on the sides with the
/// linear fields, and dummies with garbage that must not be used.
particles::ParticleSet linearField(double h, double spacing, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(-0.3 * spacing, 0.3 * spacing);
  particles::ParticleSet set;
  const int n = static_cast<int>(std::lround(1.0 / spacing));
  for (int i = 1; i < n; ++i)
    for (int j = 1; j < n; ++j)
      set.add(Vec2(i * spacing + jitter(random), j * spacing + jitter(random)), Kind::Inner);
  for (int j = 0; j <= n; ++j) {
    set.add(Vec2(0.0, j * spacing), Kind::Wall, Vec2(-1, 0), -1);
    set.add(Vec2(-spacing, j * spacing), Kind::Dummy, Vec2(-1, 0), -1);
  }
  set.pressure.resize(set.size());
  set.velocity.resize(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    const bool dummy = set.kind[i] == Kind::Dummy;
    set.pressure[i] = dummy ? 1e12 : linearPressure(set.position[i], h);
    set.velocity[i] = dummy ? Vec2(1e6, 1e6) : linearVelocity(set.position[i]);
  }
  return set;
}

TEST(ProbeSampler, LinearMlsReproducesLinearFieldsExactly) {
  // Linear MLS is exact for linear fields (consistency), whatever the particle arrangement: the
  // difference is round-off, 1e-10 relative to rho g h (p) and to |U| ~ 1 (U).
  const double h = 1.0, spacing = 0.05;
  const auto set = linearField(h, spacing, 7);
  const ProbeSampler sampler(set, probeRadiusFactor * spacing);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec2 point(coordinate(random), coordinate(random));
    const ProbeValue v = sampler.at(point);
    ASSERT_TRUE(v.linear) << point.transpose();
    EXPECT_NEAR(v.p, linearPressure(point, h), 1e-10 * rho * g * h) << point.transpose();
    EXPECT_NEAR(v.U.x(), linearVelocity(point).x(), 1e-10) << point.transpose();
    EXPECT_NEAR(v.U.y(), linearVelocity(point).y(), 1e-10) << point.transpose();
  }
}

TEST(ProbeSampler, ShepardFallbackOnALineAndNaNWithoutNeighbours) {
  // Particles on one horizontal line: the linear fit is singular, the Shepard mean is used; for a
  // linear field its error is at most |grad p| radius (here the probe is 0.5 dx above the line,
  // and the mean of p along z = 0.5 is p(z = 0.5): off by rho g 0.5 dx exactly).
  const double spacing = 0.05, radius = probeRadiusFactor * spacing;
  particles::ParticleSet set;
  for (int i = 0; i <= 20; ++i) set.add(Vec2(i * spacing, 0.5), Kind::Inner);
  set.pressure.resize(set.size());
  set.velocity.resize(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) set.pressure[i] = linearPressure(set.position[i], 1.0);
  const ProbeSampler sampler(set, radius);
  const Vec2 point(0.5, 0.5 + 0.5 * spacing);
  const ProbeValue v = sampler.at(point);
  EXPECT_FALSE(v.linear);
  EXPECT_GT(v.neighbours, 2u);
  EXPECT_LE(std::abs(v.p - linearPressure(point, 1.0)), rho * g * radius);
  EXPECT_NEAR(v.p, rho * g * 0.5, 1e-9);
  const ProbeValue far = sampler.at(Vec2(5.0, 5.0));
  EXPECT_EQ(far.neighbours, 0u);
  EXPECT_TRUE(std::isnan(far.p));
  EXPECT_TRUE(std::isnan(far.U.x()));
}

TEST(PatchLoad, HydrostaticForceOnAVerticalWall) {
  // Wall particles at z_j = j dx, j = 0..N (h = N dx), p_j = rho g (h - z_j), ds = dx:
  // Fx = rho g dx^2 N (N + 1) / 2 = rho g (h^2 / 2 + h dx / 2): the O(dx) error of the sum is
  // exactly rho g h dx / 2 against rho g h^2 / 2. Dry particles above h (p = 0) and the dummies
  // behind the wall (huge p) must add nothing; Fz = 0 on a vertical wall.
  const double width = 1.0, h = 0.5, spacing = 0.01;
  const auto set = hydrostaticTank(width, h, spacing, 0.8);
  const int right = set.findPatch("rightWall");
  const PatchLoad load = patchLoad(set, {right}, spacing, Vec2(width, 0.0), 0.0);
  const double exact = rho * g * h * h / 2.0;
  EXPECT_LE(std::abs(load.force.x() - exact), rho * g * h * spacing / 2.0 * (1 + 1e-9));
  EXPECT_NEAR(load.force.x(), exact + rho * g * h * spacing / 2.0, 1e-9 * exact);
  EXPECT_EQ(load.force.y(), 0.0);
  EXPECT_EQ(load.particles, 81u);
  // My about the foot of the wall: sum z_j Fx_j = rho g dx^3 (N^3 - N) / 6 = rho g (h^3 - h dx^2) / 6,
  // an O(dx^2) error rho g h dx^2 / 6 against rho g h^3 / 6; positive (clockwise on the page).
  const double exactMoment = rho * g * h * h * h / 6.0;
  EXPECT_LE(std::abs(load.moment - exactMoment), rho * g * h * spacing * spacing / 6.0 * (1 + 1e-9));
  EXPECT_NEAR(load.moment, exactMoment - rho * g * h * spacing * spacing / 6.0, 1e-9 * exactMoment);
  // The left wall (n = -x) is pushed the other way by the same amount.
  const PatchLoad left = patchLoad(set, {set.findPatch("leftWall")}, spacing, Vec2(0.0, 0.0), 0.0);
  EXPECT_NEAR(left.force.x(), -load.force.x(), 1e-9 * exact);
  EXPECT_NEAR(left.moment, -load.moment, 1e-9 * exactMoment);
}

TEST(PatchLoad, BottomCarriesTheWaterWeightAndPRefIsSubtracted) {
  // Bottom particles at x = i dx, 0 < i < nx, p = rho g h, n = (0, -1): Fz = -rho g h (width - dx).
  const double width = 1.0, h = 0.5, spacing = 0.01;
  const auto set = hydrostaticTank(width, h, spacing, 0.8);
  const std::vector<int> bottom{set.findPatch("bottom")};
  const PatchLoad load = patchLoad(set, bottom, spacing, Vec2::Zero(), 0.0);
  EXPECT_NEAR(load.force.y(), -rho * g * h * (width - spacing), 1e-9 * rho * g * h);
  // pRef = rho g h: every bottom particle then carries zero.
  const PatchLoad relative = patchLoad(set, bottom, spacing, Vec2::Zero(), rho * g * h);
  EXPECT_NEAR(relative.force.y(), 0.0, 1e-9 * rho * g * h);
  // Two patches are summed.
  const std::vector<int> both{set.findPatch("leftWall"), set.findPatch("rightWall")};
  EXPECT_NEAR(patchLoad(set, both, spacing, Vec2::Zero(), 0.0).force.x(), 0.0, 1e-9 * rho * g * h);
}

TEST(PatchLoad, UnknownPatchNamesTheValidOnes) {
  const auto set = hydrostaticTank(1.0, 0.5, 0.05, 0.8);
  std::string message;
  EXPECT_EQ(findPatchOrExplain(set, "rightWal", &message), -1);
  EXPECT_EQ(
      message,
      "patch 'rightWal' not found; valid patches: bottom, leftWall, rightWall; did you mean 'rightWall'?");
  EXPECT_EQ(findPatchOrExplain(set, "bottom", &message), 0);
}

TEST(FreeSurfaceProfile, SurfaceParticlesSortedByX) {
  const Surface eta;
  auto set = columnsBelow(eta, dx, nx);
  set.pressure.assign(set.size(), 0.0);
  std::reverse(set.position.begin(), set.position.end());  // the order of the set must not matter
  std::reverse(set.kind.begin(), set.kind.end());
  const auto profile = freeSurfaceProfile(set);
  ASSERT_EQ(profile.size(), static_cast<std::size_t>(nx + 1));
  for (std::size_t i = 0; i < profile.size(); ++i) {
    EXPECT_DOUBLE_EQ(profile[i].x, static_cast<double>(i) * dx);
    EXPECT_DOUBLE_EQ(profile[i].z, eta(profile[i].x));
  }
}

}  // namespace
}  // namespace mlpgr::solvers
