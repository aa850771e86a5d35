// checkCase: reads a case exactly as mlpgrFsiFoam would and reports every problem at once.
#include "fsi/FsiSolver.hpp"
#include "solvers/Application.hpp"

int main(int argc, char** argv) {
  const mlpgr::solvers::ApplicationInfo info{
      "checkCase", "Checks every dictionary of an mlpgrFsiFoam case and prints the effective settings"};
  return mlpgr::solvers::runCheckCase(argc, argv, info, &mlpgr::fsi::makeFsiSolver);
}
