// Restart equivalence of the fluid solver (issue 2): the dam break run 0 -> 0.1 s in one go and
// split at 0.05 s (stop, then startFrom latestTime) gives the same particles at 0.1 s. Every step is
// deterministic (per-row assembly, a direct solve, no order-dependent floating-point reduction on
// the state), so the comparison is bitwise, with threads as without.
#include <gtest/gtest.h>

#include "../support/CaseRunner.hpp"

using namespace mlpgr;

TEST(FluidRestart, SplitRunMatchesUninterruptedRunBitwise) {
  testsupport::CaseRunner whole("damBreak", "restartWhole");
  whole.set("system/controlDict", "endTime", "0.1");
  ASSERT_EQ(whole.seedAndRun(), 0);
  testsupport::CaseRunner split("damBreak", "restartSplit");
  split.set("system/controlDict", "endTime", "0.05");
  ASSERT_EQ(split.seedAndRun(), 0);
  split.set("system/controlDict", "endTime", "0.1");
  ASSERT_EQ(split.run("mlpgrFsiFoam"), 0);
  const auto a = testsupport::CaseRunner::read(whole.times().back());
  const auto b = testsupport::CaseRunner::read(split.times().back());
  ASSERT_NEAR(whole.times().back().time, 0.1, 1e-12);
  ASSERT_NEAR(split.times().back().time, 0.1, 1e-12);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differing += a.position[i] != b.position[i] || a.velocity[i] != b.velocity[i] ||
                 a.pressure[i] != b.pressure[i] || a.kind[i] != b.kind[i];
  EXPECT_EQ(differing, 0u) << "particles differ after the restart";
}
