// The checkCase program of utilities/ (with the fluid module): a controlDict error is reported
// with its position and suggestion and the exit code is 1, whatever else the module reports.
#include <gtest/gtest.h>

#include "SolverTestUtil.hpp"

namespace mlpgr::testing {
namespace {

TEST(CheckCaseProgram, ReportsControlDictErrorsAndExitsOne) {
  BallisticCase c;
  c.control += "writeIntervall 0.2;\n";
  c.write();
  const std::string before = c.snapshot();
  const auto r = runProgram(CHECK_CASE, c.dir);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "system/controlDict:13: unknown key 'writeIntervall' in controlDict; did you "
                       "mean 'writeInterval'?"))
      << r.output;
  EXPECT_EQ(c.snapshot(), before);  // checkCase writes nothing
}

TEST(CheckCaseProgram, HelpExitsZero) {
  BallisticCase c;
  const auto r = runProgram(CHECK_CASE, c.dir, "-help");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Usage: checkCase")) << r.output;
}

}  // namespace
}  // namespace mlpgr::testing
