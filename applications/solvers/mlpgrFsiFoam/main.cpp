// mlpgrFsiFoam: water waves on structures in 2D with the improved MLPG_R method. The loop, the case
// directory and the options live in mlpgr::solvers; the physics in the mlpgr::fsi module (fluid,
// wavemaker, plates).
#include "fsi/FsiSolver.hpp"
#include "solvers/Application.hpp"

int main(int argc, char** argv) {
  const mlpgr::solvers::ApplicationInfo info{
      "mlpgrFsiFoam",
      "Transient incompressible free-surface flow with wavemakers and walls (improved MLPG_R, 2D)"};
  return mlpgr::solvers::runApplication(argc, argv, info, &mlpgr::fsi::makeFsiSolver);
}
