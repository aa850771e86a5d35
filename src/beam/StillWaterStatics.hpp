#pragma once
// Static equilibrium of one plate of constant/structureProperties under still water on one face, or
// on both at two levels: the quasi-static bound of a fluid-structure case (the deflection the plate
// would settle to if the water stood at those levels). Hydrostatic pressure p = rho g.(x - x_s) >= 0
// below each free surface (0 above it), the net pressure of the two faces along e_n, the plate's
// weight rho_s t g as a dead load, supports as in the case.
//
// - theory linear (BeamModel): the pressure at the undeformed positions along e_n, one solve K w = f.
// - theory corotational (CorotationalBeam): the pressure at the deformed positions along the deformed
//   normal (a follower load whose size depends on the depth it has moved to). Solved by fixed-point
//   passes on the pressure: each pass a Newton static solve from u = 0 under the pressure of the last
//   configuration, until the increment norm (NewtonSettings) is below 1e-12.
//
// Plate frame: s along `direction` from `base`, e_n = direction turned +90 degrees. Units SI, per
// metre width: p [Pa], positions and displacements [m].
#include <optional>
#include <vector>

#include "beam/BeamConfig.hpp"
#include "core/Types.hpp"

namespace mlpgr::beam {

/// Still water against one face of a plate, and optionally against the other one.
struct StillWater {
  double level = 0.0;                    ///< z of the free surface on the wet face [m]
  bool onPositiveSide = false;           ///< the wet face is the +e_n one (pushes along -e_n)
  std::optional<double> otherSideLevel;  ///< water on the other face too, up to this z [m]
  double density = 1000.0;               ///< rho [kg/m^3]
  Vec2 gravity{0.0, -9.81};  ///< g [m/s^2]; each free surface is the line through (0, level) normal to g
};

/// The plate's static shape at its beam nodes.
struct StillWaterDeflection {
  std::vector<double> arc;         ///< node positions s [m]
  std::vector<Vec2> displacement;  ///< centreline displacement (x z) [m] at arc
  std::vector<double> netLoad;     ///< net pressure along e_n [Pa] at the displaced node positions
  int passes = 0;                  ///< fixed-point passes (1 for the linear theory)
};

/// The static deflection of `plate` (its element count from `particleSpacing` when elements is 0).
/// Throws NumericalError when the co-rotational passes do not converge in 200.
StillWaterDeflection deflectionUnderStillWater(const PlateConfig& plate, double particleSpacing,
                                               const StillWater& water);

}  // namespace mlpgr::beam
