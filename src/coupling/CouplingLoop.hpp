#pragma once
// Per-time-step driver of the near-strongly coupled partitioned (NSCP) iteration (paper Table 1,
// METHOD.md Sec. 9). It sees the participants only through the interface displacement vector D
// [m]: the caller supplies the predictor D_0 and an operator D -> D~ that runs one fluid re-solve
// (fluid positions frozen) plus one structure step from the start-of-step state.
//
// Convergence test, with RMS(x) = |x|_2 / sqrt(size): RMS(r_i) <= tolAbs + tolRel RMS(D~_{i+1}),
// r_i = D~_{i+1} - D_i. RMS (not the 2-norm) keeps the tolerances independent of the number of
// interface degrees of freedom, i.e. of refinement.
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "coupling/CouplingConfig.hpp"
#include "coupling/Relaxation.hpp"

namespace mlpgr::coupling {

/// One fluid re-solve + structure step: interface displacement in, new interface displacement out.
using CouplingOperator = std::function<Eigen::VectorXd(const Eigen::VectorXd& displacement)>;

/// Outcome of one time step's coupling iteration.
struct CouplingResult {
  bool converged = false;         ///< explicit scheme: always true (one pass by design, nothing tested)
  int iterations = 0;             ///< operator calls made
  std::vector<double> residuals;  ///< RMS(r_i) [m] after each call
  double tolerance = 0.0;         ///< tolAbs + tolRel RMS(D~) [m] at the last call
  double omega = 0.0;             ///< relaxation factor of the last update (Relaxation::omega)
  /// Input D_i and output D~_{i+1} of the last call. The participants are left in the state of
  /// that call (fluid solved with `input`, structure stepped to `output`); accept `output`.
  Eigen::VectorXd input;
  Eigen::VectorXd output;
};

/// RMS(x) = |x|_2 / sqrt(size); 0 for an empty vector.
double rms(const Eigen::VectorXd& x);

class CouplingLoop {
 public:
  explicit CouplingLoop(const CouplingConfig& config);

  /// Iterates one time step from `predictor` until converged or maxIter calls. Not converged:
  /// throws NumericalError (step, iterations, last residual, tolerance) unless allowNonConverged,
  /// in which case it logs a warning and returns converged = false. A non-finite or wrongly sized
  /// operator output, or a residual that overflows (divergence), always throws NumericalError.
  /// `step` is only used in messages.
  CouplingResult solve(const Eigen::VectorXd& predictor, const CouplingOperator& apply, long step);

  const CouplingConfig& config() const { return config_; }
  const Relaxation& relaxation() const { return *relaxation_; }

 private:
  Eigen::VectorXd evaluate(const CouplingOperator& apply, const Eigen::VectorXd& input, long step,
                           int iteration) const;
  void reportNotConverged(const CouplingResult& result, long step) const;
  CouplingConfig config_;
  std::unique_ptr<Relaxation> relaxation_;
};

}  // namespace mlpgr::coupling
