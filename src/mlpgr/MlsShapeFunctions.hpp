#pragma once
// Moving-least-squares shape functions Phi_j(x) (METHOD.md Sec. 4; paper Eq. 14): basis centred at
// the evaluation point, linear [1, dx, dz] or quadratic [1, dx, dz, dx^2, dx dz, dz^2] in offsets
// scaled by the support radius, quartic spline weight. Where the moment matrix is near-singular or
// the neighbours are too few, the order drops (quadratic -> linear -> Shepard); the order used is
// returned so callers can count fallbacks. Gradients are the diffuse derivatives of the local fit,
// exact for fields the basis reproduces. Positions [m]; Phi dimensionless; dPhi [1/m].
#include <cstdint>
#include <vector>

#include "core/Types.hpp"

namespace mlpgr::method {

enum class MlsBasis { Linear = 1, Quadratic = 2 };
enum class MlsOrder { None = -1, Shepard = 0, Linear = 1, Quadratic = 2 };

/// Reusable workspace: candidates in, shape functions out (no allocation after warm-up).
struct MlsResult {
  std::vector<std::int32_t> nodes;   ///< node indices with non-zero weight
  std::vector<std::int32_t> local;   ///< position of each node in the candidate range
  std::vector<double> phi;           ///< Phi_j(x)
  std::vector<double> dphiX, dphiZ;  ///< dPhi_j/dx, dPhi_j/dz (only when gradients are asked for)
  MlsOrder order = MlsOrder::None;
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

  MlsBasis basis() const { return basis_; }

 private:
  bool fit(int order, const Vec2& x, double rw, const std::vector<Vec2>& positions, bool gradients,
           MlsResult& out) const;
  MlsBasis basis_;
  double rcondLimit_;
};

}  // namespace mlpgr::method
