// caseTemplates/damBreak (column a = 0.5 m wide, 2a high, dx = a/20) through the programs: the surge
// front Z = x_front / a against Martin & Moyce (1952) at T = t sqrt(2 g / a) in [0.5, 2]
// (caseTemplates/damBreak/reference/surgeFront.csv, MIT, from TrixiParticles.jl). The front is the
// largest x of the fluid particles within 0.2 a of the floor. The bound is the issue's: an RMS
// relative error of at most 10 % (measured: 9.5 % with the template's densityWeight 0.2 and
// dt = 0.0025 s; 13.4 % with the paper's alpha = 0).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "../support/CaseRunner.hpp"

using namespace mlpgr;

namespace {

std::vector<std::pair<double, double>> readSurgeFront() {
  std::ifstream in(std::string(MLPGR_SOURCE_DIR) + "/caseTemplates/damBreak/reference/surgeFront.csv");
  std::vector<std::pair<double, double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || !std::isdigit(static_cast<unsigned char>(line[0]))) continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    double t, z;
    if (s >> t >> z) rows.emplace_back(t, z);
  }
  return rows;
}

}  // namespace

TEST(DamBreakCase, SurgeFrontFollowsMartinMoyce) {
  const auto reference = readSurgeFront();
  ASSERT_GE(reference.size(), 8u) << "reference/surgeFront.csv missing or empty";
  testsupport::CaseRunner c("damBreak", "damBreak");
  ASSERT_EQ(c.seedAndRun(), 0) << "see " << c.dir() / "log.mlpgrFsiFoam";
  const double a = 0.5, timeScale = std::sqrt(2.0 * 9.81 / a);
  std::vector<double> T, Z;
  for (const auto& td : c.times()) {
    const auto set = testsupport::CaseRunner::read(td);
    double front = 0.0;
    for (std::size_t i = 0; i < set.size(); ++i)
      if (particles::isFluid(set.kind[i]) && set.position[i].y() < 0.2 * a)
        front = std::max(front, set.position[i].x());
    T.push_back(td.time * timeScale);
    Z.push_back(front / a);
  }
  double sum2 = 0.0;
  int n = 0;
  for (const auto& [tr, zr] : reference) {
    if (tr < 0.5 || tr > 2.0) continue;
    const auto it = std::lower_bound(T.begin(), T.end(), tr);
    ASSERT_TRUE(it != T.begin() && it != T.end()) << "run does not cover T = " << tr;
    const std::size_t k = static_cast<std::size_t>(it - T.begin());
    const double z = Z[k - 1] + (tr - T[k - 1]) / (T[k] - T[k - 1]) * (Z[k] - Z[k - 1]);
    std::printf("  T %.3f  Z %.3f  Martin-Moyce %.3f  (%+.1f %%)\n", tr, z, zr, 100 * (z - zr) / zr);
    sum2 += std::pow((z - zr) / zr, 2);
    ++n;
  }
  const double rms = std::sqrt(sum2 / n);
  std::printf("damBreak: RMS relative error of the surge front %.1f %% over %d points (T in [0.5, 2])\n",
              100 * rms, n);
  EXPECT_LE(rms, 0.10);
}
