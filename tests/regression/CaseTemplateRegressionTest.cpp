// Regression runs of the case templates: every template in caseTemplates/ is copied to a scratch
// folder, seeded, checked with checkCase and run for a few time steps with its own Allrun and the
// built programs (MLPGR_BINARY_DIR/bin). The checks are properties any correct run has: exit codes,
// the time directories and the .pvd series written, no particle created or lost, and the time
// recorded in the last particle file. A misspelt controlDict key must stop the solver before it
// writes anything.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "particles/ParticleFile.hpp"

namespace mlpgr::regression {
namespace {

namespace fs = std::filesystem;

const fs::path binDir = fs::path(MLPGR_BINARY_DIR) / "bin";
const fs::path templatesDir = fs::path(MLPGR_SOURCE_DIR) / "caseTemplates";

/// Number of time steps of the shortened runs and the write interval in steps: three time
/// directories after time 0, the last one at the end time.
constexpr int shortRunSteps = 6;
constexpr int shortRunWriteSteps = 2;

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream out;
  out << in.rdbuf();
  return out.str();
}

void writeText(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

struct RunResult {
  int exitCode = -1;
  std::string output;
};

/// Runs `command` through the shell with stdout and stderr in `log`.
RunResult runShell(const std::string& command, const fs::path& log) {
  const std::string full = command + " > '" + log.string() + "' 2>&1";
  const int status = std::system(full.c_str());
  RunResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.output = readText(log);
  return result;
}

/// Runs the built program `name` on the case with `-case`; the log lands next to the case folder.
RunResult runProgram(const std::string& name, const fs::path& caseDir) {
  const fs::path log = caseDir.parent_path() / (caseDir.filename().string() + "." + name + ".log");
  return runShell("'" + (binDir / name).string() + "' -case '" + caseDir.string() + "'", log);
}

/// The value of the top-level entry `key` of an OpenFOAM dictionary written one entry a line.
std::string entryValue(const fs::path& file, const std::string& key) {
  std::istringstream in(readText(file));
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first, value;
    if (words >> first >> value && first == key) return value.substr(0, value.find(';'));
  }
  return "";
}

/// Rewrites the first line holding the top-level entry `key` with `edit`; false if there is none.
template <class Edit>
bool editEntryLine(const fs::path& file, const std::string& key, Edit edit) {
  std::istringstream in(readText(file));
  std::string line, text;
  bool found = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first;
    if (!found && words >> first && first == key) {
      line = edit(line);
      found = true;
    }
    text += line + "\n";
  }
  writeText(file, text);
  return found;
}

/// Replaces the entry `key` by `key value;`.
bool setEntry(const fs::path& file, const std::string& key, const std::string& value) {
  return editEntryLine(file, key, [&](const std::string&) { return key + " " + value + ";"; });
}

/// Renames the entry `key`, keeping its value (the misspelling test).
bool renameEntry(const fs::path& file, const std::string& key, const std::string& newKey) {
  return editEntryLine(file, key,
                       [&](std::string line) { return line.replace(line.find(key), key.size(), newKey); });
}

struct TimeDirectory {
  std::string name;
  double time = 0.0;
};

/// The time directories of a case (names that are numbers), in increasing time.
std::vector<TimeDirectory> timeDirectories(const fs::path& caseDir) {
  std::vector<TimeDirectory> dirs;
  for (const auto& item : fs::directory_iterator(caseDir)) {
    if (!item.is_directory()) continue;
    const std::string name = item.path().filename().string();
    char* end = nullptr;
    const double t = std::strtod(name.c_str(), &end);
    if (!name.empty() && name.front() != '.' && end == name.c_str() + name.size()) dirs.push_back({name, t});
  }
  std::sort(dirs.begin(), dirs.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return dirs;
}

/// A fresh copy of caseTemplates/<name> in build/tests/regression/<name>.
fs::path copyTemplate(const std::string& name, const std::string& scratch) {
  const fs::path dir = fs::path(MLPGR_BINARY_DIR) / "tests" / "regression" / scratch / name;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  fs::copy(templatesDir / name, dir, fs::copy_options::recursive);
  return dir;
}

void requireProgramsBuilt() {
  for (const char* name : {"seedParticles", "checkCase", "mlpgrFsiFoam"})
    ASSERT_TRUE(fs::exists(binDir / name)) << (binDir / name) << " is not built";
}

std::size_t fluidCount(const particles::ParticleSet& set) { return set.fluidCount(); }

class CaseTemplateRegression : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseTemplateRegression, TemplateHasItsFiles) {
  const fs::path dir = templatesDir / GetParam();
  for (const char* file : {"system/controlDict", "system/seedParticlesDict", "system/mlpgrSchemes",
                           "system/mlpgrSolution", "constant/physicalProperties"}) {
    ASSERT_TRUE(fs::exists(dir / file)) << dir / file;
    EXPECT_TRUE(contains(readText(dir / file), "FoamFile")) << dir / file << " has no FoamFile header";
  }
  EXPECT_TRUE(fs::exists(dir / "README.md"));
  for (const char* script : {"Allrun", "Allclean"}) {
    ASSERT_TRUE(fs::exists(dir / script)) << dir / script;
    EXPECT_NE(fs::status(dir / script).permissions() & fs::perms::owner_exec, fs::perms::none)
        << dir / script << " is not executable";
  }
}

TEST_P(CaseTemplateRegression, ShortRunWritesConsistentTimeDirectories) {
  requireProgramsBuilt();
  const std::string name = GetParam();
  const fs::path dir = copyTemplate(name, "shortRun");

  // checkCase needs a start time directory, so the particles are seeded first.
  const RunResult seed = runProgram("seedParticles", dir);
  ASSERT_EQ(seed.exitCode, 0) << seed.output;
  const RunResult check = runProgram("checkCase", dir);
  ASSERT_EQ(check.exitCode, 0) << check.output;

  const fs::path controlDict = dir / "system" / "controlDict";
  const double deltaT = std::stod(entryValue(controlDict, "deltaT"));
  const double endTime = shortRunSteps * deltaT;
  std::ostringstream endText;
  endText.precision(17);
  endText << endTime;
  ASSERT_TRUE(setEntry(controlDict, "endTime", endText.str()));
  ASSERT_TRUE(setEntry(controlDict, "writeControl", "timeStep"));
  ASSERT_TRUE(setEntry(controlDict, "writeInterval", std::to_string(shortRunWriteSteps)));

  // The template's own Allrun (seedParticles, then mlpgrFsiFoam), with the built programs on PATH.
  const RunResult run =
      runShell("PATH='" + binDir.string() + "':\"$PATH\" '" + (dir / "Allrun").string() + "'",
               dir.parent_path() / (name + ".Allrun.log"));
  ASSERT_EQ(run.exitCode, 0) << run.output << readText(dir / "log.mlpgrFsiFoam");
  ASSERT_TRUE(fs::exists(dir / "log.mlpgrFsiFoam"));

  const auto times = timeDirectories(dir);
  ASSERT_EQ(times.size(), 1u + shortRunSteps / shortRunWriteSteps) << "time 0 and every second step";
  EXPECT_EQ(times.front().name, "0");

  const fs::path series = dir / (name + ".pvd");
  ASSERT_TRUE(fs::exists(series)) << series;
  const std::string seriesText = readText(series);
  for (std::size_t i = 1; i < times.size(); ++i)
    EXPECT_TRUE(contains(seriesText, "file=\"" + times[i].name + "/particles.vtp\"")) << seriesText;

  particles::ParticleFileHeader initialHeader, lastHeader;
  const auto initial = particles::readParticleFile(dir / "0" / "particles.vtp", initialHeader);
  const auto last = particles::readParticleFile(dir / times.back().name / "particles.vtp", lastHeader);
  // Particles are neither created nor removed during a run.
  EXPECT_EQ(last.size(), initial.size());
  EXPECT_EQ(fluidCount(last), fluidCount(initial));
  // The last file is written at the end time, a sum of six equal steps: rounding of the sum stays
  // far below 1e-9 s (absolute) + 1e-9 (relative).
  EXPECT_NEAR(lastHeader.time, endTime, 1e-9 + 1e-9 * endTime);
  EXPECT_NEAR(times.back().time, endTime, 1e-6 * endTime) << "time name has timePrecision 6 digits";
}

/// Every folder of caseTemplates/: a new template is covered without editing this test.
std::vector<std::string> templateNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(templatesDir))
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Templates, CaseTemplateRegression, ::testing::ValuesIn(templateNames()),
                         [](const auto& paramInfo) { return paramInfo.param; });

TEST(CaseTemplateMisspeltKey, SolverAndCheckCaseExitOneAndWriteNothing) {
  requireProgramsBuilt();
  const fs::path dir = copyTemplate("damBreak", "misspeltKey");
  const RunResult seed = runProgram("seedParticles", dir);
  ASSERT_EQ(seed.exitCode, 0) << seed.output;
  ASSERT_TRUE(renameEntry(dir / "system" / "controlDict", "writeInterval", "writeIntervall"));

  const RunResult check = runProgram("checkCase", dir);
  EXPECT_EQ(check.exitCode, 1) << check.output;
  EXPECT_TRUE(contains(check.output, "did you mean 'writeInterval'?")) << check.output;

  const RunResult run = runProgram("mlpgrFsiFoam", dir);
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_TRUE(contains(run.output, "did you mean 'writeInterval'?")) << run.output;
  const auto times = timeDirectories(dir);
  ASSERT_EQ(times.size(), 1u) << "only the seeded 0/ may exist";
  EXPECT_EQ(times.front().name, "0");
  EXPECT_FALSE(fs::exists(dir / "damBreak.pvd"));
}

}  // namespace
}  // namespace mlpgr::regression
