// Atomic writing of time directories, uniform/time, the .pvd series and purgeWrite, checked on
// the files left on disk.
#include <gtest/gtest.h>

#include "CaseTestUtil.hpp"
#include "core/Error.hpp"
#include "io/case/CaseStart.hpp"
#include "io/case/TimeDirectory.hpp"
#include "io/case/TimeDirectoryWriter.hpp"

namespace mlpgr::io {
namespace {

namespace fs = std::filesystem;
using mlpgr::testing::readText;
using mlpgr::testing::writeText;

class TimeWriting : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = mlpgr::testing::scratchDir() / "myCase";
    fs::create_directories(dir_ / "0");
  }
  /// Writes time `t` with one file "data.txt" holding `content`.
  void writeTime(TimeDirectoryWriter& writer, double t, const std::string& content, int purge = 0) {
    const TimeStamp stamp{t, timeName(t), static_cast<long long>(t * 100 + 0.5), 0.01, 0.009};
    writer.write(
        stamp,
        [&](const fs::path& tmp) {
          writeText(tmp / "data.txt", content);
          return std::vector<std::string>{"data.txt"};
        },
        [](Dictionary& state) { state.setValue("moduleCounter", "42"); }, purge);
  }
  std::vector<std::string> seriesTimes() {
    vtk::PvdSeries series(dir_ / "myCase.pvd");
    series.load();
    std::vector<std::string> out;
    for (const auto& item : series.items()) out.push_back(timeName(item.time) + ":" + item.file);
    return out;
  }
  std::vector<std::string> entries() {
    std::vector<std::string> names;
    for (const auto& item : fs::directory_iterator(dir_)) names.push_back(item.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

TEST_F(TimeWriting, WritesFilesUniformTimeAndSeries) {
  TimeDirectoryWriter writer(dir_, "0");
  writeTime(writer, 0.1, "a");
  EXPECT_EQ(readText(dir_ / "0.1" / "data.txt"), "a");
  EXPECT_EQ(entries(), (std::vector<std::string>{"0", "0.1", "myCase.pvd"}));  // no temporaries left
  EXPECT_EQ(seriesTimes(), (std::vector<std::string>{"0.1:0.1/data.txt"}));

  // uniform/time reads back to the same stamp (full precision) plus the module's entry.
  Diagnostics d;
  const auto record = readStartRecord(*latestTimeDirectory(dir_), d);
  EXPECT_FALSE(d.hasErrors()) << d.format();
  EXPECT_EQ(record.state.time, 0.1);
  EXPECT_EQ(record.state.index, 10);
  EXPECT_EQ(record.state.deltaT, 0.01);
  EXPECT_EQ(record.state.deltaT0, 0.009);
  ASSERT_TRUE(record.uniformTime);
  EXPECT_TRUE(record.uniformTime->found("moduleCounter"));
  EXPECT_EQ(record.uniformTime->findEntry("name")->tokens.front().text(), "0.1");
}

TEST_F(TimeWriting, AFailingWriterLeavesNoHalfDirectory) {
  TimeDirectoryWriter writer(dir_, "0");
  writeTime(writer, 0.1, "good");
  const std::string seriesBefore = readText(dir_ / "myCase.pvd");
  const TimeStamp stamp{0.2, "0.2", 20, 0.01, 0.01};
  EXPECT_THROW(writer.write(
                   stamp,
                   [&](const fs::path& tmp) -> std::vector<std::string> {
                     writeText(tmp / "data.txt", "half");
                     throw IoError("disk full (test)");
                   },
                   [](Dictionary&) {}),
               IoError);
  EXPECT_EQ(entries(), (std::vector<std::string>{"0", "0.1", "myCase.pvd"}));
  EXPECT_EQ(readText(dir_ / "0.1" / "data.txt"), "good");
  EXPECT_EQ(readText(dir_ / "myCase.pvd"), seriesBefore);
}

TEST_F(TimeWriting, ReplacesAnExistingTimeDirectory) {
  TimeDirectoryWriter writer(dir_, "0");
  writeTime(writer, 0.1, "first");
  writeText(dir_ / "0.1" / "stale.txt", "from an older run");
  writeTime(writer, 0.1, "second");
  EXPECT_EQ(readText(dir_ / "0.1" / "data.txt"), "second");
  EXPECT_FALSE(fs::exists(dir_ / "0.1" / "stale.txt"));  // the whole directory was replaced
  EXPECT_EQ(entries(), (std::vector<std::string>{"0", "0.1", "myCase.pvd"}));
  EXPECT_EQ(seriesTimes(), (std::vector<std::string>{"0.1:0.1/data.txt"}));
}

TEST_F(TimeWriting, PurgeWriteKeepsTheNewestAndNeverTheInitialTime) {
  TimeDirectoryWriter writer(dir_, "0");
  for (double t : {0.1, 0.2, 0.3, 0.4, 0.5}) writeTime(writer, t, "x", 2);
  EXPECT_EQ(entries(), (std::vector<std::string>{"0", "0.4", "0.5", "myCase.pvd"}));
  EXPECT_EQ(seriesTimes(), (std::vector<std::string>{"0.4:0.4/data.txt", "0.5:0.5/data.txt"}));
}

TEST_F(TimeWriting, RestartForgetsLaterSeriesEntriesAndListsEachTimeOnce) {
  {
    TimeDirectoryWriter writer(dir_, "0");
    for (double t : {0.1, 0.2, 0.3, 0.4}) writeTime(writer, t, "first run");
  }
  TimeDirectoryWriter restart(dir_, "0.2");
  EXPECT_EQ(restart.series().items().size(), 2u);  // 0.3 and 0.4 belong to the abandoned future
  writeTime(restart, 0.3, "second run");
  EXPECT_EQ(seriesTimes(),
            (std::vector<std::string>{"0.1:0.1/data.txt", "0.2:0.2/data.txt", "0.3:0.3/data.txt"}));
  EXPECT_EQ(readText(dir_ / "0.3" / "data.txt"), "second run");
}

TEST(SeriesFile, IsNamedAfterTheCaseFolder) {
  EXPECT_EQ(seriesFileOf("/some/where/damBreak").filename(), "damBreak.pvd");
  EXPECT_EQ(seriesFileOf("/some/where/damBreak/").filename(), "damBreak.pvd");
}

}  // namespace
}  // namespace mlpgr::io
