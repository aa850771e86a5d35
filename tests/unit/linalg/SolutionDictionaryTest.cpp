// The linear-solver keys of system/mlpgrSolution as the case reader sees them: krylovSolver (the
// Krylov method of BoomerAMG) is read, an invalid word and a BiCGSTAB without BoomerAMG are errors at
// the key with the exact message of the schema and of linalg::amgKrylovProblem().
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "io/dictionary/KeySchema.hpp"
#include "linalg/LinearSolver.hpp"
#include "mlpgr/FluidConfig.hpp"

namespace mlpgr::method {
namespace {

namespace fs = std::filesystem;

struct ReadResult {
  FluidConfig config;
  io::Diagnostics diagnostics;
};

/// Reads a case whose dictionaries are system/mlpgrSolution with the given entries and, if
/// `schemeEntries` is not empty, system/mlpgrSchemes with those.
ReadResult readSolution(const std::string& name, const std::string& entries,
                        const std::string& schemeEntries = "") {
  const fs::path dir = fs::temp_directory_path() / ("mlpgrSolutionDictionaryTest_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir / "system");
  std::ofstream(dir / "system" / "mlpgrSolution") << entries;
  if (!schemeEntries.empty()) std::ofstream(dir / "system" / "mlpgrSchemes") << schemeEntries;
  ReadResult r;
  std::vector<io::EffectiveSetting> settings;
  std::vector<std::shared_ptr<io::Dictionary>> dictionaries;
  r.config = readFluidConfig(dir, r.diagnostics, settings, dictionaries);
  fs::remove_all(dir);
  return r;
}

TEST(SolutionDictionary, KrylovSolverDefaultsToGmresAndReadsBiCgStab) {
  const ReadResult defaults = readSolution("default", "pressureSolver BoomerAMG;\n");
  EXPECT_FALSE(defaults.diagnostics.hasErrors()) << defaults.diagnostics.format();
  EXPECT_EQ(defaults.config.solution.solver.amgKrylov, linalg::AmgKrylov::Gmres);
  const ReadResult bicgstab = readSolution("bicgstab", "pressureSolver BoomerAMG;\nkrylovSolver BiCGSTAB;\n");
  EXPECT_FALSE(bicgstab.diagnostics.hasErrors()) << bicgstab.diagnostics.format();
  EXPECT_EQ(bicgstab.config.solution.solver.amgKrylov, linalg::AmgKrylov::BiCgStab);
}

TEST(SolutionDictionary, MisspeltKrylovSolverListsTheChoices) {
  const ReadResult r = readSolution("misspelt", "pressureSolver BoomerAMG;\nkrylovSolver BiCGStab;\n");
  const std::string errors = r.diagnostics.format();
  EXPECT_NE(errors.find("mlpgrSolution:2: key 'krylovSolver': 'BiCGStab' is not a valid choice; expected one "
                        "of GMRES, BiCGSTAB; did you mean 'BiCGSTAB'?"),
            std::string::npos)
      << errors;
}

TEST(SolutionDictionary, BiCgStabWithADirectSolverIsAnErrorAtTheKey) {
  const ReadResult r = readSolution("direct", "pressureSolver UMFPACK;\nkrylovSolver BiCGSTAB;\n");
  const std::string errors = r.diagnostics.format();
  EXPECT_NE(errors.find("mlpgrSolution:2: key 'krylovSolver': krylovSolver BiCGSTAB is the Krylov method of "
                        "pressureSolver BoomerAMG only, not of UMFPACK (set krylovSolver GMRES)"),
            std::string::npos)
      << errors;
  EXPECT_EQ(r.config.solution.solver.amgKrylov, linalg::AmgKrylov::Gmres);  // the reader's fallback
}

TEST(SolutionDictionary, SmootherDefaultsToGaussSeidelAndReadsSymGaussSeidel) {
  const ReadResult defaults = readSolution("smootherDefault", "pressureSolver BoomerAMG;\n");
  EXPECT_EQ(defaults.config.solution.solver.amgSmoother, linalg::AmgSmoother::GaussSeidel);
  const ReadResult sym = readSolution("smootherSym", "pressureSolver BoomerAMG;\nsmoother symGaussSeidel;\n");
  EXPECT_FALSE(sym.diagnostics.hasErrors()) << sym.diagnostics.format();
  EXPECT_EQ(sym.config.solution.solver.amgSmoother, linalg::AmgSmoother::SymGaussSeidel);
}

TEST(SolutionDictionary, ASmootherWithADirectSolverOrMisspeltIsAnErrorAtTheKey) {
  const ReadResult direct =
      readSolution("smootherDirect", "pressureSolver UMFPACK;\nsmoother symGaussSeidel;\n");
  std::string errors = direct.diagnostics.format();
  EXPECT_NE(errors.find("mlpgrSolution:2: key 'smoother': smoother symGaussSeidel is the smoother of "
                        "pressureSolver BoomerAMG only, not of UMFPACK (remove smoother)"),
            std::string::npos)
      << errors;
  EXPECT_EQ(direct.config.solution.solver.amgSmoother, linalg::AmgSmoother::GaussSeidel);
  const ReadResult misspelt =
      readSolution("smootherMisspelt", "pressureSolver BoomerAMG;\nsmoother symGaussSiedel;\n");
  errors = misspelt.diagnostics.format();
  EXPECT_NE(errors.find("key 'smoother': 'symGaussSiedel' is not a valid choice; expected one of GaussSeidel, "
                        "symGaussSeidel; did you mean 'symGaussSeidel'?"),
            std::string::npos)
      << errors;
}

/// Texts of the reader's warnings, one per line.
std::string warningsOf(const ReadResult& r) {
  std::string text;
  for (const auto& warning : r.diagnostics.warnings()) text += warning.text + "\n";
  return text;
}

// The quadratic basis with BoomerAMG, on whose rows the AMG converges poorly or not at all (the fact:
// test FluidSolverBasisWarning), is a warning at the pressureSolver entry, so that checkCase shows it
// before a run; not an error (it may converge). Neither the linear basis with BoomerAMG nor the
// quadratic basis with UMFPACK is warned of.
TEST(SolutionDictionary, QuadraticBasisWithBoomerAmgIsWarnedOfAtPressureSolver) {
  const ReadResult amgQuadratic =
      readSolution("amgQuadratic", "tolerance 1e-8;\npressureSolver BoomerAMG;\n", "mlsBasis quadratic;\n");
  EXPECT_FALSE(amgQuadratic.diagnostics.hasErrors()) << amgQuadratic.diagnostics.format();
  const std::string warnings = warningsOf(amgQuadratic);
  EXPECT_NE(warnings.find("mlpgrSolution:2: mlsBasis quadratic with pressureSolver BoomerAMG: the AMG converges "
                          "poorly or not at all"),
            std::string::npos)
      << warnings;
  EXPECT_EQ(warningsOf(readSolution("amgLinear", "pressureSolver BoomerAMG;\n", "mlsBasis linear;\n")), "");
  EXPECT_EQ(warningsOf(readSolution("umfpackQuadratic", "pressureSolver UMFPACK;\n", "mlsBasis quadratic;\n")),
            "");
}

}  // namespace
}  // namespace mlpgr::method
