// Natural frequencies of BeamModel against the Euler-Bernoulli characteristic equations:
// omega_n = (beta_n L)^2 sqrt(EI / (m L^4)) with cos(x) cosh(x) = -1 (clamped-free) and
// tan(x) = tanh(x) (clamped-pinned). The reference roots are found here by bisection and checked
// against the tabulated values. Hermite cubics with consistent mass converge like h^4.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "beam/BeamModel.hpp"
#include "core/Types.hpp"

namespace mlpgr::beam {
namespace {

double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Roots of cos x + 1/cosh x = 0 (cos x cosh x = -1) near (n - 1/2) pi.
double clampedFreeRoot(int n) {
  return bisect([](double x) { return std::cos(x) + 1.0 / std::cosh(x); }, (n - 0.5) * pi - 0.4,
                (n - 0.5) * pi + 0.4);
}

/// Roots of sin x - cos x tanh x = 0 (tan x = tanh x) near (n + 1/4) pi.
double clampedPinnedRoot(int n) {
  return bisect([](double x) { return std::sin(x) - std::cos(x) * std::tanh(x); }, (n + 0.25) * pi - 0.3,
                (n + 0.25) * pi + 0.3);
}

constexpr double L = 2.0, EI = 5.0, m = 3.0;

double exactHz(double betaL) { return betaL * betaL * std::sqrt(EI / (m * std::pow(L, 4))) / (2.0 * pi); }

BeamModel clampedFree(int elements) {
  return BeamModel("cantilever", L, EI, m, elements, {{SupportType::Clamped, 0.0}});
}

BeamModel clampedPinned(int elements) {
  return BeamModel("proppedCantilever", L, EI, m, elements,
                   {{SupportType::Clamped, 0.0}, {SupportType::Pinned, L}});
}

TEST(BeamModal, ReferenceRootsMatchTheTables) {
  // Tabulated to 4 decimals: agreement within 6e-5 checks the bisection brackets.
  const double tolerance = 6e-5;
  EXPECT_NEAR(clampedFreeRoot(1), 1.8751, tolerance);
  EXPECT_NEAR(clampedFreeRoot(2), 4.6941, tolerance);
  EXPECT_NEAR(clampedFreeRoot(3), 7.8548, tolerance);
  EXPECT_NEAR(clampedPinnedRoot(1), 3.9266, tolerance);
  EXPECT_NEAR(clampedPinnedRoot(2), 7.0686, tolerance);
}

TEST(BeamModal, ClampedFreeFrequencies) {
  // 64 elements: the h^4 error of the third mode is 1.6e-7 relative (observed; 1e-3 with 4 elements,
  // divided by 16^3), the first two are smaller; the bound 1e-6 is about 6 times that.
  const auto f = clampedFree(64).naturalFrequencies(3);
  ASSERT_EQ(f.size(), 3u);
  for (int n = 1; n <= 3; ++n)
    EXPECT_NEAR(f[n - 1], exactHz(clampedFreeRoot(n)), 1e-6 * f[n - 1]) << "mode " << n;
}

TEST(BeamModal, FirstModeStaysAccurateOnAFineMesh) {
  // 128 elements (255 dofs): the h^4 error of mode 1 is 3e-11; what is left is the eigen solver's
  // round-off, which grows with the mesh (observed 1.5e-9). Posing it as K phi = omega^2 M phi, whose
  // error scales with the largest eigenvalue, gives 6e-8 here: the bound 1e-8 tells the two apart.
  const auto f = clampedFree(128).naturalFrequencies(1);
  EXPECT_NEAR(f[0], exactHz(clampedFreeRoot(1)), 1e-8 * f[0]);
}

TEST(BeamModal, ClampedPinnedFrequencies) {
  const auto f = clampedPinned(64).naturalFrequencies(2);
  ASSERT_EQ(f.size(), 2u);
  for (int n = 1; n <= 2; ++n) {
    EXPECT_NEAR(f[n - 1], exactHz(clampedPinnedRoot(n)), 1e-6 * f[n - 1]) << "mode " << n;
  }
}

double observedOrder(const std::function<BeamModel(int)>& make, int mode, double exact) {
  const double coarse = std::fabs(make(4).naturalFrequencies(mode)[mode - 1] - exact);
  const double fine = std::fabs(make(8).naturalFrequencies(mode)[mode - 1] - exact);
  return std::log2(coarse / fine);
}

TEST(BeamModal, FrequencyErrorConvergesWithFourthOrder) {
  // Errors with 4 and 8 elements lie far above round-off (1e-4 .. 1e-2 relative), so the observed
  // order is clean; theory gives 4, 3.5 leaves room for the pre-asymptotic range.
  const double third = observedOrder(clampedFree, 3, exactHz(clampedFreeRoot(3)));
  const double second = observedOrder(clampedFree, 2, exactHz(clampedFreeRoot(2)));
  const double pinned = observedOrder(clampedPinned, 2, exactHz(clampedPinnedRoot(2)));
  EXPECT_GE(third, 3.5);
  EXPECT_GE(second, 3.5);
  EXPECT_GE(pinned, 3.5);
  RecordProperty("orderClampedFreeMode3", std::to_string(third));
}

TEST(BeamModal, ModeShapesAreMassNormalised) {
  // phi^T M phi = I and phi^T K phi = diag(omega^2) to round-off (1e-9 of the largest entry).
  const BeamModel beam = clampedFree(12);
  const Modes modes = beam.modes(4);
  const Eigen::MatrixXd mass = modes.shapes.transpose() * (beam.mass() * modes.shapes);
  const Eigen::MatrixXd stiffness = modes.shapes.transpose() * (beam.stiffness() * modes.shapes);
  EXPECT_LT((mass - Eigen::MatrixXd::Identity(4, 4)).lpNorm<Eigen::Infinity>(), 1e-9);
  for (int i = 0; i < 4; ++i) {
    const double omega = 2.0 * pi * modes.frequencies[i];
    EXPECT_NEAR(stiffness(i, i), omega * omega, 1e-9 * omega * omega);
  }
}

}  // namespace
}  // namespace mlpgr::beam
