// The postProcessing/<name>/<startTime>/<file> writer: format, flushing and the restart rule.
#include <gtest/gtest.h>

#include <sstream>

#include "SolverTestUtil.hpp"
#include "core/Log.hpp"
#include "solvers/PostProcessingFile.hpp"

namespace mlpgr::solvers {
namespace {

namespace fs = std::filesystem;
using testing::readText;
using testing::writeText;

fs::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(MLPGR_BINARY_DIR) / "tests" / "scratch" /
                       (std::string(info->test_suite_name()) + "." + info->name()) / "postProcessing" /
                       "gauges";
  fs::remove_all(dir);
  return dir;
}

const std::vector<std::string> header{"gauges: z [m]", "Time[s]  gauge0[m]"};

PostProcessingFile fileStartingAt(const fs::path& dir, const std::string& name, double start,
                                  PostProcessingFile::Mode mode = PostProcessingFile::Mode::ContinueRun,
                                  std::vector<std::string> lines = header) {
  return PostProcessingFile(dir, "z.dat", name, start, std::move(lines), 6, mode);
}

/// A run from 0 writing rows 0, 0.25, ..., 1 with value 10 t.
void runFromZero(const fs::path& dir) {
  auto file = fileStartingAt(dir, "0", 0.0);
  for (int i = 0; i <= 4; ++i) file.append(0.25 * i, {2.5 * i});
  file.flush();
}

TEST(PostProcessingFile, HeaderAndRows) {
  const auto dir = scratch();
  runFromZero(dir);
  EXPECT_EQ(readText(dir / "0" / "z.dat"),
            "# gauges: z [m]\n# Time[s]  gauge0[m]\n0 0\n0.25 2.5\n0.5 5\n0.75 7.5\n1 10\n");
}

TEST(PostProcessingFile, RowsReachTheFileAtFlushAsWholeLines) {
  const auto dir = scratch();
  auto file = fileStartingAt(dir, "0", 0.0);
  file.append(0.0, {1.0});
  EXPECT_EQ(readText(dir / "0" / "z.dat"), "# gauges: z [m]\n# Time[s]  gauge0[m]\n");  // header only
  file.flush();
  EXPECT_EQ(readText(dir / "0" / "z.dat"), "# gauges: z [m]\n# Time[s]  gauge0[m]\n0 1\n");
}

TEST(PostProcessingFile, RestartContinuesTheEarlierFileWithoutDuplicates) {
  // Rows 0..1 written, the run restarted from 0.5: rows <= 0.5 are kept, then the new rows
  // follow, in the file of the first run (no 0.5/ directory), each time once and in order.
  const auto dir = scratch();
  runFromZero(dir);
  auto file = fileStartingAt(dir, "0.5", 0.5);
  EXPECT_FALSE(file.append(0.5, {-1.0}));  // the start row is already there: dropped
  EXPECT_TRUE(file.append(0.75, {7.0}));
  EXPECT_TRUE(file.append(1.0, {9.0}));
  EXPECT_TRUE(file.append(1.25, {11.0}));
  file.flush();
  EXPECT_TRUE(file.continued());
  EXPECT_EQ(file.path(), dir / "0" / "z.dat");
  EXPECT_FALSE(fs::exists(dir / "0.5"));
  EXPECT_EQ(readText(dir / "0" / "z.dat"),
            "# gauges: z [m]\n# Time[s]  gauge0[m]\n0 0\n0.25 2.5\n0.5 5\n0.75 7\n1 9\n1.25 11\n");
}

TEST(PostProcessingFile, RestartKeepsRowsWithinTheTimeToleranceAndDropsACutLine) {
  // A row written at 0.5 + 1e-12 (round-off of the time sum) counts as the start time; a last line
  // without its newline (the run was killed while writing) is dropped.
  const auto dir = scratch();
  writeText(dir / "0" / "z.dat",
            "# gauges: z [m]\n# Time[s]  gauge0[m]\n0 0\n0.500000000001 5\n0.75 7.5\n1 1");
  auto file = fileStartingAt(dir, "0.5", 0.5);
  file.append(0.75, {7.0});
  file.flush();
  EXPECT_EQ(readText(dir / "0" / "z.dat"),
            "# gauges: z [m]\n# Time[s]  gauge0[m]\n0 0\n0.500000000001 5\n0.75 7\n");
}

TEST(PostProcessingFile, SecondRestartContinuesTheSameFile) {
  // 0 -> 1, restart at 0.5 -> 1.25, restart at 1 -> 1.5: still one file under 0/.
  const auto dir = scratch();
  runFromZero(dir);
  {
    auto file = fileStartingAt(dir, "0.5", 0.5);
    for (double t : {0.75, 1.0, 1.25}) file.append(t, {t});
    file.flush();
  }
  auto file = fileStartingAt(dir, "1", 1.0);
  for (double t : {1.25, 1.5}) file.append(t, {-t});
  file.flush();
  EXPECT_EQ(
      readText(dir / "0" / "z.dat"),
      "# gauges: z [m]\n# Time[s]  gauge0[m]\n0 0\n0.25 2.5\n0.5 5\n0.75 0.75\n1 1\n1.25 -1.25\n1.5 -1.5\n");
  EXPECT_FALSE(fs::exists(dir / "1"));
}

TEST(PostProcessingFile, FreshRunFromTheStartOverwrites) {
  // A new run from 0 again: only the row at 0 survives, the rest is new.
  const auto dir = scratch();
  runFromZero(dir);
  auto file = fileStartingAt(dir, "0", 0.0);
  file.append(0.0, {3.0});
  file.append(0.1, {4.0});
  file.flush();
  EXPECT_EQ(readText(dir / "0" / "z.dat"), "# gauges: z [m]\n# Time[s]  gauge0[m]\n0 0\n0.1 4\n");
}

TEST(PostProcessingFile, ChangedHeaderStartsANewFileWithAWarning) {
  const auto dir = scratch();
  runFromZero(dir);
  std::ostringstream warnings;
  Log::setWarningStream(&warnings);
  auto file = fileStartingAt(dir, "0.5", 0.5, PostProcessingFile::Mode::ContinueRun,
                             {"gauges: z [m]", "Time[s]  gauge0[m]  gauge1[m]"});
  file.append(0.75, {1.0, 2.0});
  file.flush();
  Log::setWarningStream(nullptr);
  EXPECT_FALSE(file.continued());
  EXPECT_EQ(readText(dir / "0.5" / "z.dat"), "# gauges: z [m]\n# Time[s]  gauge0[m]  gauge1[m]\n0.75 1 2\n");
  EXPECT_EQ(readText(dir / "0" / "z.dat").size(), 70u);  // the old file is untouched
  EXPECT_NE(warnings.str().find("differs from this run's"), std::string::npos) << warnings.str();
}

TEST(PostProcessingFile, OverwriteModeIgnoresEarlierFiles) {
  const auto dir = scratch();
  runFromZero(dir);
  auto file = fileStartingAt(dir, "0.5", 0.5, PostProcessingFile::Mode::Overwrite);
  file.append(0.5, {1.0});
  file.flush();
  EXPECT_EQ(readText(dir / "0.5" / "z.dat"), "# gauges: z [m]\n# Time[s]  gauge0[m]\n0.5 1\n");
  EXPECT_EQ(readText(dir / "0" / "z.dat").size(), 70u);
}

TEST(PostProcessingFile, RowFormat) {
  EXPECT_EQ(PostProcessingFile::formatRow(1.0 / 3.0, {1.0 / 3.0, std::nan("")}, 4),
            "0.333333333333 0.3333 nan\n");
  EXPECT_DOUBLE_EQ(PostProcessingFile::timeTolerance(0.5), 1e-9);
  EXPECT_DOUBLE_EQ(PostProcessingFile::timeTolerance(100.0), 1e-7);
}

}  // namespace
}  // namespace mlpgr::solvers
