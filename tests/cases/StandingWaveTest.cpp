// caseTemplates/standingWave (L = 2 m, h = 1 m, a = 0.01 m) through the programs: the period of
// the surface elevation at the left wall over 5 periods is within 1.5 % of linear theory
// T = 2 pi / sqrt(g k tanh kh), k = pi / L (the bound; the amplitude a/h = 1 % makes the
// nonlinear correction far smaller). The amplitude decay per period is printed for the README.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/CaseRunner.hpp"

using namespace mlpgr;

namespace {

struct WaveRecord {
  std::vector<double> t, eta;
};

WaveRecord elevationAtLeftWall(const testsupport::CaseRunner& c) {
  WaveRecord w;
  for (const auto& td : c.times()) {
    const auto set = testsupport::CaseRunner::read(td);
    w.t.push_back(td.time);
    w.eta.push_back(testsupport::surfaceHeightAt(set, 0.05, 0.025) - 1.0);
  }
  return w;
}

}  // namespace

TEST(StandingWaveCase, PeriodMatchesLinearTheoryOverFivePeriods) {
  testsupport::CaseRunner c("standingWave", "standingWave");
  ASSERT_EQ(c.seedAndRun(), 0) << "see " << c.dir() / "log.mlpgrFsiFoam";
  const WaveRecord w = elevationAtLeftWall(c);
  std::vector<double> crossings;
  for (std::size_t i = 0; i + 1 < w.t.size(); ++i)
    if (w.eta[i] * w.eta[i + 1] < 0.0)
      crossings.push_back(w.t[i] - w.eta[i] * (w.t[i + 1] - w.t[i]) / (w.eta[i + 1] - w.eta[i]));
  ASSERT_GE(crossings.size(), 10u) << "fewer than 5 periods of zero crossings";
  const double period =
      2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double k = pi / 2.0;
  const double linear = 2.0 * pi / std::sqrt(9.81 * k * std::tanh(k * 1.0));
  // Amplitude decay: the extreme |eta| of the first and last half periods.
  auto extreme = [&](double t0, double t1) {
    double m = 0.0;
    for (std::size_t i = 0; i < w.t.size(); ++i)
      if (w.t[i] >= t0 && w.t[i] < t1) m = std::max(m, std::abs(w.eta[i]));
    return m;
  };
  const double first = extreme(crossings[0], crossings[1]);
  const double last = extreme(crossings[crossings.size() - 2], crossings.back());
  const double periods = (crossings.size() - 2) / 2.0;
  std::printf(
      "standingWave: period %.4f s, linear theory %.4f s (%.2f %%), amplitude %.4f -> %.4f m over %.1f "
      "periods (%.1f %% per period)\n",
      period, linear, 100 * (period - linear) / linear, first, last, periods,
      100 * (1.0 - std::pow(last / first, 1.0 / periods)));
  EXPECT_NEAR(period, linear, 0.015 * linear);
}
