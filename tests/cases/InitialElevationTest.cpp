// caseTemplates/initialElevationRigidPlate (paper Sec. 5.3): the surface at x = 0.7 m against the
// exact linear solution of a closed tank, computed here from the cosine series of the initial hump
//   eta(x, t) = sum_n a_n cos(k_n x) cos(w_n t),  k_n = n pi / L,  w_n^2 = g k_n tanh(k_n h),
// a_n the cosine coefficients of eta(x, 0) (the n = 0 term is the raised mean level). The RMS
// difference over 0-4 s is compared with the amplitude a: at most 10 % of a at dx = 0.05 m (the
// issue's bound; measured 9.8 % at the template's dt = 0.01 s, 10.3 % at the paper's 0.0064 s).
#include <gtest/gtest.h>

#include <cmath>

#include "../support/CaseRunner.hpp"

using namespace mlpgr;

namespace {

constexpr double L = 10.0, h = 1.0, a = 0.05, x0 = 0.7, d1 = 0.5, g = 9.81, gauge = 0.7;

double hump(double x) { return std::abs(x - x0) <= d1 ? a / 2 * (1 + std::cos(pi * (x - x0) / d1)) : 0.0; }

/// Exact linear elevation at the gauge: cosine coefficients by the trapezoidal rule on 20,000 panels.
class LinearSolution {
 public:
  LinearSolution() {
    const int panels = 20000;
    for (int n = 0; n < modes; ++n) {
      const double k = n * pi / L;
      double sum = 0.0;
      for (int i = 0; i <= panels; ++i) {
        const double x = L * i / panels;
        sum += (i == 0 || i == panels ? 0.5 : 1.0) * hump(x) * std::cos(k * x);
      }
      coefficient_[n] = (n == 0 ? 1.0 : 2.0) * sum / panels;
    }
  }
  double at(double t) const {
    double eta = coefficient_[0];
    for (int n = 1; n < modes; ++n) {
      const double k = n * pi / L;
      eta += coefficient_[n] * std::cos(k * gauge) * std::cos(std::sqrt(g * k * std::tanh(k * h)) * t);
    }
    return eta;
  }

 private:
  static constexpr int modes = 400;  // the hump spans 1 m: modes past k = 125 / m carry < 1e-6 a
  double coefficient_[modes];
};

double rmsDifference(const testsupport::CaseRunner& c, double spacing) {
  const LinearSolution exact;
  double sum2 = 0.0;
  int n = 0;
  for (const auto& td : c.times()) {
    if (td.time > 4.0 + 1e-9) break;
    const auto set = testsupport::CaseRunner::read(td);
    const double eta = testsupport::surfaceHeightAt(set, gauge, 0.75 * spacing) - h;
    sum2 += std::pow(eta - exact.at(td.time), 2);
    ++n;
  }
  return std::sqrt(sum2 / n);
}

}  // namespace

TEST(InitialElevationRigidPlateCase, GaugeAtPointSevenFollowsLinearTheory) {
  testsupport::CaseRunner c("initialElevationRigidPlate", "initialElevationRigidPlate");
  ASSERT_EQ(c.seedAndRun(), 0) << "see " << c.dir() / "log.mlpgrFsiFoam";
  const double rms = rmsDifference(c, 0.05);
  std::printf(
      "initialElevationRigidPlate dx = 0.05 m: RMS difference at x = 0.7 m over 0-4 s %.5f m = %.1f %% of "
      "a\n",
      rms, 100 * rms / a);
  EXPECT_LE(rms, 0.10 * a);
}

// Validation label (long: several minutes): halving the spacing (dx/dt kept at 5 m/s) reduces the
// RMS difference, as the issue asks.
TEST(InitialElevationRigidPlateCase, FineSpacingIsCloserToLinearTheory) {
  testsupport::CaseRunner coarse("initialElevationRigidPlate", "initialElevationRigidPlateCoarse");
  ASSERT_EQ(coarse.seedAndRun(), 0);
  testsupport::CaseRunner fine("initialElevationRigidPlate", "initialElevationRigidPlateFine");
  fine.set("system/seedParticlesDict", "dx", "0.025");
  fine.set("system/controlDict", "deltaT", "0.005");
  ASSERT_EQ(fine.seedAndRun(), 0) << "see " << fine.dir() / "log.mlpgrFsiFoam";
  const double rmsCoarse = rmsDifference(coarse, 0.05), rmsFine = rmsDifference(fine, 0.025);
  std::printf(
      "initialElevationRigidPlate: RMS difference %.1f %% of a at dx = 0.05 m, %.1f %% at dx = 0.025 m\n",
      100 * rmsCoarse / a, 100 * rmsFine / a);
  EXPECT_LT(rmsFine, rmsCoarse);
}
