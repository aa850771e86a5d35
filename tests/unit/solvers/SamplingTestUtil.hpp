#pragma once
// Particle sets with analytic fields for the sampling tests: a standing-wave surface on columns
// or on a square lattice, a hydrostatic tank with named wall patches, a linear p and U field.
#include <cmath>

#include "core/Types.hpp"
#include "particles/ParticleSet.hpp"

namespace mlpgr::testing {

using particles::Kind;
using particles::ParticleSet;

constexpr double rho = 1000.0;  ///< [kg/m^3]
constexpr double g = 9.81;      ///< [m/s^2]

/// eta(x) = h + a cos(k x) [m].
struct Surface {
  double h = 1.0, a = 0.05, k = 2.0 * pi / 2.0;
  double operator()(double x) const { return h + a * std::cos(k * x); }
};

/// Columns x_i = i dx (i = 0..nx), particles at z = eta(x_i) - j dx down to z > 0: the top one of
/// each column (FreeSurface) lies exactly on the surface.
inline ParticleSet columnsBelow(const Surface& eta, double dx, int nx) {
  ParticleSet set;
  for (int i = 0; i <= nx; ++i) {
    const double x = i * dx;
    for (int j = 0; eta(x) - j * dx > 0.0; ++j)
      set.add(Vec2(x, eta(x) - j * dx), j == 0 ? Kind::FreeSurface : Kind::Inner);
  }
  return set;
}

/// The square lattice (i dx, j dx), j >= 1, with j dx <= eta(i dx): the top of each column is
/// within dx below the surface.
inline ParticleSet latticeBelow(const Surface& eta, double dx, int nx) {
  ParticleSet set;
  for (int i = 0; i <= nx; ++i) {
    const double x = i * dx;
    const int top = static_cast<int>(std::floor(eta(x) / dx + 1e-12));
    for (int j = 1; j <= top; ++j) set.add(Vec2(x, j * dx), j == top ? Kind::FreeSurface : Kind::Inner);
  }
  return set;
}

/// The reference of tests/support/CaseRunner.hpp surfaceHeightAt: the highest fluid z within the window.
inline double maxHeightAt(const ParticleSet& set, double x, double halfWidth) {
  double top = -1e300;
  for (std::size_t i = 0; i < set.size(); ++i)
    if (particles::isFluid(set.kind[i]) && std::abs(set.position[i].x() - x) < halfWidth)
      top = std::max(top, set.position[i].y());
  return top;
}

/// Still water of depth h in a tank [0, width]: fluid on (i dx, j dx), 0 < i < nx, 1 <= j <= nz;
/// patches "bottom" (z = 0, n = (0, -1)), "leftWall" (x = 0, n = (-1, 0)), "rightWall" (x = width,
/// n = (1, 0)), the side walls from z = 0 to `wallHeight`; one dummy layer behind the right wall.
/// Every particle gets the hydrostatic p = rho g max(h - z, 0); dummies a huge pressure that must
/// never be used.
inline ParticleSet hydrostaticTank(double width, double h, double dx, double wallHeight) {
  ParticleSet set;
  set.patches = {{"bottom", Kind::Wall}, {"leftWall", Kind::Wall}, {"rightWall", Kind::Wall}};
  const int nx = static_cast<int>(std::lround(width / dx));
  const int nz = static_cast<int>(std::lround(h / dx));
  const int nw = static_cast<int>(std::lround(wallHeight / dx));
  for (int i = 1; i < nx; ++i)
    for (int j = 1; j <= nz; ++j) set.add(Vec2(i * dx, j * dx), j == nz ? Kind::FreeSurface : Kind::Inner);
  for (int i = 1; i < nx; ++i) set.add(Vec2(i * dx, 0.0), Kind::Wall, Vec2(0, -1), 0);
  for (int j = 0; j <= nw; ++j) {
    set.add(Vec2(0.0, j * dx), Kind::Wall, Vec2(-1, 0), 1);
    set.add(Vec2(width, j * dx), Kind::Wall, Vec2(1, 0), 2);
    set.add(Vec2(width + dx, j * dx), Kind::Dummy, Vec2(1, 0), 2);
  }
  set.pressure.assign(set.size(), 0.0);
  set.velocity.assign(set.size(), Vec2::Zero());
  for (std::size_t i = 0; i < set.size(); ++i)
    set.pressure[i] = set.kind[i] == Kind::Dummy ? 1e12 : rho * g * std::max(h - set.position[i].y(), 0.0);
  return set;
}

/// p = rho g (h - z) [Pa] and U = (0.3 + 0.2 x - 0.1 z, -0.4 + 0.05 x + 0.3 z) [m/s]: linear in x, z.
inline double linearPressure(const Vec2& r, double h) { return rho * g * (h - r.y()); }
inline Vec2 linearVelocity(const Vec2& r) {
  return Vec2(0.3 + 0.2 * r.x() - 0.1 * r.y(), -0.4 + 0.05 * r.x() + 0.3 * r.y());
}

}  // namespace mlpgr::testing
