#pragma once
// Simplified finite-difference interpolation (SFDI, Ma 2008; paper Eqs. 15-16): the gradient of a
// nodal field f at particle i from its neighbours j with weights w_ij,
//   n_m = sum_j dx_m^2/|r_ij|^2 w_ij,  a_mk = sum_j dx_m dx_k/|r_ij|^2 w_ij / n_m,
//   C_m = sum_j (f_j - f_i) dx_m/|r_ij|^2 w_ij / n_m,
//   f_x = (C_1 - a_12 C_2)/(1 - a_12 a_21),  f_z = (C_2 - a_21 C_1)/(1 - a_12 a_21),
// exact for linear f on any cloud. The MPG variant replaces f_i by min_j f_j over the neighbours
// (itself included). Units: gradient of f per metre.
// Conditioning: where the neighbours' directions are nearly collinear (the smaller eigenvalue of the
// moment matrix M = sum_j w_ij r_ij r_ij^T / |r_ij|^2 below `minEigenRatio` times the larger, e.g. a
// surface particle of a thin sheet with one or two particles below it) the component of the
// gradient across them is not determined by the data: solving for it amplifies any pressure
// difference by 1 / ratio. There only the component along the principal direction is kept (the
// least-squares solution restricted to the determined direction); the other one is zero.
// A stencil is gathered first (the included neighbours in support, SfdiStencil), its weights taken
// at once in SIMD lanes (Kernels.hpp), then summed in the neighbours' order: the same sums as one
// neighbour at a time, bit for bit.
#include <cstdint>
#include <vector>

#include "core/Types.hpp"
#include "mlpgr/Kernels.hpp"
#include "particles/CellList.hpp"

namespace mlpgr::method {

enum class SfdiWeight { CubicSpline, Gaussian };

/// The neighbours of one stencil in support, in the list's order: index, offset from the point [m],
/// squared distance [m^2] and weight (grown only: no allocation after warm-up). Used by the SFDI
/// gradients and the IMLPG_R interpolation (VelocityInterpolation).
struct SfdiStencil {
  std::size_t count = 0;
  std::vector<std::int32_t> node;
  std::vector<double> dx, dz, d2, weight;

  /// Replaces the stencil by the neighbours j in [begin, end) with include(j) and
  /// |r_j - centre|^2 < r2max, without the centre itself (distance 0) unless `withCentre`; the
  /// weights are left to the caller.
  template <class Include>
  void gather(const Vec2& centre, const std::int32_t* begin, const std::int32_t* end,
              const std::vector<Vec2>& positions, Include&& include, double r2max, bool withCentre);
};

class SfdiGradient {
 public:
  SfdiGradient(double supportRadius, SfdiWeight weight = SfdiWeight::CubicSpline, double gaussianAlpha = 2.0,
               double minEigenRatio = defaultMinEigenRatio)
      : radius_(supportRadius),
        weight_(weight),
        alpha_(gaussianAlpha),
        gaussianTail_(gaussianTail(gaussianAlpha)),
        minEigenRatio_(minEigenRatio) {}

  /// Below this ratio of M's eigenvalues only the principal direction's gradient is kept. The
  /// stencils of an ordered lattice lie far above it: 1 inside, 0.19 at a flat surface (the row
  /// below), 0.094 at a corner (support 2.1 dx, cubic spline).
  static constexpr double defaultMinEigenRatio = 0.02;

  double weight(double distance) const;

  /// Plain and MPG gradients of the scalar `f` at point `xi` (value `fi`) from candidates
  /// [begin, end) at `positions` with values `f`. Returns false where the stencil is degenerate
  /// (both gradients then zero). `include(j)` filters the neighbours. `oneDirection` (optional) is
  /// set where only the principal direction's component was determined.
  template <class Include>
  bool gradient(const Vec2& xi, double fi, const std::int32_t* begin, const std::int32_t* end,
                const std::vector<Vec2>& positions, const std::vector<double>& f, Include&& include,
                Vec2& plain, Vec2* mpg, bool* oneDirection = nullptr) const;

  /// Gradient (rows: d/dx, d/dz) of a vector field at point xi with value ui.
  template <class Include>
  bool vectorGradient(const Vec2& xi, const Vec2& ui, const std::int32_t* begin, const std::int32_t* end,
                      const std::vector<Vec2>& positions, const std::vector<Vec2>& u, Include&& include,
                      Eigen::Matrix2d& grad) const;

  double radius() const { return radius_; }

  /// The stencil of the point xi: the neighbours j in [begin, end) with include(j) and
  /// 0 < |r_j - xi| < radius, with their SFDI weights w(|r|) / |r|^2. Per-thread scratch.
  template <class Include>
  const SfdiStencil& stencil(const Vec2& xi, const std::int32_t* begin, const std::int32_t* end,
                             const std::vector<Vec2>& positions, Include&& include) const;

 private:
  double radius_;
  SfdiWeight weight_;
  double alpha_;
  double gaussianTail_;   ///< exp(-alpha^2) of the Gaussian weight
  double minEigenRatio_;  ///< > 0: the conditioning below which one direction is kept
};

}  // namespace mlpgr::method

#include "mlpgr/SfdiGradient.ipp"
