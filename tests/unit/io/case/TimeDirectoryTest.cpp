// Time directory names and listing: compared with the names OpenFOAM writes (C++ stream general
// format with timePrecision significant digits) and with hand-made folders.
#include <gtest/gtest.h>

#include "CaseTestUtil.hpp"
#include "io/case/TimeDirectory.hpp"

namespace mlpgr::io {
namespace {

namespace fs = std::filesystem;
using mlpgr::testing::scratchDir;
using mlpgr::testing::writeText;

TEST(TimeName, GeneralFormatWithTimePrecisionDigits) {
  EXPECT_EQ(timeName(0.0), "0");
  EXPECT_EQ(timeName(-0.0), "0");
  EXPECT_EQ(timeName(0.05), "0.05");
  EXPECT_EQ(timeName(1.25), "1.25");
  EXPECT_EQ(timeName(1e-05), "1e-05");
  EXPECT_EQ(timeName(10.0), "10");
  EXPECT_EQ(timeName(0.1 + 0.2), "0.3");  // 0.30000000000000004 rounds to 6 digits
  EXPECT_EQ(timeName(1234567.0), "1.23457e+06");
  EXPECT_EQ(timeName(1.0000001, 6), "1");
  EXPECT_EQ(timeName(1.0000001, 8), "1.0000001");
}

TEST(TimeName, ParsesOnlyNumericNames) {
  EXPECT_EQ(parseTimeName("0.5"), 0.5);
  EXPECT_EQ(parseTimeName("1e-05"), 1e-05);
  EXPECT_EQ(parseTimeName("0"), 0.0);
  EXPECT_FALSE(parseTimeName("constant"));
  EXPECT_FALSE(parseTimeName("0.orig"));
  EXPECT_FALSE(parseTimeName(".0.5.tmp"));
  EXPECT_FALSE(parseTimeName("0.5.tmp"));
  EXPECT_FALSE(parseTimeName(".5"));
  EXPECT_FALSE(parseTimeName("inf"));
  EXPECT_FALSE(parseTimeName("nan"));
  EXPECT_FALSE(parseTimeName("1e999"));  // not finite
  EXPECT_FALSE(parseTimeName(""));
}

TEST(TimeDirectories, ListsNumericDirectoriesSortedByValue) {
  const fs::path dir = scratchDir();
  for (const char* name : {"0", "0.5", "1", "10", "2", "constant", "system", ".1.5.tmp", "2.tmp", "0.orig"})
    fs::create_directories(dir / name);
  writeText(dir / "3", "a file, not a time directory");
  const auto times = listTimeDirectories(dir);
  std::vector<std::string> names;
  for (const auto& t : times) names.push_back(t.name);
  // Numeric order (10 after 2), not the lexicographic one.
  EXPECT_EQ(names, (std::vector<std::string>{"0", "0.5", "1", "2", "10"}));
  ASSERT_TRUE(latestTimeDirectory(dir));
  EXPECT_EQ(latestTimeDirectory(dir)->name, "10");
  EXPECT_EQ(nearestTimeDirectory(dir, 0.6)->name, "0.5");
}

TEST(TimeDirectories, StaleTemporariesAreRemovedAndSetAsideOnesRestored) {
  const fs::path dir = scratchDir();
  writeText(dir / ".0.7.tmp" / "particles.vtp", "half written");
  writeText(dir / ".0.5.old.tmp" / "particles.vtp", "old complete 0.5");  // its replacement never arrived
  writeText(dir / ".0.3.old.tmp" / "particles.vtp", "old 0.3");           // replacement 0.3 is in place
  writeText(dir / "0.3" / "particles.vtp", "new 0.3");
  EXPECT_EQ(cleanStaleTemporaries(dir), 3);
  EXPECT_FALSE(fs::exists(dir / ".0.7.tmp"));
  EXPECT_FALSE(fs::exists(dir / ".0.5.old.tmp"));
  EXPECT_FALSE(fs::exists(dir / ".0.3.old.tmp"));
  EXPECT_EQ(mlpgr::testing::readText(dir / "0.5" / "particles.vtp"), "old complete 0.5");
  EXPECT_EQ(mlpgr::testing::readText(dir / "0.3" / "particles.vtp"), "new 0.3");
}

}  // namespace
}  // namespace mlpgr::io
