// A small nonlinear added-mass model of a wet structure, the case where partitioned coupling is
// hard: n masses m_s on springs K in a fluid that adds the mass m_a Mhat (Mhat symmetric positive
// definite, largest eigenvalue 1) and a quadratic drag c |v| v. Newmark (average acceleration) in
// time. One coupling operator call = "fluid" (force from the displacement guess D) + "structure"
// (new displacement D~ under that force). Its slope is about -(m_a/m_s) Mhat, so plain iteration
// diverges once m_a/m_s > 1. The reference is the monolithic step solved by Newton.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include <Eigen/Dense>

#include "core/Error.hpp"
#include "coupling/CouplingLoop.hpp"

namespace mlpgr::coupling {
namespace {

constexpr int kDofs = 4;
constexpr double kDt = 0.01;     // [s]
constexpr double kMs = 1.0;      // structure mass per dof [kg]
constexpr double kDrag = 50.0;   // [kg/m]
constexpr double kSpring = 1.0;  // [N/m]

struct State {
  Eigen::VectorXd d = Eigen::VectorXd::Zero(kDofs), v = Eigen::VectorXd::Zero(kDofs),
                  a = Eigen::VectorXd::Zero(kDofs);
};

class AddedMassModel {
 public:
  explicit AddedMassModel(double massRatio) : ma_(massRatio * kMs) {
    Eigen::MatrixXd shape = Eigen::MatrixXd::Zero(kDofs, kDofs);
    stiffness_ = Eigen::MatrixXd::Zero(kDofs, kDofs);
    for (int i = 0; i < kDofs; ++i) {
      shape(i, i) = 0.5;
      stiffness_(i, i) = 2.0 * kSpring;
      if (i + 1 < kDofs) {
        shape(i, i + 1) = shape(i + 1, i) = 0.25;
        stiffness_(i, i + 1) = stiffness_(i + 1, i) = -kSpring;
      }
    }
    mhat_ = shape / Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(shape).eigenvalues().maxCoeff();
    structure_ = (kMs * 4.0 / (kDt * kDt) * Eigen::MatrixXd::Identity(kDofs, kDofs) + stiffness_).ldlt();
  }

  Eigen::VectorXd acceleration(const State& s, const Eigen::VectorXd& d) const {
    return 4.0 / (kDt * kDt) * (d - s.d - kDt * s.v) - s.a;
  }
  Eigen::VectorXd velocity(const State& s, const Eigen::VectorXd& d) const {
    return s.v + 0.5 * kDt * (s.a + acceleration(s, d));
  }
  Eigen::VectorXd externalForce(double t) const {
    Eigen::VectorXd shape(kDofs);
    shape << 1.0, 0.6, -0.3, 0.8;
    return 3.0 * std::sin(2.0 * 3.14159265358979 * t / 0.1) * shape;
  }
  /// "Fluid": force on the structure for the interface displacement guess d at time t.
  Eigen::VectorXd fluidForce(const State& s, const Eigen::VectorXd& d, double t) const {
    const Eigen::VectorXd v = velocity(s, d);
    return externalForce(t) - ma_ * mhat_ * acceleration(s, d) - kDrag * v.cwiseAbs().cwiseProduct(v);
  }
  /// "Structure": Newmark step of m_s a + K d = F.
  Eigen::VectorXd structureStep(const State& s, const Eigen::VectorXd& force) const {
    return structure_.solve(force + kMs * (4.0 / (kDt * kDt) * (s.d + kDt * s.v) + s.a));
  }
  CouplingOperator coupledOperator(const State& s, double t) const {
    return [this, s, t](const Eigen::VectorXd& d) -> Eigen::VectorXd {
      return structureStep(s, fluidForce(s, d, t));
    };
  }
  /// Monolithic reference: m_s a + K d - F(d) = 0 solved by Newton with the exact Jacobian.
  Eigen::VectorXd monolithicStep(const State& s, double t) const {
    Eigen::VectorXd d = s.d;
    for (int it = 0; it < 50; ++it) {
      const Eigen::VectorXd residual = kMs * acceleration(s, d) + stiffness_ * d - fluidForce(s, d, t);
      const Eigen::VectorXd v = velocity(s, d);
      const Eigen::MatrixXd jacobian =
          (kMs * Eigen::MatrixXd::Identity(kDofs, kDofs) + ma_ * mhat_) * (4.0 / (kDt * kDt)) + stiffness_ +
          Eigen::MatrixXd((2.0 * kDrag * v.cwiseAbs() * (2.0 / kDt)).asDiagonal());
      const Eigen::VectorXd step = jacobian.partialPivLu().solve(residual);
      d -= step;
      if (step.norm() <= 1e-15 * (1.0 + d.norm())) break;
    }
    return d;
  }
  State advance(const State& s, const Eigen::VectorXd& d) const {
    State next;
    next.d = d;
    next.a = acceleration(s, d);
    next.v = velocity(s, d);
    return next;
  }

 private:
  double ma_;
  Eigen::MatrixXd mhat_, stiffness_;
  Eigen::LDLT<Eigen::MatrixXd> structure_;
};

struct SweepResult {
  bool allConverged = true;
  int calls = 0;
  double worstError = 0.0;  ///< max over steps of |D - D_monolithic| / |D_monolithic|
};

SweepResult runSteps(double massRatio, const CouplingConfig& config, int steps) {
  const AddedMassModel model(massRatio);
  CouplingLoop loop(config);
  State state;
  SweepResult out;
  for (int n = 0; n < steps; ++n) {
    const double t = (n + 1) * kDt;
    CouplingResult result;
    try {
      result = loop.solve(state.d, model.coupledOperator(state, t), n);
    } catch (const NumericalError&) {  // divergence to overflow
      out.allConverged = false;
      return out;
    }
    out.allConverged = out.allConverged && result.converged;
    out.calls += result.iterations;
    if (!result.converged) return out;
    const Eigen::VectorXd reference = model.monolithicStep(state, t);
    out.worstError = std::max(out.worstError, (result.output - reference).norm() / reference.norm());
    state = model.advance(state, result.output);
  }
  return out;
}

CouplingConfig config(RelaxationKind kind, double omega0) {
  CouplingConfig c;
  c.relaxation = kind;
  c.omega0 = omega0;
  c.tolAbs = 1e-13;
  c.tolRel = 1e-10;
  c.maxIter = 300;
  c.reuse = 3;
  c.allowNonConverged = true;
  return c;
}

constexpr int kSteps = 20;
const double kRatios[] = {0.1, 0.5, 2.0, 5.0, 10.0};

// Plain fixed-point iteration (constant omega 1 = the explicit exchange repeated within a step)
// converges for m_a/m_s < 1 and diverges above 1: its slope is about -(m_a/m_s) Mhat, whose
// largest eigenvalue is 1. Divergent: the residual grows by over 1e3 in 30 calls, or overflows.
TEST(AddedMass, PlainIterationDivergesOnceAddedMassExceedsStructureMass) {
  for (double ratio : kRatios) {
    CouplingConfig c = config(RelaxationKind::Constant, 1.0);
    if (ratio < 1.0) {
      EXPECT_TRUE(runSteps(ratio, c, kSteps).allConverged) << "m_a/m_s = " << ratio;
      continue;
    }
    c.maxIter = 30;
    const AddedMassModel model(ratio);
    const State start;
    try {
      const auto result = CouplingLoop(c).solve(start.d, model.coupledOperator(start, kDt), 0);
      EXPECT_FALSE(result.converged) << "m_a/m_s = " << ratio;
      EXPECT_GT(result.residuals.back(), 1e3 * result.residuals.front()) << "m_a/m_s = " << ratio;
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("coupling diverged at step 0"), std::string::npos) << e.what();
    }
  }
}

// Aitken and IQN-ILS converge across the sweep to the monolithic solution. Error bound: the
// residual tolerance (1e-10 relative) times |J (I - J)^{-1}| ~ 1 for slope J ~ -m_a/m_s, with
// margin 100 for the accumulated nonlinear difference over 20 steps.
TEST(AddedMass, AitkenAndIqnIlsConvergeAcrossTheMassRatioSweep) {
  std::cout << "m_a/m_s   aitken calls/step   IQN-ILS calls/step   (" << kDofs << " dofs, " << kSteps
            << " steps)\n";
  for (double ratio : kRatios) {
    const SweepResult aitken = runSteps(ratio, config(RelaxationKind::Aitken, 0.5), kSteps);
    const SweepResult iqn = runSteps(ratio, config(RelaxationKind::IqnIls, 0.5), kSteps);
    std::cout << std::setw(7) << ratio << std::setw(18) << std::fixed << std::setprecision(2)
              << aitken.calls / double(kSteps) << std::setw(21) << iqn.calls / double(kSteps) << '\n'
              << std::defaultfloat;
    EXPECT_TRUE(aitken.allConverged) << "aitken, m_a/m_s = " << ratio;
    EXPECT_TRUE(iqn.allConverged) << "IQN-ILS, m_a/m_s = " << ratio;
    EXPECT_LT(aitken.worstError, 1e-8) << "aitken, m_a/m_s = " << ratio;
    EXPECT_LT(iqn.worstError, 1e-8) << "IQN-ILS, m_a/m_s = " << ratio;
    // Strong added mass is where quasi-Newton pays off (METHOD.md Sec. 9).
    if (ratio >= 2.0) {
      EXPECT_LT(iqn.calls, aitken.calls) << "m_a/m_s = " << ratio;
    }
  }
}

}  // namespace
}  // namespace mlpgr::coupling
