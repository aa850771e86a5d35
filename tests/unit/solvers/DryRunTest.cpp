// mlpgrFsiFoam -dryRun (and checkCase -dryRun) on a copy of caseTemplates/damBreak: the printed
// particle count must equal the total seedParticles reported, the step count must equal
// (endTime - startTime) / deltaT, and the case folder must be left exactly as it was (no time
// directory, no file added or changed). The references are independent of the cost model: the
// seeding log and the controlDict values set here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "../../support/CaseRunner.hpp"

namespace {

namespace fs = std::filesystem;
using mlpgr::testsupport::CaseRunner;

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The capture of the last match of `pattern` (one capture group) in `text`, or "-1".
std::string lastMatch(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  std::string value = "-1";
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    value = (*it)[1].str();
  return value;
}

/// The whole number after the last match of `pattern`, or -1.
long long lastNumber(const std::string& text, const std::string& pattern) {
  return std::stoll(lastMatch(text, pattern));
}

/// The same for a real number.
double lastReal(const std::string& text, const std::string& pattern) { return std::stod(lastMatch(text, pattern)); }

/// Every file under `dir` with its size and modification time (logs of the programs excluded).
std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> snapshot(const fs::path& dir) {
  std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> files;
  for (const auto& item : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(item.path(), dir).generic_string();
    if (name.starts_with("log.")) continue;
    files[name] = {item.is_regular_file() ? item.file_size() : 0, item.last_write_time()};
  }
  return files;
}

class DryRun : public ::testing::Test {
 protected:
  void SetUp() override {
    // 0.3 s in steps of 0.002 s: 150 steps, an exact count that differs from the template's.
    runner_.set("system/controlDict", "endTime", "0.3");
    runner_.set("system/controlDict", "deltaT", "0.002");
    ASSERT_EQ(runner_.run("seedParticles"), 0) << "see " << runner_.dir() / "log.seedParticles";
    seeded_ = lastNumber(readText(runner_.dir() / "log.seedParticles"), R"(\n\s*total\s+(\d+)\s*\n)");
    ASSERT_GT(seeded_, 0) << "no 'total N' line in log.seedParticles";
  }

  CaseRunner runner_{"damBreak", "dryRunDamBreak"};
  long long seeded_ = 0;
  const long long expectedSteps_ = std::lround(0.3 / 0.002);
};

TEST_F(DryRun, SolverPrintsSeededParticlesAndStepsAndWritesNothing) {
  const auto before = snapshot(runner_.dir());
  ASSERT_EQ(runner_.run("mlpgrFsiFoam", "-dryRun"), 0) << "see " << runner_.dir() / "log.mlpgrFsiFoam";
  const std::string log = readText(runner_.dir() / "log.mlpgrFsiFoam");
  EXPECT_EQ(lastNumber(log, R"(\n\s*particles\s+(\d+))"), seeded_) << log;
  EXPECT_EQ(lastNumber(log, R"(\n\s*steps\s+(\d+))"), expectedSteps_) << log;
  EXPECT_NE(log.find("peak memory"), std::string::npos);
  EXPECT_NE(log.find("run time"), std::string::npos);
  // The column of the template is 0.025-0.5 m wide at dx = 0.025 m: 20 particles across, its
  // narrower extent (40 high).
  EXPECT_DOUBLE_EQ(lastReal(log, R"(\n\s*water depth\s+([0-9.]+) particles)"), 20.0) << log;
  // No plates: no coupling estimate.
  EXPECT_EQ(log.find("coupling "), std::string::npos) << log;
  EXPECT_EQ(log.find("Starting time loop"), std::string::npos) << "the dry run ran the loop";
  EXPECT_EQ(runner_.times().size(), 1u) << "a time directory besides 0 was written";
  EXPECT_EQ(snapshot(runner_.dir()), before) << "the dry run added or changed a file in the case";
}

TEST_F(DryRun, CheckCaseAcceptsDryRunToo) {
  const auto before = snapshot(runner_.dir());
  ASSERT_EQ(runner_.run("checkCase", "-dryRun"), 0) << "see " << runner_.dir() / "log.checkCase";
  const std::string log = readText(runner_.dir() / "log.checkCase");
  EXPECT_EQ(lastNumber(log, R"(\n\s*particles\s+(\d+))"), seeded_) << log;
  EXPECT_EQ(lastNumber(log, R"(\n\s*steps\s+(\d+))"), expectedSteps_) << log;
  EXPECT_EQ(snapshot(runner_.dir()), before);
}

TEST_F(DryRun, MultigridSolverUsesItsOwnCostTable) {
  // With pressureSolver BoomerAMG the dry run names the multigrid measurements, not UMFPACK's.
  runner_.set("system/mlpgrSolution", "pressureSolver", "BoomerAMG");
  ASSERT_EQ(runner_.run("mlpgrFsiFoam", "-dryRun"), 0) << "see " << runner_.dir() / "log.mlpgrFsiFoam";
  const std::string log = readText(runner_.dir() / "log.mlpgrFsiFoam");
  EXPECT_NE(log.find("STEPS BoomerAMG linear 0 DEPTH'"), std::string::npos) << log;
  EXPECT_EQ(log.find("STEPS UMFPACK"), std::string::npos) << log;
}

TEST_F(DryRun, AKeptFactorisationUsesItsOwnCostTable) {
  // With reuseFactorisation the dry run names the measurements with a kept LU, and predicts less
  // time than for the same case factorising every step.
  ASSERT_EQ(runner_.run("mlpgrFsiFoam", "-dryRun"), 0) << "see " << runner_.dir() / "log.mlpgrFsiFoam";
  const std::string direct = readText(runner_.dir() / "log.mlpgrFsiFoam");
  runner_.set("system/mlpgrSolution", "reuseFactorisation", "10");
  ASSERT_EQ(runner_.run("mlpgrFsiFoam", "-dryRun"), 0) << "see " << runner_.dir() / "log.mlpgrFsiFoam";
  const std::string reused = readText(runner_.dir() / "log.mlpgrFsiFoam");
  EXPECT_NE(reused.find("STEPS UMFPACK linear 10 DEPTH'"), std::string::npos) << reused;
  const double costDirect = lastReal(direct, R"(\n\s*cost\s+([0-9.]+) us)");
  const double costReused = lastReal(reused, R"(\n\s*cost\s+([0-9.]+) us)");
  EXPECT_GT(costReused, 0.0) << reused;
  EXPECT_LT(costReused, costDirect);
  // The LU renewed in the background holds a second LU meanwhile: the dry run says so, and not
  // without reuse or with backgroundFactorisation off.
  const std::string secondLu = "the old one is still held";
  EXPECT_NE(reused.find(secondLu), std::string::npos) << reused;
  EXPECT_EQ(direct.find(secondLu), std::string::npos) << direct;
  runner_.set("system/mlpgrSolution", "backgroundFactorisation", "no");
  ASSERT_EQ(runner_.run("mlpgrFsiFoam", "-dryRun"), 0) << "see " << runner_.dir() / "log.mlpgrFsiFoam";
  EXPECT_EQ(readText(runner_.dir() / "log.mlpgrFsiFoam").find(secondLu), std::string::npos);
}

TEST(DryRunWithPlates, PrintsWhatEachCouplingIterationAdds) {
  // A case with a plate: the run time at one coupling iteration a step, and more at 3 and 6.
  CaseRunner runner{"hydrostaticElasticPlate", "dryRunPlate"};
  ASSERT_EQ(runner.run("seedParticles"), 0) << "see " << runner.dir() / "log.seedParticles";
  ASSERT_EQ(runner.run("mlpgrFsiFoam", "-dryRun"), 0) << "see " << runner.dir() / "log.mlpgrFsiFoam";
  const std::string log = readText(runner.dir() / "log.mlpgrFsiFoam");
  const double one = lastReal(log, R"(run time\s+about \S+ \(([0-9.e+-]+) s\), [^\n]*, for the steps at)");
  const double three = lastReal(log, R"(at 3 / 6 iterations a step about \S+ \(([0-9.e+-]+) s\))");
  const double six = lastReal(log, R"(templates' spread / about \S+ \(([0-9.e+-]+) s\))");
  EXPECT_GT(one, 0.0) << log;
  EXPECT_GT(three, one) << log;
  EXPECT_GT(six, three) << log;
  EXPECT_EQ(runner.times().size(), 1u) << "the dry run wrote a time directory";
}

TEST_F(DryRun, HelpListsTheOption) {
  ASSERT_EQ(runner_.run("mlpgrFsiFoam", "-help"), 0);
  EXPECT_NE(readText(runner_.dir() / "log.mlpgrFsiFoam").find("-dryRun"), std::string::npos);
}

}  // namespace
