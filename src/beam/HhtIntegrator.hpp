#pragma once
// HHT-alpha time integration of M a + K u = f (paper Eq. 25, METHOD.md Sec. 9) on the free dofs of a
// BeamModel: M a_{n+1} + (1 + alpha) K u_{n+1} - alpha K u_n = (1 + alpha) f_{n+1} - alpha f_n, with the
// Newmark updates, beta = (1 - alpha)^2 / 4, gamma = (1 - 2 alpha) / 2 and alpha in [-1/3, 0] (0:
// trapezoidal rule, energy-conserving; negative: damps the high modes). Units as in BeamModel:
// u [m, -], v [m/s, 1/s], a [m/s^2, 1/s^2], loads [N/m, N] per metre width.
// step() computes a trial state without changing the committed one, so that the coupling iteration
// can call it many times per time step; commit() accepts the last trial. The effective matrix
// M + (1 + alpha) beta dt^2 K is factorised once per dt (again only when dt changes).
#include <Eigen/SparseCholesky>
#include <memory>
#include <vector>

#include "beam/BeamModel.hpp"

namespace mlpgr::beam {

/// Displacement, velocity and acceleration on the free dofs.
struct BeamState {
  Vector displacement;
  Vector velocity;
  Vector acceleration;
};

class HhtIntegrator {
 public:
  /// Starts at rest (u = v = a = 0). Throws InputError if alpha is outside [-1/3, 0].
  HhtIntegrator(const BeamModel& model, double alpha);

  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  double gamma() const { return gamma_; }
  int dofCount() const { return static_cast<int>(mass_.rows()); }

  /// Sets the committed state to (u0, v0, a0) with a0 from M a0 = f0 - K u0.
  void initialise(const Vector& displacement, const Vector& velocity, const Vector& load);

  /// The state at t + dt for the loads at t + dt and at t; the committed state is unchanged.
  BeamState step(double dt, const Vector& loadAtNewTime, const Vector& loadAtOldTime);
  /// Makes the last step()'s result the committed state. Throws std::logic_error without a step.
  void commit();

  const BeamState& state() const { return state_; }
  /// Number of factorisations of the effective matrix so far (one per distinct dt).
  int factorisationCount() const { return factorisations_; }

  /// The committed state as [u; v; a] (3 dofCount() values), for restart files.
  std::vector<double> stateVector() const;
  /// Restores a state from stateVector(); throws InputError if the size does not match.
  void setStateVector(const std::vector<double>& values);

 private:
  void factorise(double dt);
  void checkSize(const Vector& v, const char* what) const;

  SparseMatrix stiffness_;
  SparseMatrix mass_;
  double alpha_;
  double beta_;
  double gamma_;
  BeamState state_;
  BeamState trial_;
  bool hasTrial_ = false;
  double factorisedDt_ = 0.0;
  int factorisations_ = 0;
  std::unique_ptr<Eigen::SimplicialLDLT<SparseMatrix>> effective_;
};

}  // namespace mlpgr::beam
