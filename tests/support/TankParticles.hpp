#pragma once
// Particle sets for tests built without the seeding utility: a rectangular tank of still water on
// the lattice (i dx, j dx) with one layer of wall particles carrying outward normals (corner
// normals the bisectors), the side walls continuing `wallAbove` spacings above the surface.
#include <cmath>

#include "particles/ParticleSet.hpp"

namespace mlpgr::testsupport {

inline particles::ParticleSet stillTank(double width, double depth, double dx, int wallAbove) {
  using particles::Kind;
  particles::ParticleSet set;
  set.patches.push_back({"walls", Kind::Wall});
  const int nx = static_cast<int>(std::lround(width / dx));
  const int nz = static_cast<int>(std::lround(depth / dx));
  for (int i = 1; i < nx; ++i)
    for (int j = 1; j <= nz; ++j) set.add(Vec2(i * dx, j * dx), Kind::Inner);
  for (int i = 0; i <= nx; ++i) {
    Vec2 n(0, -1);
    if (i == 0) n = Vec2(-1, -1).normalized();
    if (i == nx) n = Vec2(1, -1).normalized();
    set.add(Vec2(i * dx, 0), Kind::Wall, n, 0);
  }
  for (int j = 1; j <= nz + wallAbove; ++j) {
    set.add(Vec2(0, j * dx), Kind::Wall, Vec2(-1, 0), 0);
    set.add(Vec2(width, j * dx), Kind::Wall, Vec2(1, 0), 0);
  }
  return set;
}

}  // namespace mlpgr::testsupport
