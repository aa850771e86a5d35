// mlpgrProbes and sampleFreeSurface: the -time parser, the same numbers afterwards as during the
// run, and the programs' options and errors.
#include <gtest/gtest.h>

#include <functional>
#include <map>

#include "SamplingTestUtil.hpp"
#include "SolverTestUtil.hpp"
#include "core/Error.hpp"
#include "io/case/TimeDirectory.hpp"
#include "particles/ParticleFile.hpp"
#include "solvers/FunctionObject.hpp"
#include "solvers/PostProcess.hpp"
#include "solvers/Sampling.hpp"
#include "solvers/TimeSelection.hpp"

namespace mlpgr::solvers {
namespace {

namespace fs = std::filesystem;
using testing::readText;
using testing::writeText;

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no InputError)";
}

std::vector<io::TimeDirectory> dirs(const std::vector<double>& times) {
  std::vector<io::TimeDirectory> out;
  for (double t : times) out.push_back({t, io::timeName(t), fs::path(io::timeName(t))});
  return out;
}

std::vector<std::string> names(const std::vector<io::TimeDirectory>& selected) {
  std::vector<std::string> out;
  for (const auto& d : selected) out.push_back(d.name);
  return out;
}

std::vector<std::string> select(const std::string& text, bool latest = false) {
  return names(selectTimes(dirs({0, 0.5, 1, 1.5, 2}), parseTimeRanges(text), latest, "case"));
}

TEST(TimeSelection, RangesListsAndOpenEnds) {
  using V = std::vector<std::string>;
  EXPECT_EQ(select("0.5:1.5"), (V{"0.5", "1", "1.5"}));
  EXPECT_EQ(select("0,1,2"), (V{"0", "1", "2"}));
  EXPECT_EQ(select(":1"), (V{"0", "0.5", "1"}));
  EXPECT_EQ(select("1.5:"), (V{"1.5", "2"}));
  EXPECT_EQ(select(" 0 , 1.2:1.7 "), (V{"0", "1.5"}));
  EXPECT_EQ(select("0.5", true), (V{"0.5", "2"}));
  EXPECT_EQ(select("0.7:0.9", true), (V{"2"}));
  // Bounds within 1e-9 of a time include it (time names carry 6 digits, values round-off).
  EXPECT_EQ(select("0.5000000001:1.4999999999"), (V{"0.5", "1", "1.5"}));
  EXPECT_EQ(names(selectTimes(dirs({0, 1}), {}, false, "case")), (V{"0", "1"}));
  EXPECT_EQ(names(selectTimes(dirs({0, 1}), {}, true, "case")), (V{"1"}));
}

TEST(TimeSelection, BadRangesAndEmptySelectionsHaveClearErrors) {
  const std::string hint = " (expected e.g. 0.5:1.5, 1,2,3, :1 or 2:)";
  EXPECT_EQ(errorOf([] { parseTimeRanges("1:2:3"); }), "bad -time item '1:2:3': more than one ':'" + hint);
  EXPECT_EQ(errorOf([] { parseTimeRanges("a:1"); }), "bad -time item 'a:1': 'a' is not a time" + hint);
  EXPECT_EQ(errorOf([] { parseTimeRanges("2:1"); }),
            "bad -time item '2:1': the lower bound is above the upper bound" + hint);
  EXPECT_EQ(errorOf([] { parseTimeRanges("1,,2"); }), "empty item in -time '1,,2'" + hint);
  EXPECT_EQ(errorOf([] { parseTimeRanges(""); }), "empty -time selection" + hint);
  EXPECT_EQ(errorOf([] { select("0.7"); }),
            "-time 0.7: no time directory at that time in case; available times: 0 0.5 1 1.5 2");
  EXPECT_EQ(errorOf([] { select("3:4"); }),
            "no time directory selected by -time 3:4 in case; available times: 0 0.5 1 1.5 2");
  EXPECT_EQ(errorOf([] { selectTimes({}, {}, false, "myCase"); }), "no time directories in myCase");
}

/// A tiny case: a standing wave in a tank, three time directories (0, 0.5, 1) whose amplitude
/// changes, with waveGauges, probes and forces in system/controlDict.
struct TinyCase {
  fs::path dir;
  static constexpr double dx = 0.05;
  std::vector<double> times{0.0, 0.5, 1.0};

  TinyCase() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::path(MLPGR_BINARY_DIR) / "tests" / "scratch" /
          (std::string(info->test_suite_name()) + "." + info->name()) / "tiny";
    fs::remove_all(dir);
    writeText(
        dir / "system" / "controlDict",
        "FoamFile { format ascii; class dictionary; object controlDict; }\n"
        "application mlpgrFsiFoam;\nendTime 1;\ndeltaT 0.1;\nwriteInterval 0.5;\nwritePrecision 8;\n"
        "functions\n{\n"
        "  gauges { type waveGauges; positions (0.225 0.5 0.8); writeControl writeTime; }\n"
        "  pointProbes { type probes; probeLocations ((0.3 0.2) (0.61 0.33)); writeControl writeTime; }\n"
        "  wallLoad { type forces; patches (rightWall bottom); CofR (1 0); pRef 100; writeControl writeTime; "
        "}\n"
        "  stats { type runStatistics; }\n"
        "}\n");
    for (std::size_t t = 0; t < times.size(); ++t) {
      fs::create_directories(dir / io::timeName(times[t]));
      particles::writeParticleFile(dir / io::timeName(times[t]) / "particles.vtp", state(t), {times[t], dx});
    }
  }
  /// State t: the tank with the fluid below eta = 0.5 + a_t cos(pi x), p and U from analytic fields.
  static particles::ParticleSet state(std::size_t t) {
    auto set = testing::hydrostaticTank(1.0, 0.5, dx, 0.8);
    const double a = 0.04 * (1.0 - static_cast<double>(t)) + 0.001 * static_cast<double>(t);
    for (std::size_t i = 0; i < set.size(); ++i) {
      if (!particles::isFluid(set.kind[i])) continue;
      const double z0 = set.position[i].y();
      const double x = set.position[i].x();
      set.position[i].y() = z0 * (0.5 + a * std::cos(pi * x)) / 0.5;  // stretch the columns
      set.pressure[i] = testing::rho * testing::g * (0.5 + a * std::cos(pi * x) - set.position[i].y());
      set.velocity[i] = testing::linearVelocity(set.position[i]) * (1.0 + static_cast<double>(t));
    }
    return set;
  }
  std::string file(const std::string& name, const std::string& first, const std::string& file) const {
    return readText(dir / "postProcessing" / name / first / file);
  }
};

TEST(MlpgrProbes, GivesTheSameFilesAsTheFunctionObjectsDuringTheRun) {
  // The in-run objects see the states as the run loop shows them (start state at creation, then
  // execute + write at each write time); mlpgrProbes reads the same states back from particles.vtp
  // (double precision, bitwise) and must write byte-identical files.
  TinyCase tiny;
  std::map<std::string, std::string> inRun;
  {
    ParticleSnapshotModule module;
    module.setState(TinyCase::state(0), TinyCase::dx);
    io::ControlConfig control;
    control.writePrecision = 8;
    const auto controlDict = io::Dictionary::fromFile(tiny.dir / "system" / "controlDict");
    io::Diagnostics diagnostics;
    auto objects = createFunctionObjects(controlDict.findDict("functions"),
                                         {tiny.dir, "0", 0.0, &control, &module}, diagnostics);
    ASSERT_FALSE(diagnostics.hasErrors()) << diagnostics.format();
    for (std::size_t t = 1; t < tiny.times.size(); ++t) {
      module.setState(TinyCase::state(t), TinyCase::dx);
      for (auto& o : objects) o->execute(StepInfo{tiny.times[t], 0.1, static_cast<long long>(5 * t)});
      for (auto& o : objects) o->write(io::timeName(tiny.times[t]));
    }
    for (auto& o : objects) o->end();
    for (const auto& [name, file] :
         std::vector<std::pair<std::string, std::string>>{{"gauges", "surfaceElevation.dat"},
                                                          {"pointProbes", "p.dat"},
                                                          {"pointProbes", "U.dat"},
                                                          {"wallLoad", "forces.dat"}})
      inRun[name + "/" + file] = tiny.file(name, "0", file);
  }
  fs::remove_all(tiny.dir / "postProcessing");
  PostProcessOptions options;
  options.caseDir = tiny.dir;
  const auto written = runProbes(options);
  EXPECT_EQ(written.size(), 4u);
  for (const auto& [key, text] : inRun) {
    const auto slash = key.find('/');
    EXPECT_EQ(tiny.file(key.substr(0, slash), "0", key.substr(slash + 1)), text) << key;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n') - std::count(text.begin(), text.end(), '#'), 3)
        << key << ":\n"
        << text;  // three rows: 0, 0.5, 1
  }
  // The values are those of the sampling functions on the states (spot check: gauge 1 at time 0.5).
  const double z = surfaceElevation(TinyCase::state(1), 0.5, TinyCase::dx);
  char row[64];
  std::snprintf(row, sizeof row, "\n0.5 %.8g ", surfaceElevation(TinyCase::state(1), 0.225, TinyCase::dx));
  EXPECT_NE(inRun["gauges/surfaceElevation.dat"].find(row), std::string::npos) << row;
  EXPECT_NEAR(z, 0.5, 1e-12);  // the column at x = 0.5 is not stretched (cos(pi / 2) = 0)
}

TEST(MlpgrProbes, TimeSubsetWritesUnderTheFirstSelectedTime) {
  TinyCase tiny;
  PostProcessOptions options;
  options.caseDir = tiny.dir;
  options.time = "0.5:";
  runProbes(options);
  const std::string text = tiny.file("gauges", "0.5", "surfaceElevation.dat");
  EXPECT_EQ(text.find("\n0 "), std::string::npos) << text;
  EXPECT_NE(text.find("\n0.5 "), std::string::npos) << text;
  EXPECT_NE(text.find("\n1 "), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(tiny.dir / "postProcessing" / "gauges" / "0"));
}

TEST(MlpgrProbes, DictOptionAndErrors) {
  TinyCase tiny;
  writeText(tiny.dir / "probesDict", "g2 { type waveGauges; positions (0.5); }\n");
  PostProcessOptions options;
  options.caseDir = tiny.dir;
  options.dict = tiny.dir / "probesDict";
  options.latestTime = true;
  runProbes(options);
  EXPECT_NE(tiny.file("g2", "1", "surfaceElevation.dat").find("\n1 "), std::string::npos);

  writeText(tiny.dir / "statsDict", "functions { s { type runStatistics; } }\n");
  options.dict = tiny.dir / "statsDict";
  EXPECT_EQ(
      errorOf([&] { runProbes(options); }),
      (tiny.dir / "statsDict").string() + ": no waveGauges, probes or forces function object in 'functions'");
  writeText(tiny.dir / "badDict", "f { type forces; patch wall; }\n");
  options.dict = tiny.dir / "badDict";
  EXPECT_NE(errorOf([&] {
              runProbes(options);
            }).find("key 'patch': patch 'wall' not found; valid patches: bottom, leftWall, rightWall"),
            std::string::npos);
}

TEST(SampleFreeSurface, SurfaceParticlesSortedByXPerTime) {
  TinyCase tiny;
  PostProcessOptions options;
  options.caseDir = tiny.dir;
  options.time = "0,1";
  const auto files = runSampleFreeSurface(options);
  ASSERT_EQ(files.size(), 2u);
  const auto profile = freeSurfaceProfile(TinyCase::state(2));
  std::istringstream in(readText(tiny.dir / "postProcessing/sampleFreeSurface/1/freeSurface.dat"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "# sampleFreeSurface: the FreeSurface particles of time 1 s sorted by x");
  std::getline(in, line);
  EXPECT_EQ(line, "# x[m]  z[m]  p[Pa]");
  std::size_t rows = 0;
  double previous = -1e300;
  for (double x, z, p; in >> x >> z >> p; ++rows) {
    ASSERT_LT(rows, profile.size());
    EXPECT_GE(x, previous);
    EXPECT_NEAR(x, profile[rows].x, 1e-6);  // 8 digits of writePrecision
    EXPECT_NEAR(z, profile[rows].z, 1e-6);
    previous = x;
  }
  EXPECT_EQ(rows, profile.size());
  EXPECT_EQ(rows, 19u);  // one surface particle per inner column
}

#if defined(MLPGR_PROBES_PROGRAM) && defined(SAMPLE_FREE_SURFACE_PROGRAM)
TEST(PostProcessPrograms, HelpErrorsAndExitCodes) {
  TinyCase tiny;
  auto help = testing::runProgram(MLPGR_PROBES_PROGRAM, tiny.dir, "-help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_TRUE(testing::contains(help.output, "Usage: mlpgrProbes [-case DIR] [-time RANGES]")) << help.output;
  auto bad = testing::runProgram(MLPGR_PROBES_PROGRAM, tiny.dir, "-time 2:1");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_TRUE(testing::contains(bad.output, "bad -time item '2:1': the lower bound is above the upper bound"))
      << bad.output;
  auto unknown = testing::runProgram(SAMPLE_FREE_SURFACE_PROGRAM, tiny.dir, "-frobnicate");
  EXPECT_EQ(unknown.exitCode, 1);
  const fs::path empty = tiny.dir.parent_path() / "empty";
  fs::create_directories(empty);
  auto none = testing::runProgram(SAMPLE_FREE_SURFACE_PROGRAM, empty, "-latestTime");
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_TRUE(testing::contains(none.output, "no time directories in " + empty.string())) << none.output;
  auto ok = testing::runProgram(SAMPLE_FREE_SURFACE_PROGRAM, tiny.dir, "-latestTime");
  EXPECT_EQ(ok.exitCode, 0) << ok.output;
  EXPECT_TRUE(fs::exists(tiny.dir / "postProcessing/sampleFreeSurface/1/freeSurface.dat"));
  auto probes = testing::runProgram(MLPGR_PROBES_PROGRAM, tiny.dir, "-time 0,1");
  EXPECT_EQ(probes.exitCode, 0) << probes.output;
  EXPECT_TRUE(testing::contains(probes.output, "Skipping function object 'stats'")) << probes.output;
}
#endif

}  // namespace
}  // namespace mlpgr::solvers
