#pragma once
// The entry of the solver applications and of checkCase: OpenFOAM-style options (-case DIR,
// -help), the banner, reading the case with all errors reported at once, the effective settings,
// then the time loop. Returns the process exit code; nothing here calls exit().
#include <string>

#include "solvers/SolverModule.hpp"

namespace mlpgr::solvers {

/// What a program says about itself in the banner and the usage text.
struct ApplicationInfo {
  std::string name;         ///< program name, e.g. "mlpgrFsiFoam"
  std::string description;  ///< one line
};

/// main() of a solver: parse options, banner, read the case (exit 1 with every error and nothing
/// written if any), print the settings, run the time loop. `-help` prints usage and returns 0; an
/// unknown option returns 1.
int runApplication(int argc, char** argv, const ApplicationInfo& info, SolverModuleFactory factory);

/// main() of checkCase: parse every dictionary under system/ and constant/, read the case as the
/// solver would (module read() included), report every problem and the effective settings.
/// Returns 1 if there was any error, else 0. Writes nothing.
int runCheckCase(int argc, char** argv, const ApplicationInfo& info, SolverModuleFactory factory);

}  // namespace mlpgr::solvers
