#pragma once
// Particle clouds for the mlpgr unit and verification tests: a unit-square lattice with optional
// random jitter, and analytic fields on it.
#include <random>
#include <vector>

#include "core/Types.hpp"

namespace mlpgr::testclouds {

/// Lattice points (i dx, j dx) for 0 <= i, j <= n, interior points moved by up to `jitter` dx in
/// each direction (boundary points stay on the boundary lines), n = round(1/dx).
inline std::vector<Vec2> jitteredSquare(double dx, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const int n = static_cast<int>(std::lround(1.0 / dx));
  std::vector<Vec2> pts;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      Vec2 p(i * dx, j * dx);
      if (i > 0 && i < n) p.x() += u(rng) * dx;
      if (j > 0 && j < n) p.y() += u(rng) * dx;
      pts.push_back(p);
    }
  return pts;
}

}  // namespace mlpgr::testclouds
