// Case-level benchmark: microseconds per particle-step of the IMLPG_R fluid solver with the cost
// breakdown, on a fixed case: a 40 m x 1 m tank (the paper's Sec. 5.1 tank) at dx = 0.05 m with a
// cosine hump of 0.1 m on the surface so the water moves (16,000 fluid particles, about 16,900 in
// all, the size of the paper's 16,856-particle solitary-wave run), dt = 0.01 s.
// Each step also writes particles.vtp (the "output" phase).
// Usage: caseBenchmark [steps=20] [solver=UMFPACK|KLU|BiCGSTAB|GMRES] [spacing=0.05] [basis=linear|quadratic]
// Threads: OMP_NUM_THREADS. Prints figures; asserts nothing.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/Threads.hpp"
#include "core/Timer.hpp"
#include "mlpgr/FluidSolver.hpp"

using namespace mlpgr;
using particles::Kind;

namespace {

particles::ParticleSet humpTank(double length, double depth, double dx) {
  particles::ParticleSet set;
  set.patches.push_back({"tank", Kind::Wall});
  const int nx = static_cast<int>(std::lround(length / dx));
  for (int i = 1; i < nx; ++i) {
    const double x = i * dx;
    const double eta = std::abs(x - 5.0) < 1.0 ? 0.05 * (1.0 + std::cos(pi * (x - 5.0))) : 0.0;
    const int layers = static_cast<int>(std::lround(depth / dx));
    const double spacing = (depth + eta) / layers;
    for (int j = 1; j <= layers; ++j) set.add(Vec2(x, j * spacing), Kind::Inner);
  }
  for (int i = 0; i <= nx; ++i) {
    Vec2 n(0, -1);
    if (i == 0) n = Vec2(-1, -1).normalized();
    if (i == nx) n = Vec2(1, -1).normalized();
    set.add(Vec2(i * dx, 0), Kind::Wall, n, 0);
  }
  const int wallLayers = static_cast<int>(std::lround(1.5 * depth / dx));
  for (int j = 1; j <= wallLayers; ++j) {
    set.add(Vec2(0, j * dx), Kind::Wall, Vec2(-1, 0), 0);
    set.add(Vec2(length, j * dx), Kind::Wall, Vec2(1, 0), 0);
  }
  return set;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && (std::string(argv[1]) == "-help" || std::string(argv[1]) == "--help")) {
    std::printf(
        "Usage: caseBenchmark [steps=20] [solver=UMFPACK|KLU|BiCGSTAB|GMRES] [spacing=0.05] "
        "[basis=linear|quadratic]\nPrints microseconds per particle-step with the breakdown; threads: "
        "OMP_NUM_THREADS.\n");
    return 0;
  }
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::string solverWord = argc > 2 ? argv[2] : "UMFPACK";
  const double dx = argc > 3 ? std::atof(argv[3]) : 0.05;
  const std::string basis = argc > 4 ? argv[4] : "linear";
  method::FluidConfig config;
  config.solution.solver.kind = linalg::solverKindFromWord(solverWord);
  if (basis == "quadratic") {
    config.schemes.basis = method::MlsBasis::Quadratic;
    config.schemes.mlsSupport = 2.6;
  }
  method::FluidSolver solver(humpTank(40.0, 1.0, dx), dx, config);
  const double dt = 0.01;
  solver.solveStep(0.0, dt);  // warm-up: buffers reach their size
  solver.timing().reset();
  // Output: every step writes particles.vtp (binary) into a scratch folder, as a run writing at
  // every step would; the figure is the upper bound of the output cost.
  const auto outputDir = std::filesystem::temp_directory_path() / "mlpgrCaseBenchmark";
  std::filesystem::create_directories(outputDir);
  const int outputPhase = solver.timing().phase("output");
  const double start = wallClockSeconds();
  for (int s = 1; s <= steps; ++s) {
    solver.solveStep(s * dt, dt);
    ScopedTimer timer(solver.timing(), outputPhase);
    solver.write(outputDir, (s + 1) * dt, io::vtk::Format::Binary);
  }
  const double wall = wallClockSeconds() - start;
  std::filesystem::remove_all(outputDir);
  const double particleSteps = static_cast<double>(steps) * static_cast<double>(solver.particleCount());
  std::printf("caseBenchmark: %zu particles, %d steps, %s, %s basis, %d thread(s)\n", solver.particleCount(),
              steps, solverWord.c_str(), basis.c_str(), threadCount());
  const auto& t = solver.timing();
  for (std::size_t k = 0; k < t.names().size(); ++k)
    std::printf("  %-14s %8.3f us/particle-step\n", t.names()[k].c_str(),
                1e6 * t.seconds()[k] / particleSteps);
  std::printf("  %-14s %8.3f us/particle-step  (%.3f s per step)\n", "total", 1e6 * wall / particleSteps,
              wall / steps);
  return 0;
}
