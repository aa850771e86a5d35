// Solitary wave from the piston wavemaker (issue 4), CI-sized: the solitaryWaveFlatBed template in a
// 20 m tank at dx = 0.1 m (h/10, 2,200 particles). Goring's paddle law should give a wave of height
// H = 0.3 m travelling at c = sqrt(g (h + H)) (the solitary-wave celerity; 3.571 m/s). The full-size
// figures (dx = 0.05 and 0.03 m, 40 m, gauges at 10, 20, 30 m) are in the template's README.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../support/CaseRunner.hpp"

using namespace mlpgr;

namespace {

struct Crest {
  double height = -1.0;  ///< max elevation above h [m]
  double time = 0.0;     ///< [s]
};

/// The crest of every gauge column of postProcessing/gauges/0/surfaceElevation.dat.
std::vector<Crest> crests(const std::filesystem::path& file, double depth) {
  std::ifstream in(file);
  std::vector<Crest> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double t = 0.0;
    s >> t;
    std::size_t g = 0;
    for (double z; s >> z; ++g) {
      if (out.size() <= g) out.resize(g + 1);
      if (z - depth > out[g].height) out[g] = {z - depth, t};
    }
  }
  return out;
}

}  // namespace

TEST(SolitaryWave, PistonMakesAWaveOfTheGivenHeightAndCelerity) {
  testsupport::CaseRunner c("solitaryWaveFlatBed", "solitaryWaveCoarse");
  ASSERT_EQ(c.replace("system/seedParticlesDict", "xRange  (0 40)", "xRange  (0 20)"), 1);
  ASSERT_EQ(c.replace("system/seedParticlesDict", "(40 0) (40 1.6)", "(20 0) (20 1.6)"), 1);
  ASSERT_EQ(c.replace("system/controlDict", "positions   (10 20 30)", "positions   (5 10)"), 1);
  c.set("system/seedParticlesDict", "dx", "0.1");
  c.set("system/controlDict", "deltaT", "0.02");
  c.set("system/controlDict", "endTime", "5.6");
  c.set("system/controlDict", "writeInterval", "1");
  ASSERT_EQ(c.seedAndRun(), 0) << "see " << (c.dir() / "log.mlpgrFsiFoam");
  const auto crest = crests(c.dir() / "postProcessing" / "gauges" / "0" / "surfaceElevation.dat", 1.0);
  ASSERT_EQ(crest.size(), 2u);
  const double celerity = 5.0 / (crest[1].time - crest[0].time);
  const double exact = std::sqrt(9.81 * 1.3);
  std::printf("solitary wave (dx = 0.1 m): crest %.4f m at 5 m, %.4f m at 10 m; celerity %.3f m/s (%.3f)\n",
              crest[0].height, crest[1].height, celerity, exact);
  // Bounds: at h/10 the crest loses a few per cent to numerical damping over 10 m (measured
  // 0.283 / 0.274 m); the issue asks 3 % at the paper's dx = 0.05 m, shown in the README.
  EXPECT_NEAR(crest[0].height, 0.3, 0.08 * 0.3);
  EXPECT_NEAR(crest[1].height, 0.3, 0.10 * 0.3);
  EXPECT_LT(crest[1].height, crest[0].height + 0.005) << "a solitary wave on a flat bed does not grow";
  // Crest arrival times are sampled every dt = 0.02 s: 2 dt over 1.4 s is 3 % of the celerity.
  EXPECT_NEAR(celerity, exact, 0.03 * exact);
}
