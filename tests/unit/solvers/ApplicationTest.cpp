// The whole application path (options, case reading, time loop, writing, restart, signals),
// through the ballisticFoam and ballisticCheckCase test programs. References: the exact ballistic
// solution, the files expected on disk, and the exact messages.
#include <gtest/gtest.h>

#include <cmath>

#include "SolverTestUtil.hpp"
#include "io/case/CaseStart.hpp"
#include "io/case/TimeDirectory.hpp"
#include "io/vtk/VtkPolyData.hpp"

namespace mlpgr::testing {
namespace {

RunResult runSolver(const BallisticCase& c, const std::string& args = "") {
  return runProgram(BALLISTIC_FOAM, c.dir, args);
}

double uniformTimeValue(const fs::path& timeDir) {
  io::Diagnostics d;
  const auto record = io::readStartRecord(io::TimeDirectory{0.0, timeDir.filename().string(), timeDir}, d);
  EXPECT_FALSE(d.hasErrors()) << d.format();
  return record.state.time;
}

std::vector<std::string> seriesEntries(const BallisticCase& c) {
  io::vtk::PvdSeries series(c.series());
  series.load();
  std::vector<std::string> out;
  for (const auto& item : series.items()) out.push_back(io::timeName(item.time) + ":" + item.file);
  return out;
}

std::vector<std::string> expectedSeries(std::initializer_list<const char*> names) {
  std::vector<std::string> out;
  for (const char* n : names) out.push_back(std::string(n) + ":" + n + "/particles.vtp");
  return out;
}

/// Positions match x0 + u0 t + g t^2/2. Tolerance: ~200 steps of rounding of O(10) values
/// (about 1e-13) well inside 1e-11 absolute.
void expectExact(const fs::path& timeDir) {
  const double t = uniformTimeValue(timeDir);
  const auto data = io::vtk::readVtp(timeDir / "particles.vtp");
  ASSERT_EQ(data.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(data.points[i].x(), exactPosition(i, t).x(), 1e-11) << "particle " << i << " at t=" << t;
    EXPECT_NEAR(data.points[i].y(), exactPosition(i, t).y(), 1e-11) << "particle " << i << " at t=" << t;
  }
}

TEST(Application, HelpAndUnknownOptions) {
  BallisticCase c;
  c.write();
  const auto help = runSolver(c, "-help");
  EXPECT_EQ(help.exitCode, 0) << help.output;
  EXPECT_TRUE(contains(help.output, "Usage: ballisticFoam")) << help.output;
  EXPECT_TRUE(contains(help.output, "-case DIR")) << help.output;
  const auto bad = runSolver(c, "-bogus");
  EXPECT_EQ(bad.exitCode, 1) << bad.output;
  EXPECT_TRUE(contains(bad.output, "bogus")) << bad.output;
  EXPECT_EQ(runSolver(c, "stray").exitCode, 1);
  EXPECT_EQ(c.entries(), (std::vector<std::string>{"0", "constant", "system"}));  // nothing run
}

TEST(Application, RunsToEndTimeWithTheExactAnswerAndLog) {
  BallisticCase c;
  c.write();
  const auto r = runSolver(c);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(io::listTimeDirectories(c.dir).size(), 11u);  // 0, 0.1 ... 1
  expectExact(c.dir / "0.5");
  expectExact(c.dir / "1");
  EXPECT_TRUE(contains(r.output, "Time = 0.05\n")) << r.output;
  EXPECT_TRUE(contains(r.output, "deltaT = 0.01  Courant Number max = ")) << r.output;
  EXPECT_TRUE(contains(r.output, "Ballistic: 3 particles")) << r.output;
  EXPECT_TRUE(contains(r.output, "us/particle-step")) << r.output;
  EXPECT_TRUE(contains(r.output, "ETA ")) << r.output;
  EXPECT_TRUE(contains(r.output, "\nEnd\n")) << r.output;
  EXPECT_TRUE(contains(r.output, "startFrom")) << r.output;  // effective settings printed
  EXPECT_TRUE(contains(r.output, "(default)")) << r.output;
  EXPECT_TRUE(contains(r.output, "nThreads")) << r.output;
  EXPECT_EQ(seriesEntries(c),
            expectedSeries({"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"}));
}

TEST(Application, RestartGivesBitwiseTheSameStateAndOneSeriesEntryPerTime) {
  BallisticCase once("once");
  once.write();
  ASSERT_EQ(runSolver(once).exitCode, 0);

  BallisticCase split("split");
  split.control += "endTime 0.5;\n";
  split.write();
  ASSERT_EQ(runSolver(split).exitCode, 0);
  EXPECT_EQ(io::latestTimeDirectory(split.dir)->name, "0.5");
  split.control += "endTime 1;\n";  // later entries replace earlier ones
  split.write();
  const auto r = runSolver(split);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Starting from time directory 0.5")) << r.output;

  const auto a = io::vtk::readVtp(once.dir / "1" / "particles.vtp");
  const auto b = io::vtk::readVtp(split.dir / "1" / "particles.vtp");
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    // Bitwise: the restart reads the full-precision time and state back, so every step repeats.
    EXPECT_EQ(a.points[i].x(), b.points[i].x());
    EXPECT_EQ(a.points[i].y(), b.points[i].y());
    EXPECT_EQ(a.vectors.at("velocity")[i].y(), b.vectors.at("velocity")[i].y());
  }
  EXPECT_EQ(uniformTimeValue(once.dir / "1"), uniformTimeValue(split.dir / "1"));
  io::Diagnostics d;
  const auto record = io::readStartRecord(*io::latestTimeDirectory(split.dir), d);
  EXPECT_EQ(record.state.index, 100);
  ASSERT_TRUE(record.uniformTime && record.uniformTime->found("ballisticTotalSteps"));
  EXPECT_EQ(record.uniformTime->findEntry("ballisticTotalSteps")->tokens.front().asNumber(), 100.0);
  EXPECT_EQ(seriesEntries(split),
            expectedSeries({"0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"}));
}

TEST(Application, BadInputExitsOneWithEveryErrorAndWritesNothing) {
  BallisticCase c;
  c.control += "endTime 0.3;\n";
  c.write();
  ASSERT_EQ(runSolver(c).exitCode, 0);
  const std::string before = c.snapshot();
  const std::string seriesBefore = readText(c.series());

  c.control =
      "application ballisticFoam;\nendTime 1;\ndeltaT 0.01;\nwriteIntervall 0.1;\nstopAt sometimes;\n";
  c.properties += "spacng 0.2;\n";
  c.write();
  const auto r = runSolver(c);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  // controlDict has 6 FoamFile header lines; the entries start on line 7.
  EXPECT_TRUE(contains(r.output,
                       "system/controlDict:10: unknown key 'writeIntervall' in controlDict; did you "
                       "mean 'writeInterval'?"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "missing required key 'writeInterval'")) << r.output;
  EXPECT_TRUE(contains(r.output, "system/controlDict:11:")) << r.output;  // stopAt sometimes
  EXPECT_TRUE(contains(r.output, "sometimes")) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown key 'spacng' in ballisticProperties; did you mean 'spacing'?"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "Nothing was run or written.")) << r.output;
  EXPECT_FALSE(contains(r.output, "Time = ")) << r.output;
  // The case is as before apart from the edited dictionaries (same sizes: compare the rest).
  auto withoutDicts = [](std::string s) {
    std::string out, line;
    std::istringstream in(s);
    while (std::getline(in, line))
      if (line.rfind("system/", 0) != 0 && line.rfind("constant/", 0) != 0) out += line + "\n";
    return out;
  };
  EXPECT_EQ(withoutDicts(c.snapshot()), withoutDicts(before));
  EXPECT_EQ(readText(c.series()), seriesBefore);
}

TEST(Application, UnknownFunctionObjectTypeIsAnErrorWithTheValidTypes) {
  BallisticCase c;
  c.control += "functions\n{\n    stats\n    {\n        type runStatistic;\n    }\n}\n";
  c.write();
  const auto r = runSolver(c);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output,
                       "unknown function object type 'runStatistic'; valid types: forces, probes, "
                       "runStatistics, waveGauges; did you mean 'runStatistics'?"))
      << r.output;
  EXPECT_EQ(c.entries(), (std::vector<std::string>{"0", "constant", "system"}));
}

TEST(Application, StopAtEditedDuringTheRun) {
  // The module appends to controlDict in step 13; the loop re-reads it before step 14.
  struct Expect {
    const char* stopAt;
    std::vector<std::string> dirs;
    const char* lastTime;
  };
  for (const auto& e :
       {Expect{"writeNow", {"0", "0.1", "0.14"}, "0.14"}, Expect{"noWriteNow", {"0", "0.1"}, "0.14"},
        Expect{"nextWrite", {"0", "0.1", "0.2"}, "0.2"}}) {
    BallisticCase c(e.stopAt);
    c.properties += std::string("editControlDictAtStep 13;\neditControlDict \"stopAt ") + e.stopAt + ";\";\n";
    c.write();
    const auto r = runSolver(c);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    std::vector<std::string> dirs;
    for (const auto& t : io::listTimeDirectories(c.dir)) dirs.push_back(t.name);
    EXPECT_EQ(dirs, e.dirs) << e.stopAt;
    EXPECT_TRUE(contains(r.output, std::string("controlDict modified: stopAt endTime -> ") + e.stopAt))
        << r.output;
    const auto last = r.output.rfind("\nTime = ") + 1;
    EXPECT_EQ(r.output.substr(last, r.output.find('\n', last) - last), std::string("Time = ") + e.lastTime)
        << e.stopAt;
  }
}

TEST(Application, PurgeWriteKeepsTheNewestTimesAndZero) {
  BallisticCase c;
  c.control += "purgeWrite 3;\n";
  c.write();
  ASSERT_EQ(runSolver(c).exitCode, 0);
  std::vector<std::string> dirs;
  for (const auto& t : io::listTimeDirectories(c.dir)) dirs.push_back(t.name);
  EXPECT_EQ(dirs, (std::vector<std::string>{"0", "0.8", "0.9", "1"}));
  EXPECT_EQ(seriesEntries(c), expectedSeries({"0.8", "0.9", "1"}));
}

TEST(Application, AFailedWriteLeavesNoHalfDirectoryAndThePreviousOneReadable) {
  BallisticCase c;
  c.properties += "failWriteAtTime 0.3;\n";
  c.write();
  const auto r = runSolver(c);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "write failed half-way")) << r.output;
  EXPECT_TRUE(contains(r.output, "The last good time directory on disk is " + (c.dir / "0.2").string()))
      << r.output;
  EXPECT_EQ(c.entries(),
            (std::vector<std::string>{"0", "0.1", "0.2", "ballistic.pvd", "constant", "system"}));
  expectExact(c.dir / "0.2");
  EXPECT_EQ(seriesEntries(c), expectedSeries({"0.1", "0.2"}));
}

TEST(Application, NumericalErrorNamesTheLastGoodTimeAndWritesNothing) {
  BallisticCase c;
  c.properties += "numericalErrorAtStep 15;\n";
  c.write();
  const auto r = runSolver(c);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "numerical failure at time 0.15")) << r.output;
  EXPECT_TRUE(contains(r.output, "failure requested at step 15")) << r.output;
  EXPECT_TRUE(contains(r.output, "The last good time directory on disk is " + (c.dir / "0.1").string()))
      << r.output;
  EXPECT_EQ(c.entries(), (std::vector<std::string>{"0", "0.1", "ballistic.pvd", "constant", "system"}));
}

TEST(Application, SigtermWritesTheCurrentTimeAndExitsZero) {
  BallisticCase c;
  c.properties += "raiseSignalAtStep 23;\n";
  c.write();
  const auto r = runSolver(c);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Caught signal 15: wrote time 0.23, stopping")) << r.output;
  std::vector<std::string> dirs;
  for (const auto& t : io::listTimeDirectories(c.dir)) dirs.push_back(t.name);
  EXPECT_EQ(dirs, (std::vector<std::string>{"0", "0.1", "0.2", "0.23"}));
  expectExact(c.dir / "0.23");
}

TEST(Application, StaleTemporariesOfAKilledRunAreRemoved) {
  BallisticCase c;
  c.control += "endTime 0.1;\n";
  c.write();
  writeText(c.dir / ".0.7.tmp" / "particles.vtp", "half written by a killed run");
  const auto r = runSolver(c);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "Removed stale temporary directory .0.7.tmp")) << r.output;
  EXPECT_FALSE(fs::exists(c.dir / ".0.7.tmp"));
}

TEST(Application, AdjustableTimeStepHitsEveryWriteTimeExactly) {
  BallisticCase c;
  c.control += "adjustTimeStep yes;\nmaxCo 0.2;\nwriteControl adjustableRunTime;\n";
  c.write();
  const auto r = runSolver(c);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto times = io::listTimeDirectories(c.dir);
  ASSERT_EQ(times.size(), 11u);
  for (std::size_t k = 1; k < times.size(); ++k) {
    EXPECT_EQ(times[k].name, io::timeName(0.1 * static_cast<double>(k)));
    EXPECT_EQ(uniformTimeValue(times[k].path), static_cast<double>(k) * 0.1);  // landed on, not near
  }
  expectExact(c.dir / "1");
  // The Courant limit 0.2 * 0.1 m / |u|max (5.1 m/s at the start, 9.8 m/s at the end) is below
  // 0.004 s, so the run takes more than 250 steps where the fixed deltaT 0.01 would take 100.
  io::Diagnostics d;
  EXPECT_GT(io::readStartRecord(times.back(), d).state.index, 250);
}

TEST(Application, RunStatisticsAreAppendedAcrossRestartsWithoutDuplicates) {
  BallisticCase c;
  c.control +=
      "startFrom firstTime;\nfunctions\n{\n    stats\n    {\n        type runStatistics;\n    }\n}\n";
  const std::string properties = c.properties;
  c.properties += "numericalErrorAtStep 15;\n";
  c.write();
  EXPECT_EQ(runSolver(c).exitCode, 1);
  const fs::path file = c.dir / "postProcessing" / "stats" / "0" / "runStatistics.dat";
  ASSERT_TRUE(fs::exists(file));
  c.properties = properties;
  c.write();
  const auto r = runSolver(c);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::istringstream in(readText(file));
  std::string line;
  std::vector<double> times;
  int headerLines = 0;
  while (std::getline(in, line)) {
    if (line.front() == '#') {
      ++headerLines;
      continue;
    }
    times.push_back(std::stod(line));
  }
  EXPECT_EQ(headerLines, 2);
  ASSERT_EQ(times.size(), 100u);  // steps 0.01 ... 1, each once
  for (std::size_t i = 0; i < times.size(); ++i)
    EXPECT_NEAR(times[i], 0.01 * static_cast<double>(i + 1), 1e-9);
}

TEST(CheckCase, GoodCasePassesAndWritesNothing) {
  BallisticCase c;
  c.write();
  const std::string before = c.snapshot();
  const auto r = runProgram(BALLISTIC_CHECK_CASE, c.dir);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "The case is consistent")) << r.output;
  EXPECT_TRUE(contains(r.output, "writeControl")) << r.output;
  EXPECT_EQ(c.snapshot(), before);
}

TEST(CheckCase, BadCaseReportsEveryProblemAtOnce) {
  BallisticCase c;
  c.control += "writeFormat binry;\nwriteIntervall 0.2;\n";
  c.properties += "spacng 0.2;\n";
  c.write();
  writeText(c.dir / "system" / "fvSolution", "solver { tolerance 1e-6 \n");  // unterminated: syntax error
  const std::string before = c.snapshot();
  const auto r = runProgram(BALLISTIC_CHECK_CASE, c.dir);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "binry")) << r.output;
  EXPECT_TRUE(contains(r.output, "did you mean 'writeInterval'?")) << r.output;
  EXPECT_TRUE(contains(r.output, "did you mean 'spacing'?")) << r.output;
  EXPECT_TRUE(contains(r.output, "system/fvSolution")) << r.output;
  // writeFormat, writeIntervall, spacng, fvSolution.
  EXPECT_TRUE(contains(r.output, "4 error(s) in the case")) << r.output;
  EXPECT_EQ(c.snapshot(), before);
}

}  // namespace
}  // namespace mlpgr::testing
