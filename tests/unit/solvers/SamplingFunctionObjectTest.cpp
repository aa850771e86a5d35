// The waveGauges, probes and forces function objects: dictionary errors and warnings (exact
// messages), the write control, and the rows they write during a run.
#include <gtest/gtest.h>

#include "SamplingTestUtil.hpp"
#include "SolverTestUtil.hpp"
#include "solvers/FunctionObject.hpp"
#include "solvers/PostProcess.hpp"
#include "solvers/Sampling.hpp"
#include "solvers/SamplingFunctionObject.hpp"

namespace mlpgr::solvers {
namespace {

namespace fs = std::filesystem;
using testing::readText;

constexpr double spacing = 0.05;

fs::path scratchCase() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(MLPGR_BINARY_DIR) / "tests" / "scratch" /
                       (std::string(info->test_suite_name()) + "." + info->name()) / "case";
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A tank [0, 1] x [0, 0.5] of still water (patches bottom, leftWall, rightWall) in a snapshot module.
struct TankRun {
  ParticleSnapshotModule module;
  io::ControlConfig control;
  FunctionObjectContext context;
  io::Diagnostics diagnostics;
  std::vector<std::unique_ptr<FunctionObject>> objects;

  explicit TankRun(const fs::path& caseDir, double startTime = 0.0, const std::string& startName = "0") {
    module.setState(testing::hydrostaticTank(1.0, 0.5, spacing, 0.8), spacing);
    context = {caseDir, startName, startTime, &control, &module};
  }
  /// Creates the function objects of `functions` (the text inside `functions { }`).
  void create(const std::string& functions) {
    dict = io::Dictionary::fromString(functions, "system/controlDict");
    objects = createFunctionObjects(&dict, context, diagnostics);
  }
  void step(double time, long long index) {
    for (auto& o : objects) o->execute(StepInfo{time, 0.0, index, 0.0, 0.0, 0.0, module.particleCount()});
  }
  void write(const std::string& name) {
    for (auto& o : objects) o->write(name);
  }
  void end() {
    for (auto& o : objects) o->end();
  }
  io::Dictionary dict;
};

std::vector<std::string> texts(const std::vector<io::Diagnostics::Message>& messages) {
  std::vector<std::string> out;
  for (const auto& m : messages) out.push_back(m.text);
  return out;
}

TEST(SamplingFunctionObjects, AreRegistered) {
  const auto types = FunctionObjectRegistry::instance().types();
  for (const char* type : {"waveGauges", "probes", "forces", "runStatistics"})
    EXPECT_NE(std::find(types.begin(), types.end(), type), types.end()) << type;
}

TEST(SamplingFunctionObjects, DictionaryErrorsHaveExactMessages) {
  TankRun run(scratchCase());
  run.create(
      "g { type waveGauges; positions (); }\n"
      "f { type forces; patch rightWal; }\n"
      "f2 { type forces; patches (bottom lefWall); }\n"
      "f3 { type forces; }\n"
      "p { type probes; probeLocations ((0.5 0.2)); fields (p T); }\n"
      "q { type probes; probeLocations (); }\n"
      "s { type waveGauges; positions (0.5); writeInterval 2.5; }\n");
  const std::vector<std::string> expected{
      "system/controlDict:1: key 'positions': no gauge positions given; expected the x of at least one "
      "gauge, "
      "e.g. (1 2.5) [m]",
      "system/controlDict:2: key 'patch': patch 'rightWal' not found; valid patches: bottom, leftWall, "
      "rightWall; did you mean 'rightWall'?",
      "system/controlDict:3: key 'patches': patch 'lefWall' not found; valid patches: bottom, leftWall, "
      "rightWall; did you mean 'leftWall'?",
      "system/controlDict:4: key 'patches': no patch given; expected 'patch <name>;' or 'patches (<name> "
      "...);'",
      "system/controlDict:5: key 'fields': unknown field 'T'; valid fields: p, U",
      "system/controlDict:6: key 'probeLocations': no probe locations given; expected at least one point, "
      "e.g. ((1 0.5)) [m]",
      "system/controlDict:7: key 'writeInterval': with writeControl timeStep, writeInterval counts steps: "
      "expected a whole number >= 1, got 2.5"};
  EXPECT_EQ(texts(run.diagnostics.errors()), expected);
  EXPECT_TRUE(run.diagnostics.warnings().empty());
}

TEST(SamplingFunctionObjects, PointsOutsideTheParticlesAreWarnings) {
  TankRun run(scratchCase());
  run.create(
      "g { type waveGauges; positions (0.5 3); }\n"
      "p { type probes; probeLocations ((0.5 0.2) (0.5 -1)); }\n");
  EXPECT_FALSE(run.diagnostics.hasErrors()) << run.diagnostics.format();
  const std::vector<std::string> expected{
      "system/controlDict:1: waveGauges 'g': gauge x = 3 m is outside the particles' x range [0, 1.05] m",
      "system/controlDict:2: probes 'p': probe (0.5 -1) m is outside the particles' bounding box (0 0) - "
      "(1.05 0.8) m"};
  EXPECT_EQ(texts(run.diagnostics.warnings()), expected);
  EXPECT_EQ(run.objects.size(), 2u);
}

TEST(SamplingFunctionObjects, UnknownTypeSuggestsTheNearestOne) {
  TankRun run(scratchCase());
  run.create("g { type waveGauge; positions (0.5); }\n");
  ASSERT_EQ(run.diagnostics.errors().size(), 1u);
  EXPECT_NE(run.diagnostics.errors().front().text.find("did you mean 'waveGauges'?"), std::string::npos)
      << run.diagnostics.format();
}

TEST(SamplingFunctionObjects, NothingIsWrittenUntilTheRunSteps) {
  // checkCase creates the function objects too: creation must not write anything.
  const auto dir = scratchCase();
  TankRun run(dir);
  run.create("g { type waveGauges; positions (0.5); }\n");
  EXPECT_FALSE(fs::exists(dir / "postProcessing"));
}

/// Rows (the first column) of a postProcessing file.
std::vector<double> rowTimes(const fs::path& file) {
  std::vector<double> times;
  std::istringstream in(readText(file));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line.front() != '#') times.push_back(std::stod(line));
  return times;
}

TEST(SamplingFunctionObjects, WriteControlDecidesTheRows) {
  // dt = 0.03 from 0: timeStep 2 -> the start row and every second step; runTime 0.1 -> the start
  // row and the first step at or after each multiple of 0.1; writeTime -> the start row and the
  // times passed to write().
  const auto dir = scratchCase();
  TankRun run(dir);
  run.create(
      "a { type waveGauges; positions (0.5); writeControl timeStep; writeInterval 2; }\n"
      "b { type waveGauges; positions (0.5); writeControl runTime; writeInterval 0.1; }\n"
      "c { type waveGauges; positions (0.5); writeControl writeTime; }\n");
  ASSERT_FALSE(run.diagnostics.hasErrors()) << run.diagnostics.format();
  for (int i = 1; i <= 10; ++i) {
    run.step(0.03 * i, i);
    if (i % 5 == 0) run.write(std::to_string(i));
  }
  run.end();
  const auto near = [](const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
  };
  near(rowTimes(dir / "postProcessing/a/0/surfaceElevation.dat"), {0, 0.06, 0.12, 0.18, 0.24, 0.3});
  near(rowTimes(dir / "postProcessing/b/0/surfaceElevation.dat"), {0, 0.12, 0.21, 0.3});
  near(rowTimes(dir / "postProcessing/c/0/surfaceElevation.dat"), {0, 0.15, 0.3});
}

TEST(SamplingFunctionObjects, TankValuesInTheFiles) {
  // Still water of depth 0.5 on the lattice: the gauge reads 0.5 exactly; the probe at z = 0.2
  // reads p = rho g 0.3 (linear MLS, exact for the hydrostatic field up to round-off) and U = 0;
  // the right wall carries Fx = rho g (h^2 + h dx) / 2 (see SamplingTest) and the dummies nothing.
  const auto dir = scratchCase();
  TankRun run(dir);
  run.create(
      "g { type waveGauges; positions (0.5); }\n"
      "p { type probes; probeLocations ((0.5 0.2)); fields (p U); }\n"
      "f { type forces; patch rightWall; CofR (1 0); }\n");
  ASSERT_FALSE(run.diagnostics.hasErrors()) << run.diagnostics.format();
  run.end();
  using testing::g;
  using testing::rho;
  const double h = 0.5;
  EXPECT_EQ(
      readText(dir / "postProcessing/g/0/surfaceElevation.dat"),
      "# waveGauges 'g': free-surface elevation z [m] at vertical gauge lines\n"
      "# z: linear in x between the topmost free-surface particles left and right of the line within "
      "halfWidth (2 halfWidth if none; the topmost fluid particle if none is flagged); nan: no fluid\n"
      "# halfWidth 0.05 m\n"
      "# gauge 0  x = 0.5 m\n"
      "# Time[s]  gauge0[m]\n"
      "0 0.5\n");
  const std::string p = readText(dir / "postProcessing/p/0/p.dat");
  EXPECT_NE(p.find("# probe 0  (0.5 0.2) m\n# Time[s]  p0[Pa]\n0 2943\n"), std::string::npos) << p;
  EXPECT_NE(readText(dir / "postProcessing/p/0/U.dat").find("# Time[s]  Ux0[m/s]  Uz0[m/s]\n0 0 0\n"),
            std::string::npos);
  const std::string f = readText(dir / "postProcessing/f/0/forces.dat");
  const double fx = rho * g * (h * h + h * spacing) / 2.0;
  const double my = rho * g * (h * h * h - h * spacing * spacing) / 6.0;
  char row[128];
  std::snprintf(row, sizeof row, "\n0 %.6g 0 %.6g\n", fx, my);
  EXPECT_NE(f.find(row), std::string::npos) << f << "\nexpected row" << row;
  EXPECT_NE(f.find("# Time[s]  Fx[N/m]  Fz[N/m]  My[N*m/m]\n"), std::string::npos) << f;
}

}  // namespace
}  // namespace mlpgr::solvers
