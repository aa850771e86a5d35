#pragma once
// Fickian particle shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231, 1499-1523,
// Eqs. 11-14 there; not part of Sriram & Ma 2012). After each step every fluid particle moves down
// the gradient of the particle concentration C_i = sum_j V_j W(|r_i - r_j|) (V_j = dx^2 [m^2],
// W the cubic spline of radius support * dx, normalised to unit integral [1/m^2]):
//
//   dr_i = -D grad C_i,   D = A h |u_i| dt   [m^2],   h = support * dx / 2,
//
// limited to maxShift * dx. At the free surface and next to it the concentration falls for want of
// neighbours, not because of disorder, so there only the part of dr_i tangential to the surface is
// kept (Lind et al. Eq. 13): the normal n_i is the smoothed outward direction -grad C of the surface
// particles within the support. Next to a wall the part along the wall normal is removed likewise.
// The velocity follows the particle to first order, u_i += (grad u)_i^T dr_i (SFDI gradient), each
// component kept within the range of u over the particle and its fluid neighbours (a limiter in the
// manner of Barth & Jespersen 1989: the plunging jet of solitaryWaveSlope otherwise took 3.5 to
// 13.4 m/s in two steps from an overshooting gradient, its neighbours below 5.5 m/s). The
// shift moves the particles along the flow only where they are disordered: a lattice at rest, or a
// uniform lattice in uniform motion, has grad C = 0 and does not move.
// Spray is not shifted: a particle with fewer than minNeighbours fluid neighbours within the support
// (a droplet, or a jet one particle thick; a particle of a flat surface has 8, one at a wall's
// water line 5) has no disorder to remove, only missing neighbours, and its velocity gradient from one
// or two neighbours is not a field. Shifted, a droplet running up a plate at 20 m/s in the breaking
// wave gained 5-13 m/s a step from the Taylor term (D grows with |u|), reached 48 m/s, and another,
// falling at 55 m/s, struck the water at the plate with a 178 kPa one-step pressure.
#include <cstdint>
#include <vector>

#include "core/Types.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

namespace mlpgr::method {

struct ShiftingSettings {
  double coefficient = 0.0;  ///< A of D = A h |u| dt (dimensionless; Lind et al. use 2; 0: off)
  double support = 2.1;      ///< kernel radius / dx
  double maxShift = 0.2;     ///< largest shift per step / dx
  int minNeighbours = 5;     ///< fewer fluid neighbours within the support: spray, not shifted
};

/// Result of one shifting pass.
struct ShiftingStats {
  std::size_t shifted = 0;  ///< fluid particles moved by more than 1e-3 dx
  double maxShift = 0.0;    ///< largest shift / dx
};

class ParticleShifting {
 public:
  explicit ParticleShifting(ShiftingSettings settings) : settings_(settings) {}

  /// Shifts the fluid particles of `set` (positions and velocities) with the neighbour list
  /// `neighbours` (radius >= support * dx around the current positions, up to the motion of one
  /// step). `active` marks the boundary particles that count (wet ones); dt [s], dx [m].
  ShiftingStats apply(particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                      const std::vector<std::uint8_t>& active, double dx, double dt);

 private:
  void concentrationGradients(const particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                              const std::vector<std::uint8_t>& active, double dx);
  void surfaceNormals(const particles::ParticleSet& set, const particles::NeighbourList& neighbours,
                      double dx);
  Vec2 shiftOf(const particles::ParticleSet& set, const particles::NeighbourList& neighbours, std::size_t i,
               double dx, double dt) const;
  /// `change` (the Taylor term) cut so that each component of u_i + change stays within the range of
  /// u over i and its fluid neighbours within the support: the value at the shifted position is an
  /// interpolation, never a new extreme.
  Vec2 boundedChange(const particles::ParticleSet& set, const particles::NeighbourList& neighbours, std::size_t i,
                     double dx, const Vec2& change) const;
  /// Fewer than minNeighbours fluid neighbours within the support (itself excluded).
  bool isSpray(const particles::ParticleSet& set, const particles::NeighbourList& neighbours, std::size_t i,
               double dx) const;

  ShiftingSettings settings_;
  std::vector<Vec2> gradC_;   ///< grad C per particle [1/m]
  std::vector<Vec2> normal_;  ///< smoothed outward surface normal near the surface, zero elsewhere
  std::vector<Vec2> shift_;   ///< dr per particle [m]
};

}  // namespace mlpgr::method
