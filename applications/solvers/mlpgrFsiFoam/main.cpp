// mlpgrFsiFoam: free-surface water waves in 2D with the improved MLPG_R method (elastic plates: a later
// issue). The loop, the case directory and the options live in mlpgr::solvers; the physics in the module.
#include "mlpgr/FluidSolver.hpp"
#include "solvers/Application.hpp"

int main(int argc, char** argv) {
  const mlpgr::solvers::ApplicationInfo info{
      "mlpgrFsiFoam", "Transient incompressible free-surface flow with rigid walls (improved MLPG_R, 2D)"};
  return mlpgr::solvers::runApplication(argc, argv, info, &mlpgr::method::makeFluidSolver);
}
