#include "beam/HhtIntegrator.hpp"

#include <stdexcept>
#include <string>

#include "core/Error.hpp"

namespace mlpgr::beam {

HhtIntegrator::HhtIntegrator(const BeamModel& model, double alpha)
    : stiffness_(model.stiffness()),
      mass_(model.mass()),
      alpha_(alpha),
      beta_((1.0 - alpha) * (1.0 - alpha) / 4.0),
      gamma_((1.0 - 2.0 * alpha) / 2.0) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0)) {
    throw InputError("plate '" + model.name() + "': HHT alpha must be in [-1/3, 0], got " +
                     std::to_string(alpha));
  }
  const Vector zero = Vector::Zero(dofCount());
  state_ = {zero, zero, zero};
}

void HhtIntegrator::checkSize(const Vector& v, const char* what) const {
  if (v.size() != dofCount()) {
    throw std::invalid_argument(std::string("HhtIntegrator: ") + what + " has " + std::to_string(v.size()) +
                                " entries for " + std::to_string(dofCount()) + " free dofs");
  }
}

void HhtIntegrator::initialise(const Vector& displacement, const Vector& velocity, const Vector& load) {
  checkSize(displacement, "the displacement");
  checkSize(velocity, "the velocity");
  checkSize(load, "the load");
  Eigen::SimplicialLDLT<SparseMatrix> massSolver(mass_);
  if (massSolver.info() != Eigen::Success) throw NumericalError("HhtIntegrator: the mass matrix is singular");
  state_.displacement = displacement;
  state_.velocity = velocity;
  state_.acceleration = massSolver.solve(load - stiffness_ * displacement);
  hasTrial_ = false;
}

void HhtIntegrator::factorise(double dt) {
  const SparseMatrix effective = mass_ + ((1.0 + alpha_) * beta_ * dt * dt) * stiffness_;
  effective_ = std::make_unique<Eigen::SimplicialLDLT<SparseMatrix>>(effective);
  if (effective_->info() != Eigen::Success) {
    throw NumericalError("HhtIntegrator: the factorisation of the effective matrix failed");
  }
  factorisedDt_ = dt;
  ++factorisations_;
}

BeamState HhtIntegrator::step(double dt, const Vector& loadAtNewTime, const Vector& loadAtOldTime) {
  if (!(dt > 0.0))
    throw std::invalid_argument("HhtIntegrator::step: dt must be > 0, got " + std::to_string(dt));
  checkSize(loadAtNewTime, "the load at the new time");
  checkSize(loadAtOldTime, "the load at the old time");
  if (!effective_ || dt != factorisedDt_) factorise(dt);
  const BeamState& old = state_;
  const Vector predicted =
      old.displacement + dt * old.velocity + (dt * dt * (0.5 - beta_)) * old.acceleration;
  const Vector rhs = (1.0 + alpha_) * (loadAtNewTime - stiffness_ * predicted) -
                     alpha_ * (loadAtOldTime - stiffness_ * old.displacement);
  BeamState next;
  next.acceleration = effective_->solve(rhs);
  next.displacement = predicted + (beta_ * dt * dt) * next.acceleration;
  next.velocity = old.velocity + dt * ((1.0 - gamma_) * old.acceleration + gamma_ * next.acceleration);
  if (!next.displacement.allFinite() || !next.velocity.allFinite()) {
    throw NumericalError(
        "HhtIntegrator: the beam state is not finite after a step of dt = " + std::to_string(dt) + " s");
  }
  trial_ = next;
  hasTrial_ = true;
  return next;
}

void HhtIntegrator::commit() {
  if (!hasTrial_) throw std::logic_error("HhtIntegrator::commit: no step since the last commit");
  state_ = trial_;
  hasTrial_ = false;
}

std::vector<double> HhtIntegrator::stateVector() const {
  const int n = dofCount();
  std::vector<double> values(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    values[i] = state_.displacement[i];
    values[n + i] = state_.velocity[i];
    values[2 * n + i] = state_.acceleration[i];
  }
  return values;
}

void HhtIntegrator::setStateVector(const std::vector<double>& values) {
  const int n = dofCount();
  if (values.size() != 3 * static_cast<std::size_t>(n)) {
    throw InputError("beam state: " + std::to_string(values.size()) + " values, expected " +
                     std::to_string(3 * n) + " (displacement, velocity, acceleration of " +
                     std::to_string(n) + " free dofs)");
  }
  for (int i = 0; i < n; ++i) {
    state_.displacement[i] = values[i];
    state_.velocity[i] = values[n + i];
    state_.acceleration[i] = values[2 * n + i];
  }
  hasTrial_ = false;
}

}  // namespace mlpgr::beam
