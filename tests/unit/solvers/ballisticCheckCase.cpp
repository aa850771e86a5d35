// ballisticCheckCase: checkCase (the same runCheckCase as utilities/checkCase) with the test module.
#include "BallisticModule.hpp"
#include "solvers/Application.hpp"

int main(int argc, char** argv) {
  const mlpgr::solvers::ApplicationInfo info{"checkCase", "Checks a ballisticFoam case"};
  return mlpgr::solvers::runCheckCase(argc, argv, info, &mlpgr::testing::makeBallisticModule);
}
