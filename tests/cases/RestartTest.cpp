// Restart equivalence (issues 2 and 4): the dam break run 0 -> 0.1 s in one go and split at 0.05 s
// (stop, then startFrom latestTime) gives the same particles at 0.1 s; so does a solitary wave split
// while the piston moves (its stroke is restored from uniform/time), and a water column on an
// elastic plate split during the coupled iterations. Every step is
// deterministic (per-row assembly, a direct solve, no order-dependent floating-point reduction on
// the state), so the comparison is bitwise, with threads as without.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "../support/CaseRunner.hpp"

using namespace mlpgr;

namespace {

/// The solitary-wave template shortened to a 10 m tank at dx = 0.1 m (about 1,100 particles).
void shortenSolitaryWave(testsupport::CaseRunner& c) {
  ASSERT_EQ(c.replace("system/seedParticlesDict", "xRange  (0 40)", "xRange  (0 10)"), 1);
  ASSERT_EQ(c.replace("system/seedParticlesDict", "(40 0) (40 1.6)", "(10 0) (10 1.6)"), 1);
  c.set("system/seedParticlesDict", "dx", "0.1");
  c.set("system/controlDict", "deltaT", "0.02");
  c.set("system/controlDict", "writeInterval", "0.1");
}

/// Runs the template whole and split at splitTime (restart from latestTime) and compares the particles
/// at endTime: bitwise with tolerance 0, else positions [m], velocities [m/s] and pressures [Pa]
/// within tolerance times the largest magnitude of each field.
void expectSplitRunMatches(const std::string& templateName, double splitTime, double endTime,
                           const std::function<void(testsupport::CaseRunner&)>& edit,
                           double tolerance = 0.0) {
  testsupport::CaseRunner whole(templateName, "restartWhole_" + templateName);
  if (edit) edit(whole);
  whole.set("system/controlDict", "endTime", std::to_string(endTime));
  ASSERT_EQ(whole.seedAndRun(), 0);
  testsupport::CaseRunner split(templateName, "restartSplit_" + templateName);
  if (edit) edit(split);
  split.set("system/controlDict", "endTime", std::to_string(splitTime));
  ASSERT_EQ(split.seedAndRun(), 0);
  split.set("system/controlDict", "endTime", std::to_string(endTime));
  ASSERT_EQ(split.run("mlpgrFsiFoam"), 0);
  const auto a = testsupport::CaseRunner::read(whole.times().back());
  const auto b = testsupport::CaseRunner::read(split.times().back());
  ASSERT_NEAR(whole.times().back().time, endTime, 1e-12);
  ASSERT_NEAR(split.times().back().time, endTime, 1e-12);
  ASSERT_EQ(a.size(), b.size());
  double maxX = 0.0, maxU = 0.0, maxP = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    maxX = std::max(maxX, a.position[i].norm());
    maxU = std::max(maxU, a.velocity[i].norm());
    maxP = std::max(maxP, std::abs(a.pressure[i]));
  }
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differing += (a.position[i] - b.position[i]).norm() > tolerance * maxX ||
                 (a.velocity[i] - b.velocity[i]).norm() > tolerance * maxU ||
                 std::abs(a.pressure[i] - b.pressure[i]) > tolerance * maxP || a.kind[i] != b.kind[i];
  EXPECT_EQ(differing, 0u) << "particles differ after the restart (relative tolerance " << tolerance << ")";
}

/// The shortened solitary wave with a kept LU (GMRES to 1e-8 on it, renewed after `reuse` later
/// matrices or past 20 iterations), written every `writeInterval` s, split at 2.0 s: bitwise.
void expectSolitaryWaveWithKeptLuSplitMatches(const std::string& writeInterval, const std::string& reuse) {
  expectSplitRunMatches("solitaryWaveFlatBed", 2.0, 2.4, [&](testsupport::CaseRunner& c) {
    shortenSolitaryWave(c);
    c.set("system/controlDict", "writeInterval", writeInterval);
    c.set("system/mlpgrSolution", "reuseFactorisation", reuse);
    c.set("system/mlpgrSolution", "reuseIterations", "20");
    c.set("system/mlpgrSolution", "tolerance", "1e-8");
  });
}

}  // namespace

TEST(FluidRestart, SplitRunMatchesUninterruptedRunBitwise) {
  expectSplitRunMatches("damBreak", 0.05, 0.1, nullptr);
}

TEST(FluidRestart, RunContinuedFromAnEndTimeOffTheScheduleMatchesBitwise) {
  // The first part ends at 0.0575 s, between the 0.02 s write times: its end time is written, and
  // the continuation keeps the uninterrupted run's schedule (uniform/time writeOrigin): 0.06, 0.08,
  // 0.1, not 0.0775, 0.0975.
  const auto everyTwoHundredths = [](testsupport::CaseRunner& c) {
    c.set("system/controlDict", "writeInterval", "0.02");
  };
  expectSplitRunMatches("damBreak", 0.0575, 0.1, everyTwoHundredths);
  std::vector<double> times;  // of the split run's folder, which expectSplitRunMatches leaves
  for (const auto& t : io::listTimeDirectories(std::filesystem::path(MLPGR_BINARY_DIR) / "tests" / "cases" /
                                               "restartSplit_damBreak"))
    times.push_back(t.time);
  const std::vector<double> expected{0, 0.02, 0.04, 0.0575, 0.06, 0.08, 0.1};
  ASSERT_EQ(times.size(), expected.size());
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_NEAR(times[i], expected[i], 1e-12) << i;
}

TEST(FluidRestart, CoupledElasticPlateSplitRunMatchesBitwise) {
  // The beam state, the last load and the plate geometry are restored from uniform/time, so the
  // coupling iterations after the restart repeat those of the uninterrupted run.
  expectSplitRunMatches("hydrostaticElasticPlate", 0.05, 0.1, [](testsupport::CaseRunner& c) {
    c.set("system/controlDict", "writeInterval", "0.05");
  });
}

TEST(FluidRestart, CoupledCorotationalPlateSplitRunMatchesBitwise) {
  // The co-rotational beam keeps its own state (nodal u, v, a and the external load) in
  // uniform/time: the Newton iterations after the restart start from the same committed state.
  expectSplitRunMatches("hydrostaticElasticPlate", 0.05, 0.1, [](testsupport::CaseRunner& c) {
    c.set("system/controlDict", "writeInterval", "0.05");
    ASSERT_EQ(c.replace("constant/structureProperties", "alpha       -0.1;",
                        "alpha       -0.1;\n        theory      corotational;"),
              1);
  });
}

TEST(FluidRestart, SolitaryWaveSplitWhileThePistonMovesMatchesBitwise) {
  // At t = 2 s the piston is near its peak speed (the crest leaves the paddle at about 2.4 s).
  expectSplitRunMatches("solitaryWaveFlatBed", 2.0, 2.4, &shortenSolitaryWave);
}

TEST(FluidRestart, SolitaryWaveWithReusedFactorisationsMatchesBitwise) {
  // With reuseFactorisation the uninterrupted run drops its kept LU at every write
  // (SolverModule::afterWrite), so it factorises afresh at the step after 2.0 s as the restarted run
  // does, and every later step repeats: bitwise, as without reuse. The settings keep an LU for many
  // steps (GMRES to 1e-8 needs 2-6 iterations on it), so that the run holds one at 2.0 s: without
  // the drop at the write the two runs differ there.
  expectSolitaryWaveWithKeptLuSplitMatches("0.1", "10");
}

TEST(FluidRestart, SolitaryWaveWithRenewalsSkippedBeforeWritesMatchesBitwise) {
  // Writes every 10 steps and an LU renewed after 2 later matrices: in each interval the LU made at
  // the step after the write is renewed (in the background) at the 4th step, and the renewal due at
  // the 7th is skipped, the write being 4 steps away (KeptSetUp::renewalWouldNotPay). The restarted
  // run counts the steps to its writes from the same schedule, so it makes the same decisions.
  expectSolitaryWaveWithKeptLuSplitMatches("0.2", "2");
}

TEST(FluidRestart, SolitaryWaveWithAKrylovSolverMatchesBitwise) {
  // An iterative solver starts each step from the pressure extrapolated from the last two steps;
  // the uninterrupted run drops p^{n-1} at every write (FluidSolver::afterWrite), so at the step
  // after 2.0 s both runs start from p^n alone and the solves repeat bitwise. Without the drop the
  // uninterrupted run would start that step from 2 p^n - p^{n-1} and differ at the tolerance.
  expectSplitRunMatches("solitaryWaveFlatBed", 2.0, 2.4, [](testsupport::CaseRunner& c) {
    shortenSolitaryWave(c);
    c.set("system/mlpgrSolution", "pressureSolver", "BiCGSTAB");
    c.set("system/mlpgrSolution", "reuseFactorisation", "0");
    c.set("system/mlpgrSolution", "tolerance", "1e-8");
  });
}
