// Relaxation rules on linear fixed-point problems D = A D + b with the known solution
// D* = (I - A)^{-1} b: contraction factors, Aitken's exact secant, IQN-ILS finite termination,
// reuse of previous steps, and the QR filter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>

#include <Eigen/Dense>

#include "core/Error.hpp"
#include "coupling/CouplingLoop.hpp"
#include "coupling/Relaxation.hpp"

namespace mlpgr::coupling {
namespace {

Eigen::VectorXd scalarVector(double x) { return Eigen::VectorXd::Constant(1, x); }

CouplingOperator linearMap(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  return [a, b](const Eigen::VectorXd& d) -> Eigen::VectorXd { return a * d + b; };
}

CouplingConfig tightConfig(RelaxationKind kind, double omega0) {
  CouplingConfig c;
  c.relaxation = kind;
  c.omega0 = omega0;
  c.tolAbs = 1e-14;
  c.tolRel = 1e-11;
  c.maxIter = 200;
  c.allowNonConverged = true;
  return c;
}

/// Entries uniform in [-1, 1) from a fixed-seed mt19937 (its output is fixed by the standard).
Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::uint32_t seed) {
  std::mt19937 engine(seed);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = 2.0 * (engine() / 4294967296.0) - 1.0;
  return m;
}

/// A with spectral radius `radius` (non-symmetric), I - A far from singular (checked).
Eigen::MatrixXd randomIterationMatrix(int n, double radius, std::uint32_t seed) {
  const Eigen::MatrixXd m = randomMatrix(n, n, seed);
  const double rho = m.eigenvalues().cwiseAbs().maxCoeff();
  return (radius / rho) * m;
}

double conditionOfIminusA(const Eigen::MatrixXd& a) {
  const Eigen::MatrixXd s = Eigen::MatrixXd::Identity(a.rows(), a.cols()) - a;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(s);
  return svd.singularValues()(0) / svd.singularValues()(s.rows() - 1);
}

// Plain fixed-point iteration (the explicit rule applied repeatedly, i.e. Gauss-Seidel coupling)
// multiplies the error by a each pass: converges for |a| < 1, diverges for |a| > 1.
TEST(LinearFixedPoint, ExplicitRuleRepeatedContractsByTheMapSlope) {
  for (double a : {0.5, -0.8, -2.0, 1.5}) {
    const double b = 1.0, exact = b / (1.0 - a);
    ExplicitRelaxation rule;
    rule.beginStep();
    Eigen::VectorXd d = scalarVector(0.0);
    double error = std::abs(d(0) - exact);
    for (int i = 0; i < 10; ++i) {
      d = rule.next(d, scalarVector(a * d(0) + b));
      const double newError = std::abs(d(0) - exact);
      // Error ratio is exactly |a| in exact arithmetic; 1e-9 allows rounding near convergence.
      EXPECT_NEAR(newError / error, std::abs(a), 1e-9) << "a = " << a;
      error = newError;
    }
    if (std::abs(a) < 1.0) {
      EXPECT_LT(error, 0.2 * std::abs(exact));
    } else {
      EXPECT_GT(error, 50.0 * std::abs(exact));
    }
  }
}

// Constant relaxation: error factor 1 + omega (a - 1). a = -2, omega 0.5: factor -0.5 (converges);
// a = -4, omega 0.5: factor -1.5 (diverges); a = -2, omega 1: factor -2 (diverges).
TEST(LinearFixedPoint, ConstantRelaxationConvergesExactlyWhereItsFactorIsBelowOne) {
  struct Case {
    double a, omega;
    bool converges;
  };
  for (const Case& k :
       {Case{-2.0, 0.5, true}, Case{-4.0, 0.5, false}, Case{-2.0, 1.0, false}, Case{0.5, 1.0, true}}) {
    CouplingConfig config = tightConfig(RelaxationKind::Constant, k.omega);
    config.maxIter = 100;
    CouplingLoop loop(config);
    const auto result = loop.solve(scalarVector(0.0), linearMap(scalarVector(k.a), scalarVector(1.0)), 0);
    EXPECT_EQ(result.converged, k.converges) << "a " << k.a << " omega " << k.omega;
    const double factor = std::abs(1.0 + k.omega * (k.a - 1.0));
    // Residuals of a linear map scale by the same factor as the error (1e-9: rounding).
    for (std::size_t i = 1; i < std::min<std::size_t>(result.residuals.size(), 8); ++i)
      EXPECT_NEAR(result.residuals[i] / result.residuals[i - 1], factor, 1e-9);
  }
}

// Aitken on a linear scalar map: the second factor is the exact secant 1/(1 - a), so the third
// operator call (two after the first) sees a zero residual, for contractive and non-contractive a.
TEST(LinearFixedPoint, AitkenIsExactOnScalarLinearMapsAfterTwoUpdates) {
  for (double a : {0.5, -3.0, 2.0, -9.0}) {
    const double b = 0.3, exact = b / (1.0 - a);
    CouplingLoop loop(tightConfig(RelaxationKind::Aitken, 0.5));
    const auto result = loop.solve(scalarVector(0.1), linearMap(scalarVector(a), scalarVector(b)), 0);
    EXPECT_TRUE(result.converged) << "a = " << a;
    EXPECT_EQ(result.iterations, 3) << "a = " << a;
    // Rounding only: a few ulps of the solution.
    EXPECT_NEAR(result.output(0), exact, 1e-13 * std::abs(exact)) << "a = " << a;
    EXPECT_NEAR(result.omega, 1.0 / (1.0 - a), 1e-12) << "a = " << a;
  }
}

TEST(LinearFixedPoint, AitkenClipsTheFactorAndStartsEachStepFromOmega0) {
  // a = 0.99: exact secant 100 > omegaMax 10, so the factor is clipped and convergence is slower.
  CouplingConfig config = tightConfig(RelaxationKind::Aitken, 0.5);
  config.omegaMax = 10.0;
  CouplingLoop loop(config);
  const auto result = loop.solve(scalarVector(0.0), linearMap(scalarVector(0.99), scalarVector(1.0)), 0);
  EXPECT_DOUBLE_EQ(std::abs(result.omega), 10.0);
  EXPECT_GT(result.iterations, 3);

  AitkenRelaxation rule(0.5, 1e-3, 10.0, true);
  rule.beginStep();
  rule.next(scalarVector(0.0), scalarVector(1.0));
  rule.next(scalarVector(0.5), scalarVector(1.0 + 0.5 * -3.0));  // a = -3: secant 0.25
  EXPECT_DOUBLE_EQ(rule.omega(), 0.25);
  rule.endStep();
  rule.beginStep();
  EXPECT_DOUBLE_EQ(rule.omega(), 0.25);  // from the last step, below omega0: kept
  AitkenRelaxation fresh(0.5, 1e-3, 10.0, true);
  fresh.beginStep();
  fresh.next(scalarVector(0.0), scalarVector(1.0));
  fresh.next(scalarVector(0.5), scalarVector(1.0 + 0.5 * 0.9));  // a = 0.9: secant 10
  fresh.endStep();
  fresh.beginStep();
  EXPECT_DOUBLE_EQ(fresh.omega(), 0.5);  // last step's 10 clipped to omega0
}

// IQN-ILS with full history on an n-dimensional linear map: the least-squares model is exact once
// n independent differences exist, so at most n + 1 updates, i.e. n + 2 operator calls (the last
// one confirming). Non-contractive: spectral radius 3.
TEST(LinearFixedPoint, IqnIlsTerminatesOnLinearMapsWithinNPlusOneUpdates) {
  for (int n : {1, 3, 6, 10}) {
    const Eigen::MatrixXd a = randomIterationMatrix(n, 3.0, 17u + static_cast<std::uint32_t>(n));
    ASSERT_LT(conditionOfIminusA(a), 1e4);
    const Eigen::VectorXd b = randomMatrix(n, 1, 5u);
    const Eigen::VectorXd exact = (Eigen::MatrixXd::Identity(n, n) - a).fullPivLu().solve(b);
    CouplingConfig config = tightConfig(RelaxationKind::IqnIls, 0.1);
    config.reuse = 0;
    CouplingLoop loop(config);
    const auto result = loop.solve(Eigen::VectorXd::Zero(n), linearMap(a, b), 0);
    std::cout << "IQN-ILS, n = " << n << ": " << result.iterations << " operator calls\n";
    EXPECT_TRUE(result.converged);
    EXPECT_LE(result.iterations, n + 2);
    // Tolerance: tolRel 1e-11 on the residual times cond(I - A) < 1e4.
    EXPECT_LT((result.output - exact).norm(), 1e-6 * exact.norm());
  }
}

// Constant relaxation and Aitken on the same non-contractive vector problem: plain iteration
// (omega 1) diverges; Aitken and IQN-ILS converge; IQN-ILS needs the fewest calls.
TEST(LinearFixedPoint, VectorNonContractiveProblemNeedsAcceleration) {
  const int n = 5;
  // Symmetric negative-definite A (eigenvalues -0.5 ... -4): the added-mass sign.
  const Eigen::MatrixXd q = randomMatrix(n, n, 3u).householderQr().householderQ();
  Eigen::VectorXd lambda(n);
  lambda << -0.5, -1.0, -2.0, -3.0, -4.0;
  const Eigen::MatrixXd a = q * lambda.asDiagonal() * q.transpose();
  const Eigen::VectorXd b = randomMatrix(n, 1, 4u);
  const Eigen::VectorXd exact = (Eigen::MatrixXd::Identity(n, n) - a).ldlt().solve(b);
  int calls[3] = {0, 0, 0};
  const RelaxationKind kinds[3] = {RelaxationKind::Constant, RelaxationKind::Aitken, RelaxationKind::IqnIls};
  for (int k = 0; k < 3; ++k) {
    CouplingConfig config = tightConfig(kinds[k], k == 0 ? 1.0 : 0.2);
    config.maxIter = 100;
    CouplingLoop loop(config);
    const auto result = loop.solve(Eigen::VectorXd::Zero(n), linearMap(a, b), 0);
    calls[k] = result.iterations;
    std::cout << relaxationName(kinds[k]) << ": " << result.iterations << " calls, converged "
              << result.converged << '\n';
    if (k == 0) {
      EXPECT_FALSE(result.converged);
      EXPECT_GT(result.residuals.back(), 1e6 * result.residuals.front());  // grows like 4^i
    } else {
      EXPECT_TRUE(result.converged);
      EXPECT_LT((result.output - exact).norm(), 1e-8 * exact.norm());  // cond(I - A) = 5/1.5
    }
  }
  EXPECT_LE(calls[2], n + 2);
  EXPECT_LT(calls[2], calls[1]);
}

/// Symmetric A = Q diag(lambda) Q^T with lambda_k = -4 * 0.6^k, scaled by `scale`: a few
/// non-contractive modes and many weak ones, like an added-mass operator on a fine interface.
Eigen::MatrixXd addedMassLikeMatrix(int n, double scale) {
  const Eigen::MatrixXd q = randomMatrix(n, n, 3u).householderQr().householderQ();
  Eigen::VectorXd lambda(n);
  for (int k = 0; k < n; ++k) lambda(k) = -4.0 * scale * std::pow(0.6, k);
  return q * lambda.asDiagonal() * q.transpose();
}

// A sequence of similar problems (A and b varying by 1 % and 5 % per step, predictor = last
// solution): reusing the differences of previous steps lowers the total number of operator calls.
TEST(LinearFixedPoint, IqnIlsReuseOfPreviousStepsLowersIterationCount) {
  const int n = 30, steps = 12;
  const Eigen::VectorXd b0 = randomMatrix(n, 1, 103u);
  const Eigen::VectorXd db = randomMatrix(n, 1, 104u);
  int total[3] = {0, 0, 0};
  const int reuse[3] = {0, 1, 3};
  for (int k = 0; k < 3; ++k) {
    CouplingConfig config = tightConfig(RelaxationKind::IqnIls, 0.1);
    config.tolRel = 1e-9;
    config.reuse = reuse[k];
    CouplingLoop loop(config);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    std::cout << "IQN-ILS reuse " << reuse[k] << ", calls per step:";
    for (int s = 0; s < steps; ++s) {
      const Eigen::MatrixXd a = addedMassLikeMatrix(n, 1.0 + 0.01 * s);
      const Eigen::VectorXd b = b0 + 0.05 * s * db;
      const auto result = loop.solve(d, linearMap(a, b), s);
      ASSERT_TRUE(result.converged);
      const Eigen::VectorXd exact = (Eigen::MatrixXd::Identity(n, n) - a).ldlt().solve(b);
      EXPECT_LT((result.output - exact).norm(), 1e-7 * exact.norm());  // tolRel 1e-9 x cond 5
      total[k] += result.iterations;
      std::cout << ' ' << result.iterations;
      d = result.output;
    }
    std::cout << "; total " << total[k] << '\n';
  }
  // Without reuse each step rebuilds the model from scratch; with reuse the old columns already
  // span the dominant modes. Require at least a third fewer calls with 3 steps reused.
  EXPECT_LT(total[1], total[0]);
  EXPECT_LT(total[2], (2 * total[0]) / 3);
}

// Parallel residual differences: the filter keeps only the newest column (with either scale),
// and the update equals the one-column least-squares step computed by hand.
TEST(LinearFixedPoint, IqnIlsFilterDropsLinearlyDependentColumns) {
  for (QrFilterScale scale : {QrFilterScale::Column, QrFilterScale::Largest}) {
    IqnIlsRelaxation rule(0.5, 0, 1e-8, scale);
    rule.beginStep();
    const Eigen::Vector3d x0(0, 0, 0), o0(1, 0, 0);  // r0 = (1 0 0)
    const Eigen::Vector3d x1 = rule.next(x0, o0);    // constant step: 0.5 r0
    EXPECT_TRUE(x1.isApprox(Eigen::Vector3d(0.5, 0, 0)));
    const Eigen::Vector3d o1 = x1 + Eigen::Vector3d(2, 0, 0);  // r1 = (2 0 0)
    const Eigen::Vector3d x2 = rule.next(x1, o1);
    const Eigen::Vector3d o2 = x2 + Eigen::Vector3d(4, 1e-12, 0);  // r2: dr2 = 2 dr1 + 1e-12 e2
    const Eigen::Vector3d x3 = rule.next(x2, o2);
    EXPECT_EQ(rule.columnCount(), 2);
    EXPECT_EQ(rule.lastKeptColumns(), 1);
    const Eigen::Vector3d dr(2, 1e-12, 0), dout = o2 - o1, r2(4, 1e-12, 0);
    const double c = -dr.dot(r2) / dr.squaredNorm();
    EXPECT_TRUE(x3.allFinite());
    EXPECT_TRUE(x3.isApprox(o2 + c * dout, 1e-14));  // rounding only
  }
}

// The two filter scales differ on a small but independent newest column: the column scale keeps
// it (it is orthogonal to the older one), the largest-diagonal scale drops it.
TEST(LinearFixedPoint, IqnIlsColumnScaleKeepsSmallIndependentColumns) {
  for (QrFilterScale scale : {QrFilterScale::Column, QrFilterScale::Largest}) {
    IqnIlsRelaxation rule(0.5, 0, 1e-3, scale);
    rule.beginStep();
    Eigen::Vector2d x(0, 0);
    x = rule.next(x, x + Eigen::Vector2d(1, 0));     // r0 = (1 0)
    x = rule.next(x, x + Eigen::Vector2d(2, 0));     // dr1 = (1 0)
    x = rule.next(x, x + Eigen::Vector2d(2, 1e-6));  // dr2 = (0 1e-6): orthogonal, 1e-6 of dr1
    EXPECT_EQ(rule.lastKeptColumns(), scale == QrFilterScale::Column ? 2 : 1);
  }
}

}  // namespace
}  // namespace mlpgr::coupling
