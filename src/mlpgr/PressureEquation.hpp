#pragma once
// Assembly of the MLPG_R pressure equation A P = B (paper Eqs. 13-14, METHOD.md Sec. 4).
// Inner fluid particle i, Rankine source on a circle of radius R with K points x_k = x_i + R e_k:
//   (4/R^2) [ (1/K) sum_k p(x_k) - p(x_i) ] = (2 rho / (R K dt)) sum_k u*(x_k).e_k
// (the circle-average form scaled so that the row approximates lap p = (rho/dt) div u*), with p and
// u* MLS interpolants of the nodal values. Free-surface particles and dry boundary particles:
// p = 0. Wet boundary particles (wall, paddle, structure): Neumann row
//   sum_j n.grad Phi_j(x_i) p_j = (rho/dt) n.(u*_i - U_i^{n+1}).
// Dummy particles mirror their parent boundary particle at distance l along its normal:
//   p_d - p_parent = l (rho/dt) n.(u*_parent - U_parent).
// With densityWeight alpha > 0 (paper Eq. 9), inner rows get (1 - alpha) of the divergence source plus
// -alpha rho c_i / dt^2, c_i = max(0, n*_i / n0 - 1) the compression of the particle number density
// (only compression counts: the truncated support at the surface is not a density deficit).
// Units: p [Pa], positions [m], u* [m/s], rows of inner particles [Pa/m^2], Neumann rows [Pa/m].
#include <cstdint>
#include <vector>

#include "linalg/AssembledMatrix.hpp"
#include "linalg/LinearSolver.hpp"
#include "mlpgr/MlsShapeFunctions.hpp"
#include "particles/CellList.hpp"
#include "particles/ParticleSet.hpp"

namespace mlpgr::method {

struct PressureEquationSettings {
  MlsBasis basis = MlsBasis::Quadratic;
  int circlePoints = 8;
  double rankineRadius = 0.5;  ///< / dx
  double mlsSupport = 2.6;     ///< / dx
  double rho = 1000.0;
  /// alpha of paper Eq. 9: weight of the density-invariance source alpha rho (1 - n*/n0) / dt^2
  /// against (1 - alpha) (rho/dt) div u*; 0 is the paper's choice (pure velocity divergence).
  double densityWeight = 0.0;
  /// Each row and its B divided by the row's 2-norm, signed so that the diagonal is positive (the
  /// same p): inner rows [Pa/m^2] with a negative diagonal of order 16/dx^2 and Neumann rows [Pa/m]
  /// with a positive one of order 1/dx then weigh alike. For BoomerAMG, whose Galerkin coarse
  /// operators add fine rows (LinearSolver::wantsEquilibratedRows).
  bool equilibrateRows = false;
};

/// Counts of the interpolation quality per assembly (a quality signal for the log).
struct AssemblyStats {
  std::size_t innerRows = 0, neumannRows = 0, dirichletRows = 0, dummyRows = 0;
  std::size_t lowerOrderFallbacks = 0;  ///< evaluations that dropped below the requested basis
  std::size_t shepardFallbacks = 0;
  std::size_t emptySupports = 0;
};

/// Which equation a particle's row holds.
enum class RowType : std::uint8_t { Inner, Dirichlet, Neumann, Dummy };

class PressureEquation {
 public:
  explicit PressureEquation(PressureEquationSettings settings);

  /// Assembles A and B on `positions` (the r* configuration). `uStar` [m/s] per particle,
  /// `boundaryVelocity` U^{n+1} per particle (used on boundary rows), neighbour list with radius
  /// >= (mlsSupport + rankineRadius) dx. `active` from particles::markActive: inactive (dry)
  /// particles get p = 0 and stay out of every interpolation.
  void assemble(const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                const std::vector<Vec2>& uStar, const std::vector<Vec2>& boundaryVelocity,
                const particles::NeighbourList& neighbours, const std::vector<std::uint8_t>& active,
                double dx, double dt, const std::vector<double>* compression = nullptr);

  /// Recomputes B on the boundary rows (Neumann and dummy) for new boundary velocities, A kept: the
  /// coupling iterations of a step re-solve with the same factorisation (paper Table 1).
  void updateBoundaryRhs(const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                         const std::vector<Vec2>& uStar, const std::vector<Vec2>& boundaryVelocity,
                         double dt);

  /// The discrete Laplacian (rows of inner particles without the rho/dt source) applied to a
  /// vector field, for the viscous term: lap u at inner fluid particles, zero elsewhere.
  void laplacian(const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                 const std::vector<Vec2>& field, const particles::NeighbourList& neighbours, double dx,
                 std::vector<Vec2>& out) const;

  /// A, held once as compressed rows (a solver that needs columns gets matrix().csc()).
  const linalg::AssembledMatrix& matrix() const { return matrix_; }
  const linalg::Vector& rhs() const { return rhs_; }
  const std::vector<RowType>& rowTypes() const { return rowType_; }
  /// The factor each row of A and B was multiplied by (1 without equilibrateRows).
  const std::vector<double>& rowScales() const { return rowScale_; }
  const AssemblyStats& stats() const { return stats_; }

 private:
  struct RowWork;
  void classifyRows(const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                    const particles::NeighbourList& neighbours, double dx);
  void innerRow(std::size_t i, const std::vector<Vec2>& positions, const std::vector<Vec2>& uStar,
                const particles::NeighbourList& neighbours, double dx, double dt, const std::uint8_t* active,
                RowWork& work) const;
  void neumannRow(std::size_t i, const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                  const std::vector<Vec2>& uStar, const std::vector<Vec2>& boundaryVelocity,
                  const particles::NeighbourList& neighbours, double dx, double dt, RowWork& work) const;
  /// The circle part of an inner row (Eq. 13): adds perPoint Phi_j(x_i + R e_k) to the row's
  /// coefficients and returns sum_k e_k . u*(x_i + R e_k), from the K linear fits computed together
  /// (work.circleFits) or, where a point needs a lower order, from K separate evaluations.
  double circleFluxTogether(const std::vector<Vec2>& uStar, double perPoint, RowWork& work) const;
  double circleFluxPointByPoint(const std::vector<Vec2>& uStar, double rw, double perPoint, RowWork& work) const;
  /// B of a Neumann row: dp/dn = rho/dt n.(u* - U^{n+1}).
  double neumannRhs(std::size_t i, const particles::ParticleSet& set, const std::vector<Vec2>& uStar,
                    const std::vector<Vec2>& boundaryVelocity, double dt) const;
  /// B of a dummy row: p_d - p_parent = (r_d - r_p).n_p times the parent's Neumann gradient.
  double dummyRhs(std::size_t i, const particles::ParticleSet& set, const std::vector<Vec2>& positions,
                  const std::vector<Vec2>& uStar, const std::vector<Vec2>& boundaryVelocity, double dt) const;
  /// equilibrateRows: divides the row's `count` values and its B by the row's 2-norm, with the sign
  /// of its diagonal (entry `row`); returns the factor (1 without equilibrateRows).
  double equilibrate(std::size_t row, const int* columns, double* values, std::int32_t count, double& rhs) const;

  PressureEquationSettings settings_;
  MlsShapeFunctions mls_;
  std::vector<Vec2> circle_;  ///< unit vectors e_k = (cos 2 pi k / K, sin 2 pi k / K) of the Rankine circle
  std::vector<RowType> rowType_;
  std::vector<double> rowScale_;  ///< equilibrateRows: 1 / |row|_2, signed by the diagonal; else 1
  const std::uint8_t* active_ = nullptr;
  // Rows written in parallel into slots of the most entries each row can take (assemble()), then
  // compacted in place (the only copy of A: the direct solvers' column-major form is built from it on
  // request).
  linalg::AssembledMatrix matrix_;
  linalg::Vector rhs_;
  AssemblyStats stats_;
};

}  // namespace mlpgr::method
