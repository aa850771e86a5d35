#pragma once
// Pure sampling of a particle set, shared by the in-run function objects (waveGauges, probes,
// forces) and the post-processing utilities (mlpgrProbes, sampleFreeSurface): free-surface
// elevation at a vertical gauge line [m], pressure [Pa] and velocity [m/s] at a point, pressure
// force [N/m] and moment [N m/m] per unit width on named patches, the free-surface profile.
// Positions are (x, z) [m], z up.
#include <cstddef>
#include <string>
#include <vector>

#include "core/Types.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

namespace mlpgr::solvers {

/// Default half width of a gauge window, in particle spacings dx.
inline constexpr double gaugeHalfWidthFactor = 1.0;
/// Support radius of the probe interpolation, in particle spacings dx.
inline constexpr double probeRadiusFactor = 2.1;

/// The height z [m] of the fluid at the vertical line through `x`.
///
/// Among the fluid particles (Inner and FreeSurface) with |x_i - x| < halfWidth (1 - 1e-9: a
/// column exactly one halfWidth away stays out despite round-off), the topmost one
/// left of the line (x_i <= x) and the topmost one right of it (x_i > x) are taken; the result is
/// the linear interpolation in x between the two, unless they differ by more than 1.5 halfWidth (one
/// side's surface column lies just outside the window and an interior particle drifted in: seen
/// as a 0.6 m dip on a 5 cm wave) when the higher is taken. With fluid on one side only (next to a wall, at
/// the tip of a front) it is the z of that side's topmost particle; NaN when no fluid particle is
/// in the window. With halfWidth = dx (the default) on a lattice the two are the tops of the
/// neighbouring columns, and the result is continuous in x. Under an overturning wave (the line crosses the
/// surface several times) it is the highest crossing: the top of the plunging tongue, not the
/// water level below it (a tongue has fluid along it). A detached drop or pair of drops above the
/// water (a particle with fewer than two other fluid particles within 1.5 spacings) does not count:
/// a drop thrown over a gauge made one-sample spikes of +1.4 m on a 0.3 m solitary wave.
///
/// With `SideTops::SurfaceFirst` (the waveGauges function object) a side's top is its highest
/// attached particle flagged FreeSurface, looked for within the window and then within twice its
/// half width; only a side with no flagged particle there falls back to its topmost fluid particle.
/// On a disordered surface whose particles are further apart than the window (1.17 dx at the
/// initialElevationElasticPlate gauge), one side held no surface particle and an interior one a
/// spacing below was interpolated with the other side's top: dips of up to 0.03 m lasting 0.25 s.
enum class SideTops { TopmostFluid, SurfaceFirst };
double surfaceElevation(const particles::ParticleSet& set, double x, double halfWidth,
                        SideTops tops = SideTops::TopmostFluid);
/// surfaceElevation() at every x of `xs` in one pass over the particles (O(N log G)).
std::vector<double> surfaceElevations(const particles::ParticleSet& set, const std::vector<double>& xs,
                                      double halfWidth, SideTops tops = SideTops::TopmostFluid);

/// Pressure [Pa] and velocity [m/s] interpolated at a point; `neighbours` is the number of
/// particles in the support (0: no particle within the radius, p and U are NaN).
struct ProbeValue {
  double p = 0.0;
  Vec2 U = Vec2::Zero();
  std::size_t neighbours = 0;
  bool linear = false;  ///< true: linear MLS; false: Shepard fallback (or no neighbours)
};

/// Interpolation of p and U at points from the fluid and boundary particles (every kind except
/// Dummy) within `radius` [m] (use probeRadiusFactor * dx), with the quartic spline weight
/// w(s) = 1 - 6 s^2 + 8 s^3 - 3 s^4 of s = r / radius.
///
/// The interpolation is a linear moving least squares fit (basis 1, x, z), which reproduces
/// linear fields exactly. When the weighted moment matrix is near singular (fewer than three
/// particles, or all on one line: the smallest to largest eigenvalue ratio below 1e-6), it falls
/// back to the Shepard (weighted) mean, whose error for a linear field is at most |grad f| radius.
/// Builds a cell list once (O(N)); each point then costs O(neighbours).
class ProbeSampler {
 public:
  ProbeSampler(const particles::ParticleSet& set, double radius);
  ProbeValue at(const Vec2& point) const;

 private:
  const particles::ParticleSet& set_;
  double radius_;
  std::vector<Vec2> points_;          ///< positions of the particles used
  std::vector<std::size_t> indices_;  ///< their indices in the set
  particles::CellList cells_;
};

/// Pressure force and moment of the fluid on a set of boundary particles, per unit width.
struct PatchLoad {
  Vec2 force = Vec2::Zero();  ///< (Fx, Fz) [N/m]
  /// My = sum (z_i - cz) Fx_i - (x_i - cx) Fz_i [N m/m]: the y component of (r - CofR) x F in the
  /// right-handed (x, y, z) frame (y points into the page when x points right and z up, so a
  /// positive moment turns clockwise on the page).
  double moment = 0.0;
  std::size_t particles = 0;  ///< boundary particles summed
};

/// Sum over the boundary particles (Wall, Paddle, Structure; not Dummy) of the patches `patches`
/// (indices into set.patches) of (p_i - pRef) n_i ds: n_i is the outward normal of the fluid
/// domain, i.e. it points into the structure, so this is the force of the fluid on the structure.
/// `ds` [m] is the boundary length each particle stands for (the spacing dx), `pRef` [Pa].
PatchLoad patchLoad(const particles::ParticleSet& set, const std::vector<int>& patches, double ds,
                    const Vec2& centreOfRotation, double pRef);

/// The index of patch `name` in `set`, or -1. When -1, `message` (if given) receives
/// "patch 'x' not found; valid patches: a, b; did you mean 'a'?".
int findPatchOrExplain(const particles::ParticleSet& set, const std::string& name, std::string* message);

/// One point of the free-surface profile: position [m] and pressure [Pa].
struct SurfacePoint {
  double x = 0.0;
  double z = 0.0;
  double p = 0.0;
};

/// The FreeSurface particles sorted by x (then z).
std::vector<SurfacePoint> freeSurfaceProfile(const particles::ParticleSet& set);

/// Axis-aligned bounding box of all particles [m]; not valid when the set is empty.
struct BoundingBox {
  Vec2 lower = Vec2::Zero();
  Vec2 upper = Vec2::Zero();
  bool valid = false;
  bool containsX(double x) const { return valid && x >= lower.x() && x <= upper.x(); }
  bool contains(const Vec2& p) const { return containsX(p.x()) && p.y() >= lower.y() && p.y() <= upper.y(); }
};
BoundingBox boundingBox(const particles::ParticleSet& set);

}  // namespace mlpgr::solvers
