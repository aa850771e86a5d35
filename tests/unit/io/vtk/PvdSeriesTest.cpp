// Unit tests of the ParaView .pvd time series (PvdSeries in VtkPolyData.hpp).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "VtkTestSupport.hpp"
#include "core/Error.hpp"
#include "io/vtk/VtkPolyData.hpp"

namespace mlpgr::io::vtk {
namespace {

using test::scratchFolder;

std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void touch(const std::filesystem::path& file) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << "x";
}

TEST(PvdSeries, WritesTheParaViewCollectionFormat) {
  const auto folder = scratchFolder();
  PvdSeries series(folder / "particles.pvd");
  series.add(0.05, "0.05/particles.vtp");
  series.add(0.0, "0/particles.vtp");
  series.add(0.05, "0.05/structure.vtp");  // second file at the same time: part 1
  series.write();
  const std::string expected =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n"
      "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"0/particles.vtp\"/>\n"
      "    <DataSet timestep=\"0.05\" group=\"\" part=\"0\" file=\"0.05/particles.vtp\"/>\n"
      "    <DataSet timestep=\"0.05\" group=\"\" part=\"1\" file=\"0.05/structure.vtp\"/>\n"
      "  </Collection>\n"
      "</VTKFile>\n";
  EXPECT_EQ(fileText(folder / "particles.pvd"), expected);
}

TEST(PvdSeries, LoadReadsBackWhatWasWritten) {
  const auto folder = scratchFolder();
  PvdSeries series(folder / "series.pvd");
  const double awkwardTime = 0.1 + 0.2;  // 0.30000000000000004
  series.add(awkwardTime, "a&b/\"quoted\" <name>.vtp");
  series.add(12345.678901234, "late.vtp");
  series.add(1e-7, "early.vtp");
  series.write();

  PvdSeries loaded(folder / "series.pvd");
  loaded.load();
  ASSERT_EQ(loaded.items().size(), 3U);
  EXPECT_EQ(loaded.items()[0].file, "early.vtp");
  EXPECT_EQ(loaded.items()[1].file, "a&b/\"quoted\" <name>.vtp");  // XML escaping round trip
  EXPECT_EQ(loaded.items()[2].file, "late.vtp");
  // 15 significant digits are written: relative rounding at most 5e-15, so a reloaded time is
  // the same output time for add(), removeTime() and truncateAfter() (tolerance 1e-12).
  for (std::size_t i = 0; i < 3; ++i) {
    const double original = series.items()[i].time;
    EXPECT_NEAR(loaded.items()[i].time, original, 5e-15 * std::abs(original)) << i;
  }
  EXPECT_NE(fileText(folder / "series.pvd").find("timestep=\"0.3\""), std::string::npos);  // short form
}

TEST(PvdSeries, AddingTheSameEntryTwiceKeepsOne) {
  PvdSeries series(scratchFolder() / "series.pvd");
  series.add(0.5, "0.5/particles.vtp");
  series.add(0.5 + 1e-15, "0.5/particles.vtp");  // same time within rounding
  series.add(0.5, "0.5/structure.vtp");
  ASSERT_EQ(series.items().size(), 2U);
  EXPECT_EQ(series.items()[0].file, "0.5/particles.vtp");
  EXPECT_EQ(series.items()[1].file, "0.5/structure.vtp");
}

TEST(PvdSeries, LoadOfMissingFileGivesAnEmptySeries) {
  PvdSeries series(scratchFolder() / "none.pvd");
  series.add(1.0, "x.vtp");
  series.load();
  EXPECT_TRUE(series.items().empty());
}

TEST(PvdSeries, LoadOfCorruptFileIsAnIoError) {
  const auto folder = scratchFolder();
  std::ofstream(folder / "bad.pvd") << "<VTKFile type=\"Collection\"><Collection>\n"
                                    << "<DataSet timestep=\"zero\" file=\"a.vtp\"/>\n";
  PvdSeries series(folder / "bad.pvd");
  EXPECT_THROW(series.load(), IoError);
  std::ofstream(folder / "notPvd.pvd") << "hello\n";
  PvdSeries other(folder / "notPvd.pvd");
  try {
    other.load();
    FAIL() << "expected IoError";
  } catch (const IoError& error) {
    EXPECT_NE(std::string(error.what()).find("notPvd.pvd"), std::string::npos) << error.what();
  }
}

TEST(PvdSeries, TruncateAfterDropsLaterTimesAndMissingFiles) {
  const auto folder = scratchFolder();
  PvdSeries series(folder / "series.pvd");
  for (const char* name : {"0/p.vtp", "0.05/p.vtp", "0.05/s.vtp", "0.1/p.vtp", "0.15/p.vtp"}) {
    touch(folder / name);
  }
  series.add(0.0, "0/p.vtp");
  series.add(0.05, "0.05/p.vtp");
  series.add(0.05, "0.05/s.vtp");
  series.add(0.05, "0.05/deleted.vtp");  // its file does not exist
  series.add(0.1, "0.1/p.vtp");
  series.add(0.15, "0.15/p.vtp");
  // A restart at 0.1 written as 0.1 - 1e-14 (accumulated dt): the 0.1 entry is the same time
  // within the 1e-12 relative tolerance and must stay; 0.15 must go.
  series.truncateAfter(0.1 - 1e-14);
  ASSERT_EQ(series.items().size(), 4U);
  EXPECT_EQ(series.items()[0].file, "0/p.vtp");
  EXPECT_EQ(series.items()[1].file, "0.05/p.vtp");
  EXPECT_EQ(series.items()[2].file, "0.05/s.vtp");
  EXPECT_EQ(series.items()[3].file, "0.1/p.vtp");
  series.truncateAfter(0.1 - 1e-9);  // clearly earlier: 0.1 goes too
  EXPECT_EQ(series.items().size(), 3U);
}

TEST(PvdSeries, RemoveTimeDropsEveryPartAtThatTime) {
  PvdSeries series(scratchFolder() / "series.pvd");
  series.add(0.0, "0/p.vtp");
  series.add(0.05, "0.05/p.vtp");
  series.add(0.05, "0.05/s.vtp");
  series.removeTime(0.05);
  ASSERT_EQ(series.items().size(), 1U);
  EXPECT_EQ(series.items()[0].file, "0/p.vtp");
}

TEST(PvdSeries, WriteReplacesAtomically) {
  const auto folder = scratchFolder();
  PvdSeries series(folder / "series.pvd");
  series.add(0.0, "0/p.vtp");
  series.write();
  series.add(0.1, "0.1/p.vtp");
  series.write();
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 1);  // no temporary left behind
  PvdSeries loaded(folder / "series.pvd");
  loaded.load();
  EXPECT_EQ(loaded.items().size(), 2U);
}

}  // namespace
}  // namespace mlpgr::io::vtk
