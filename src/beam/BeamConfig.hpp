#pragma once
// Elastic plates of a case, read from constant/structureProperties (METHOD.md Sec. 9):
//   plates { <name> { patch <word>; base (x z); direction (dx dz); length; thickness; width; E; rho;
//            nu; stiffness beam|plateStrip; elements; supports ( { type clamped; position 0; } ... );
//            faces one|both; load totalPressure|dynamicPressure; initialState undeflected|static; alpha;
//            theory linear|corotational; } }
// Each plate is a 2D Euler-Bernoulli beam per metre width along s from `base` in `direction`: linear
// (BeamModel, small deflections) or geometrically nonlinear (CorotationalBeam, large deflections).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "beam/BeamModel.hpp"
#include "beam/CorotationalBeam.hpp"
#include "core/Types.hpp"
#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::beam {

/// Bending stiffness convention: beam E t^3/12, or plate strip (plane strain) E t^3/(12 (1 - nu^2)).
enum class StiffnessModel { Beam, PlateStrip };
/// Water on one face of the plate or on both (net pressure = difference of the two faces).
enum class WetFaces { One, Both };
/// Load from the total fluid pressure, or from the pressure minus the initial hydrostatic pressure.
enum class LoadKind { TotalPressure, DynamicPressure };
/// How a fresh run starts the plate: at rest and undeflected (released under the water's first pressure,
/// a sudden load), or at rest in static equilibrium with that pressure (K w0 = f0, no start-up ringing).
enum class InitialState { Undeflected, Static };
/// Small-deflection Euler-Bernoulli beam, or the co-rotational beam for large displacements/rotations.
enum class BeamTheory { Linear, Corotational };

struct PlateConfig {
  std::string name;
  std::string patch;           ///< boundary patch of the structure particles
  Vec2 base{0.0, 0.0};         ///< position of s = 0 (x z) [m]
  Vec2 direction{0.0, 1.0};    ///< unit vector along the plate (normalised on reading)
  double length = 1.0;         ///< [m]
  double thickness = 0.01;     ///< t [m]
  double width = 1.0;          ///< across the 2D plane [m]; only for reporting totals
  double youngsModulus = 1e9;  ///< E [Pa]
  double density = 1000.0;     ///< rho_s [kg/m^3]
  double poissonRatio = 0.3;   ///< nu [-]
  StiffnessModel stiffness = StiffnessModel::Beam;
  int elements = 0;  ///< 0: about length / particle spacing
  std::vector<Support> supports;
  WetFaces faces = WetFaces::One;
  LoadKind load = LoadKind::TotalPressure;
  InitialState initialState = InitialState::Undeflected;
  double alpha = -0.05;  ///< HHT alpha [-]
  BeamTheory theory = BeamTheory::Linear;

  /// EI per metre width [N m^2 / m = N m] with the stiffness convention.
  double bendingStiffness() const;
  /// EA per metre width [N/m]: E t (beam) or E t / (1 - nu^2) (plateStrip); co-rotational theory only.
  double axialStiffness() const;
  /// m = rho_s t [kg/m^2] (mass per length per metre width).
  double massPerLength() const;
  /// The plate's unit tangent (along s) and its normal e_n = the tangent turned +90 degrees, along
  /// which the deflection w and the net pressure point.
  Vec2 tangent() const { return direction.normalized(); }
  Vec2 normal() const {
    const Vec2 t = tangent();
    return Vec2(-t.y(), t.x());
  }
  /// The plate's weight m g per length [N/m^2] in its frame: (along the tangent, along e_n).
  Vec2 weightPerLength(const Vec2& gravity) const {
    return massPerLength() * Vec2(gravity.dot(tangent()), gravity.dot(normal()));
  }
  /// `elements`, or round(length / particleSpacing) (at least 2) when elements is 0.
  /// Throws InputError when elements is 0 and the spacing is not > 0.
  int elementCount(double particleSpacing) const;
};

struct StructureConfig {
  std::vector<PlateConfig> plates;
};

const io::DictSchema& structurePropertiesSchema();
const io::DictSchema& plateSchema();
const io::DictSchema& supportSchema();

/// Reads constant/structureProperties of `caseDir`; an absent file means no plates (empty config).
/// Problems go to `diagnostics`; the effective settings to `settings`; the dictionary read is kept in
/// `dictionaries` (for the unused-entry check), as readFluidConfig does.
StructureConfig readStructureProperties(const std::filesystem::path& caseDir, io::Diagnostics& diagnostics,
                                        std::vector<io::EffectiveSetting>& settings,
                                        std::vector<std::shared_ptr<io::Dictionary>>& dictionaries);
/// The same from a dictionary already parsed (tests, tools).
StructureConfig readStructureProperties(const io::Dictionary& dict, io::Diagnostics& diagnostics,
                                        std::vector<io::EffectiveSetting>& settings);

/// The finite-element model of one plate; `particleSpacing` [m] sets the element count when
/// plate.elements is 0.
BeamModel makeBeamModel(const PlateConfig& plate, double particleSpacing);
/// The co-rotational model of one plate (same element count rule).
CorotationalBeam makeCorotationalBeam(const PlateConfig& plate, double particleSpacing);

const char* stiffnessModelName(StiffnessModel model);
const char* wetFacesName(WetFaces faces);
const char* loadKindName(LoadKind load);
const char* initialStateName(InitialState state);
const char* beamTheoryName(BeamTheory theory);

}  // namespace mlpgr::beam
