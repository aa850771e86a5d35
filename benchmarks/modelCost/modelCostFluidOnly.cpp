// modelCostFluidOnly CASE: the fluid-only side of modelCostBenchmark. Runs CASE with the fluid solver
// module alone (mlpgr::method::FluidSolver, "mlpgrFluid") through the application path, in a program
// that links no structure code (no mlpgr::fsi, beam, coupling or waves), and prints the MODELCOST line
// (ModelCostRun.hpp). Started by modelCostBenchmark; asserts nothing.
#include <cstdio>

#include "ModelCostRun.hpp"
#include "mlpgr/FluidSolver.hpp"

namespace {

/// The module is the fluid solver itself.
class FluidProbe : public mlpgr::benchmarks::ModuleProbe {
 public:
  const mlpgr::TimingBreakdown* fluidTiming(const mlpgr::solvers::SolverModule& module) const override {
    const auto* fluid = dynamic_cast<const mlpgr::method::FluidSolver*>(&module);
    return fluid ? &fluid->timing() : nullptr;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: modelCostFluidOnly CASE\n");
    return 1;
  }
  FluidProbe probe;
  return mlpgr::benchmarks::measureCase(argv[1], &mlpgr::method::makeFluidSolver, probe);
}
