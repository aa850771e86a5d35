// The beamModes program on a small case: a clamped-free plate, its first frequency against the
// analytic Euler-Bernoulli value, its deflection under still water against the closed form, -help,
// and bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exitCode = -1;
  std::string output;
};

RunResult runBeamModes(const std::string& args) {
  const fs::path log = fs::current_path() / "beamModesProgramTest.log";
  const std::string command = std::string("'") + BEAM_MODES + "' " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  r.output = text.str();
  return r;
}

fs::path writeCase(const std::string& structureProperties) {
  const fs::path dir = fs::current_path() / "beamModesProgramTestCase";
  fs::remove_all(dir);
  fs::create_directories(dir / "constant");
  std::ofstream(dir / "constant" / "structureProperties") << structureProperties;
  return dir;
}

// L = 0.5 m, t = 0.01 m, E = 1.2e10 Pa, rho = 2000 kg/m^3: EI = 1000 N m, m = 20 kg/m^2.
const char* const cantilever = R"(
plates
{
    wall
    {
        patch plate; base (0 0); direction (0 1); length 0.5; thickness 0.01;
        E 1.2e10; rho 2000; stiffness beam; elements 20;
        supports ( { type clamped; position 0; } { type free; position 0.5; } );
        faces one; load totalPressure;
    }
}
)";

TEST(BeamModesProgram, PrintsTheFirstFrequencyOfACantilever) {
  const fs::path dir = writeCase(cantilever);
  const RunResult r = runBeamModes("-case '" + dir.string() + "' -modes 3");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("EI = 1000 N m"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("m  = 20 kg/m^2"), std::string::npos) << r.output;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(r.output, match, std::regex(R"(\n\s+1\s+([0-9.eE+-]+)\s+([0-9.eE+-]+))")))
      << r.output;
  // f1 = 1.8751^2 sqrt(EI / m) / (2 pi L^2) = 31.6472 Hz (1.87510407 to 9 digits). 20 elements have an
  // h^4 error near 1e-9; the 1e-6 bound covers the 8 printed digits.
  const double betaL = 1.8751040687;
  const double exact = betaL * betaL * std::sqrt(1000.0 / 20.0) / (2.0 * 3.14159265358979 * 0.25);
  EXPECT_NEAR(std::stod(match[1].str()), exact, 1e-6 * exact) << r.output;
  EXPECT_NEAR(std::stod(match[2].str()), exact, 1e-6 * exact) << r.output;
}

TEST(BeamModesProgram, PrintsTheDeflectionUnderStillWater) {
  // Water to the top (z = 0.5 m), no physicalProperties: rho = 1000 kg/m^3, g = 9.81 m/s^2. The
  // triangular load q0 = rho g L = 4905 Pa gives the tip deflection q0 L^4 / (30 EI) = 0.01021875 m
  // (nodally exact for Hermite elements) along e_n = (-1 0) with the water on the -e_n face; the
  // weight acts along the plate. 1e-6 relative covers the 7 printed digits.
  const fs::path dir = writeCase(cantilever);
  const RunResult r = runBeamModes("-case '" + dir.string() + "' -modes 1 -waterLevel 0.5");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("still water to z = 0.5 m on the -e_n face"), std::string::npos) << r.output;
  std::smatch match;
  const std::regex tipRow(R"(\n\s+0\.5\s+([-0-9.eE+]+)\s+([-0-9.eE+]+)\s+0\n)");  // s, dx, dz, p = 0
  ASSERT_TRUE(std::regex_search(r.output, match, tipRow))
      << r.output;
  const double exact = 4905.0 * std::pow(0.5, 4) / (30.0 * 1000.0);
  EXPECT_NEAR(std::stod(match[1].str()), -exact, 1e-6 * exact) << r.output;
  EXPECT_EQ(std::stod(match[2].str()), 0.0) << r.output;
  const RunResult flipped =
      runBeamModes("-case '" + dir.string() + "' -modes 1 -waterLevel 0.5 -waterSide positive");
  ASSERT_EQ(flipped.exitCode, 0) << flipped.output;
  ASSERT_TRUE(std::regex_search(flipped.output, match, tipRow))
      << flipped.output;
  EXPECT_NEAR(std::stod(match[1].str()), exact, 1e-6 * exact) << flipped.output;
  // The same water on the other face: the net load and the deflection vanish.
  const RunResult both =
      runBeamModes("-case '" + dir.string() + "' -modes 1 -waterLevel 0.5 -otherSideLevel 0.5");
  ASSERT_EQ(both.exitCode, 0) << both.output;
  EXPECT_NE(both.output.find("and to z = 0.5 m on the other"), std::string::npos) << both.output;
  ASSERT_TRUE(std::regex_search(both.output, match, tipRow)) << both.output;
  EXPECT_EQ(std::stod(match[1].str()), 0.0) << both.output;
  const RunResult bad = runBeamModes("-case '" + dir.string() + "' -waterLevel 0.5 -waterSide left");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.output.find("-waterSide must be negative or positive, got 'left'"), std::string::npos)
      << bad.output;
  const RunResult alone = runBeamModes("-case '" + dir.string() + "' -otherSideLevel 0.5");
  EXPECT_EQ(alone.exitCode, 1);
  EXPECT_NE(alone.output.find("-otherSideLevel needs -waterLevel"), std::string::npos) << alone.output;
}

TEST(BeamModesProgram, HelpAndBadInput) {
  const RunResult help = runBeamModes("-help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.output.find("Usage: beamModes"), std::string::npos) << help.output;
  const RunResult missing = runBeamModes("-case noSuchCaseDirectory");
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.output.find("case directory noSuchCaseDirectory not found"), std::string::npos)
      << missing.output;
  std::string text = cantilever;
  text.replace(text.find("stiffness beam"), 14, "stifness beam ");
  const fs::path dir = writeCase(text);
  const RunResult misspelt = runBeamModes("-case '" + dir.string() + "'");
  EXPECT_EQ(misspelt.exitCode, 1);
  EXPECT_NE(misspelt.output.find("did you mean 'stiffness'?"), std::string::npos) << misspelt.output;
}

}  // namespace
