// HhtIntegrator: properties of the HHT-alpha / Newmark family on a cantilever beam.
#include <gtest/gtest.h>

#include <cmath>

#include "beam/HhtIntegrator.hpp"
#include "core/Error.hpp"
#include "core/Types.hpp"

namespace mlpgr::beam {
namespace {

BeamModel cantilever(int elements) {
  return BeamModel("cantilever", 1.0, 1.0, 1.0, elements, {{SupportType::Clamped, 0.0}});
}

double energy(const BeamModel& beam, const BeamState& s) {
  return beam.kineticEnergy(s.velocity) + beam.strainEnergy(s.displacement);
}

TEST(HhtIntegrator, ParametersFollowAlpha) {
  const BeamModel beam = cantilever(4);
  const HhtIntegrator hht(beam, -0.1);
  EXPECT_NEAR(hht.beta(), 1.1 * 1.1 / 4.0, 1e-15);
  EXPECT_NEAR(hht.gamma(), 0.6, 1e-15);
  EXPECT_THROW(HhtIntegrator(beam, -0.4), InputError);
  EXPECT_THROW(HhtIntegrator(beam, 0.1), InputError);
}

TEST(HhtIntegrator, InitialAccelerationSatisfiesTheEquationOfMotion) {
  const BeamModel beam = cantilever(6);
  HhtIntegrator hht(beam, -0.05);
  const Vector f = beam.loadFromFunction([](double s) { return 1.0 + s; });
  const Vector u = 0.3 * beam.solveStatic(f);
  hht.initialise(u, Vector::Zero(u.size()), f);
  const Vector residual = beam.mass() * hht.state().acceleration + beam.stiffness() * u - f;
  EXPECT_LT(residual.norm(), 1e-12 * f.norm());  // one sparse LDLT solve: round-off
}

TEST(HhtIntegrator, AlphaZeroConservesFreeVibrationEnergy) {
  // alpha = 0 is the trapezoidal rule (Newmark average acceleration), which conserves
  // v^T M v / 2 + u^T K u / 2 exactly for a linear undamped system; what remains is round-off of the
  // factorised solves accumulating over 1000 steps, far below 1e-6.
  const BeamModel beam = cantilever(10);
  HhtIntegrator hht(beam, 0.0);
  const Vector zero = Vector::Zero(beam.freeDofCount());
  hht.initialise(beam.solveStatic(beam.loadFromFunction([](double) { return 1.0; })), zero, zero);
  const double e0 = energy(beam, hht.state());
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    hht.step(0.01, zero, zero);
    hht.commit();
    worst = std::max(worst, std::fabs(energy(beam, hht.state()) - e0));
  }
  EXPECT_LT(worst, 1e-6 * e0);
  EXPECT_EQ(hht.factorisationCount(), 1);  // one dt: one factorisation of the effective matrix
}

TEST(HhtIntegrator, AlphaZeroFollowsTheTrapezoidalRecurrenceExactly) {
  // One mode q'' + w^2 q = 0 under the trapezoidal rule from q = 1, q' = 0 gives q_n = cos(n theta)
  // with cos(theta) = (1 - W^2/4) / (1 + W^2/4), W = w dt: the modal coordinate of the beam must follow
  // it to round-off (1e-9 over 200 steps).
  const BeamModel beam = cantilever(8);
  const Modes modes = beam.modes(1);
  const Vector phi = modes.shapes.col(0);
  const double omega = 2.0 * pi * modes.frequencies[0];
  const double dt = 0.05;
  const double w2 = omega * omega * dt * dt;
  const double theta = std::acos((1.0 - w2 / 4.0) / (1.0 + w2 / 4.0));
  HhtIntegrator hht(beam, 0.0);
  const Vector zero = Vector::Zero(beam.freeDofCount());
  hht.initialise(phi, zero, zero);
  for (int n = 1; n <= 200; ++n) {
    hht.step(dt, zero, zero);
    hht.commit();
    const double q = phi.dot(beam.mass() * hht.state().displacement);
    ASSERT_NEAR(q, std::cos(n * theta), 1e-9) << "step " << n;
  }
}

/// Modal amplitude sqrt(q^2 + (q'/omega)^2) of an M-normalised mode.
double amplitude(const BeamModel& beam, const BeamState& s, const Vector& phi, double omega) {
  const double q = phi.dot(beam.mass() * s.displacement);
  const double qdot = phi.dot(beam.mass() * s.velocity);
  return std::hypot(q, qdot / omega);
}

TEST(HhtIntegrator, NegativeAlphaDampsHighModesMuchMoreThanTheFirst) {
  // alpha = -0.1 with dt = T1/50: the first mode (w dt = 0.13) keeps its amplitude to within a few
  // per mille over 100 steps, the sixth (w dt = 10) has spectral radius near (1 + alpha)/(1 - alpha) =
  // 0.82 per step and dies out. Bounds: first mode > 0.99, sixth < 1e-3 of its initial amplitude.
  const BeamModel beam = cantilever(20);
  const Modes modes = beam.modes(6);
  const Vector first = modes.shapes.col(0), sixth = modes.shapes.col(5);
  const double w1 = 2.0 * pi * modes.frequencies[0], w6 = 2.0 * pi * modes.frequencies[5];
  const double dt = 1.0 / (50.0 * modes.frequencies[0]);
  HhtIntegrator hht(beam, -0.1);
  const Vector zero = Vector::Zero(beam.freeDofCount());
  hht.initialise(first + sixth, zero, zero);
  const double a1 = amplitude(beam, hht.state(), first, w1);
  const double a6 = amplitude(beam, hht.state(), sixth, w6);
  for (int n = 0; n < 100; ++n) {
    hht.step(dt, zero, zero);
    hht.commit();
  }
  const double decay1 = amplitude(beam, hht.state(), first, w1) / a1;
  const double decay6 = amplitude(beam, hht.state(), sixth, w6) / a6;
  EXPECT_GT(decay1, 0.99);
  EXPECT_LT(decay6, 1e-3);
  RecordProperty("decayFirstMode", std::to_string(decay1));
  RecordProperty("decaySixthMode", std::to_string(decay6));
}

TEST(HhtIntegrator, StepDoesNotChangeTheCommittedState) {
  // The coupling iteration calls step() repeatedly within a time step: the same loads must give the
  // same trial state whatever was tried in between (deterministic arithmetic: agreement to 1e-14).
  const BeamModel beam = cantilever(6);
  HhtIntegrator hht(beam, -0.05);
  const Vector f = beam.loadFromFunction([](double s) { return s; });
  const Vector g = beam.loadFromFunction([](double s) { return 1.0 - 2.0 * s; });
  const Vector zero = Vector::Zero(beam.freeDofCount());
  hht.initialise(zero, zero, zero);
  hht.step(0.01, f, zero);
  hht.commit();
  const std::vector<double> committed = hht.stateVector();
  const BeamState first = hht.step(0.01, f, f);
  hht.step(0.01, g, f);
  const BeamState again = hht.step(0.01, f, f);
  const double scale = first.displacement.norm();
  EXPECT_LT((first.displacement - again.displacement).norm(), 1e-14 * scale);
  EXPECT_LT((first.velocity - again.velocity).norm(), 1e-14 * first.velocity.norm());
  EXPECT_EQ(hht.stateVector(), committed);  // nothing committed by step()
  hht.commit();
  EXPECT_LT((hht.state().displacement - again.displacement).norm(), 1e-14 * scale);
  EXPECT_THROW(hht.commit(), std::logic_error);  // no step since the commit
}

TEST(HhtIntegrator, RefactorisesOnlyWhenDtChanges) {
  const BeamModel beam = cantilever(4);
  HhtIntegrator hht(beam, -0.05);
  const Vector zero = Vector::Zero(beam.freeDofCount());
  for (int n = 0; n < 5; ++n) hht.step(0.01, zero, zero);
  EXPECT_EQ(hht.factorisationCount(), 1);
  hht.step(0.02, zero, zero);
  hht.step(0.02, zero, zero);
  EXPECT_EQ(hht.factorisationCount(), 2);
}

TEST(HhtIntegrator, StateVectorRestartGivesTheSameSteps) {
  const BeamModel beam = cantilever(5);
  const Vector f = beam.loadFromFunction([](double) { return 2.0; });
  const Vector zero = Vector::Zero(beam.freeDofCount());
  HhtIntegrator original(beam, -0.1);
  original.initialise(zero, zero, zero);
  original.step(0.02, f, zero);
  original.commit();
  HhtIntegrator restarted(beam, -0.1);
  restarted.setStateVector(original.stateVector());
  const BeamState a = original.step(0.02, f, f);
  const BeamState b = restarted.step(0.02, f, f);
  EXPECT_LT((a.displacement - b.displacement).norm(), 1e-14 * a.displacement.norm());
  EXPECT_THROW(restarted.setStateVector(std::vector<double>(7, 0.0)), InputError);
}

}  // namespace
}  // namespace mlpgr::beam
