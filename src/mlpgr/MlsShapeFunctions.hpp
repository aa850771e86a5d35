#pragma once
// Moving-least-squares shape functions Phi_j(x) (METHOD.md Sec. 4; paper Eq. 14): basis centred at
// the evaluation point, linear [1, dx, dz] or quadratic [1, dx, dz, dx^2, dx dz, dz^2] in offsets
// scaled by the support radius, quartic spline weight. Where the moment matrix is near-singular or
// the neighbours are too few, the order drops (quadratic -> linear -> Shepard); the order used is
// returned so callers can count fallbacks. Gradients are the diffuse derivatives of the local fit,
// exact for fields the basis reproduces. Positions [m]; Phi dimensionless; dPhi [1/m].
// The moment matrix is factorised by LDL^T with diagonal pivoting (the linear basis by a fixed-size
// 3x3 routine, the quadratic one by Eigen's 6x6 LDLT); a fit is rejected when its smallest pivot is
// not above conditionLimit times its largest.
// Several evaluation points near one centre (a particle and its Rankine circle) share one gathering
// of the candidates (MlsCandidates): their offsets from the centre are computed once, and the K
// circle points' linear fits can be computed together across SIMD lanes (fitLinearAt, MlsPointFits),
// with the same results bit for bit.
#include <cstdint>
#include <vector>

#include "core/Types.hpp"

namespace mlpgr::method {

enum class MlsBasis { Linear = 1, Quadratic = 2 };
enum class MlsOrder { None = -1, Shepard = 0, Linear = 1, Quadratic = 2 };

/// The active candidate nodes of one stencil, gathered once for evaluations near `centre`: offsets
/// x_j - centre [m], node indices, positions in the candidate range. Arrays are grown only; the
/// first `count` entries are valid (no allocation after warm-up).
struct MlsCandidates {
  Vec2 centre = Vec2::Zero();
  std::size_t count = 0;
  std::vector<double> offsetX, offsetZ;  ///< x_j - centre [m]
  std::vector<std::int32_t> nodes;       ///< node indices
  std::vector<std::int32_t> local;       ///< position of each node in the candidate range
};

/// Reusable workspace: candidates in, shape functions out (no allocation after warm-up).
struct MlsResult {
  std::vector<std::int32_t> nodes;   ///< node indices with non-zero weight
  std::vector<std::int32_t> local;   ///< position of each node in the candidate range
  std::vector<double> phi;           ///< Phi_j(x)
  std::vector<double> dphiX, dphiZ;  ///< dPhi_j/dx, dPhi_j/dz (only when gradients are asked for)
  MlsOrder order = MlsOrder::None;
  // Scratch of the fit (grown only): the nodes in support as positions in the gathered candidates,
  // their scaled offsets (x_j - x) / rw, distances s = |x_j - x| / rw and weights w(s).
  std::vector<std::int32_t> inSupport;
  std::vector<double> qx, qz, s, weight;
  MlsCandidates gathered;  ///< used by the single-point evaluate()
};

/// Linear-basis shape functions at P points centre + offset_p of one gathered candidate set (the
/// Rankine circle of a pressure row), computed together. Arrays are candidate-major, lane p of a
/// candidate's P entries being point p, so the loops run across the points (vectorisable) while
/// every point's sums run over the candidates in evaluate()'s order. A candidate outside a point's
/// support has weight exactly 0 there instead of being dropped, which adds only exact zeros to
/// those sums: the shape functions are evaluate()'s bit for bit. Grown only (no allocation after
/// warm-up).
struct MlsPointFits {
  std::size_t points = 0, count = 0;  ///< P and the number of candidates
  std::vector<double> phi;            ///< phi[j P + p] = Phi_j(centre + offset_p); 0 outside the support
  // Scratch (same layout): scaled offsets (x_j - x_p) / rw and weights; per point: the offsets
  // [m], the 6 moment sums (moment[k P + p]), the candidates in support, the inverse's column.
  std::vector<double> qx, qz, weight;
  std::vector<double> offsetX, offsetZ, moment, inSupport, c0, c1, c2;
};

class MlsShapeFunctions {
 public:
  MlsShapeFunctions(MlsBasis basis, double conditionLimit = 1e-8)
      : basis_(basis), rcondLimit_(conditionLimit) {}

  /// Shape functions at `x` from the candidate nodes `candidates` (positions `positions`) within
  /// support radius `rw`. With `gradients`, also the diffuse derivatives.
  /// `active` (optional, per node): nodes with active[j] == 0 are skipped.
  void evaluate(const Vec2& x, double rw, const std::int32_t* candidatesBegin,
                const std::int32_t* candidatesEnd, const std::vector<Vec2>& positions, bool gradients,
                MlsResult& out, const std::uint8_t* active = nullptr) const;

  /// Gathers the candidates (skipping nodes with active[j] == 0) with their offsets from `centre`.
  static void gather(const Vec2& centre, const std::int32_t* candidatesBegin,
                     const std::int32_t* candidatesEnd, const std::vector<Vec2>& positions,
                     MlsCandidates& out, const std::uint8_t* active = nullptr);

  /// Shape functions at x = candidates.centre + `offset` [m] from gathered candidates: the same as
  /// evaluate() at x with the same candidates, up to round-off.
  void evaluate(const MlsCandidates& candidates, const Vec2& offset, double rw, bool gradients,
                MlsResult& out) const;

  /// Linear-basis shape functions at the `points` points candidates.centre + offsets[p] [m] (no
  /// gradients): equal to evaluate() at each of them. False, leaving `out` unusable, with the
  /// quadratic basis or when a point's fit would not be the linear one (fewer than 3 candidates in
  /// support or a near-singular moment matrix): the caller then evaluates the points one by one,
  /// with evaluate()'s fallbacks.
  bool fitLinearAt(const MlsCandidates& candidates, const Vec2* offsets, std::size_t points, double rw,
                   MlsPointFits& out) const;

  MlsBasis basis() const { return basis_; }

 private:
  bool fitQuadratic(double rw, bool gradients, MlsResult& out) const;
  bool fitLinear(double rw, bool gradients, MlsResult& out) const;
  MlsBasis basis_;
  double rcondLimit_;
};

}  // namespace mlpgr::method
