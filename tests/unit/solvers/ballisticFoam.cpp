// ballisticFoam: the solver application path (options, banner, case reading, loop, writing)
// driven by the test-only ballistic module. Not installed.
#include "BallisticModule.hpp"
#include "solvers/Application.hpp"

int main(int argc, char** argv) {
  const mlpgr::solvers::ApplicationInfo info{"ballisticFoam", "Test solver: particles thrown under gravity"};
  return mlpgr::solvers::runApplication(argc, argv, info, &mlpgr::testing::makeBallisticModule);
}
