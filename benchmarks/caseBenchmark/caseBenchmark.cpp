// Case-level benchmark: microseconds per particle-step of the IMLPG_R fluid solver with the cost
// breakdown, on a fixed case: a 40 m x 1 m tank (the paper's Sec. 5.1 tank) at dx = 0.05 m with a
// cosine hump of 0.1 m on the surface so the water moves (16,000 fluid particles, about 16,900 in
// all, the size of the paper's 16,856-particle solitary-wave run), dt = 0.01 s.
// Each step also writes particles.vtp (the "output" phase). The peak resident memory of the process
// (getrusage ru_maxrss) is printed at the end.
// Usage: caseBenchmark [steps=20] [solver=UMFPACK|KLU|BiCGSTAB|GMRES|BoomerAMG|BiCGSTAB/BoomerAMG]
//                      [spacing=0.05]
//                      [basis=linear|quadratic] [reuseFactorisation=0]
//        caseBenchmark -scaling N1,N2,... [steps=3] [solver] [basis] [reuseFactorisation=0] [depth=1]
// reuseFactorisation N > 0 (UMFPACK, KLU; key of system/mlpgrSolution) lets an LU serve up to N later
// steps as the preconditioner of GMRES; the environment variable MLPGR_REUSE_ITERATIONS sets
// reuseIterations (default 5), MLPGR_BACKGROUND_FACTORISATION=no turns backgroundFactorisation off and
// MLPGR_AMG_SMOOTHER sets BoomerAMG's smoother (GaussSeidel, symGaussSeidel). Both modes then print
// the numeric factorisations of the timed steps (the breakdown mode also counts the warm-up step's).
// The scaling mode runs the same tank at about N1, N2, ... particles (dx = sqrt(40 m^2 / N),
// dt = dx / (5 m/s); with depth D [m] the tank is D deep and 40 m^2 / D long), each
// size in a child process of its own so that its peak memory is its own, without output, and fits
// the growth exponent p of the step time ~ N^p (log-log least squares). It prints the wall and the
// CPU time per particle-step: on a machine shared with other jobs the CPU time of a 1-thread run is
// the steadier figure. Both modes print the mean iterations of the pressure solve per step (1 for
// the direct solvers); for the iterative ones the "LU share" is the share of the preconditioner
// set-up (ILUT, AMG hierarchy) and the iterations.
// Threads: OMP_NUM_THREADS. Prints figures; asserts nothing.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Threads.hpp"
#include "core/Timer.hpp"
#include "mlpgr/FluidSolver.hpp"

using namespace mlpgr;
using particles::Kind;

namespace {

constexpr double tankLength = 40.0, tankDepth = 1.0;  // [m]
constexpr double stepSize = 0.01;                     // dt [s]
constexpr double scalingSpeed = 5.0;  // dx/dt of the scaling mode [m/s] (the templates' ratio)

particles::ParticleSet humpTank(double length, double depth, double dx) {
  particles::ParticleSet set;
  set.patches.push_back({"tank", Kind::Wall});
  const double humpCentre = std::min(5.0, 0.25 * length);  // [m]: 5 m in the 40 m tank
  const int nx = static_cast<int>(std::lround(length / dx));
  for (int i = 1; i < nx; ++i) {
    const double x = i * dx;
    const double eta = std::abs(x - humpCentre) < 1.0 ? 0.05 * (1.0 + std::cos(pi * (x - humpCentre))) : 0.0;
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

/// CPU time of the process so far, all threads [s].
double cpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Peak resident memory of this process so far [MB] (Linux: ru_maxrss in KiB).
double peakMemoryMB() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// reuseFactorisation of the runs (command line) and reuseIterations (MLPGR_REUSE_ITERATIONS).
int reuseFactorisation = 0;

/// Water depth of the scaling mode's tank [m] (command line); its length keeps the area of the
/// 40 m x 1 m tank, so a size has the same particle count at every depth and only the depth in
/// particles (the band of the sparse LU) changes.
double scalingDepth = tankDepth;
double scalingLength() { return tankLength * tankDepth / scalingDepth; }

/// solverWord: a pressureSolver word, or KRYLOV/BoomerAMG with KRYLOV a krylovSolver word (GMRES,
/// BiCGSTAB), the name the solver logs.
method::FluidConfig makeConfig(const std::string& solverWord, const std::string& basis) {
  method::FluidConfig config;
  const std::size_t slash = solverWord.find('/');
  config.solution.solver.kind = linalg::solverKindFromWord(solverWord.substr(slash + 1));
  if (slash != std::string::npos)
    config.solution.solver.amgKrylov = linalg::amgKrylovFromWord(solverWord.substr(0, slash));
  config.solution.solver.reuseFactorisation = reuseFactorisation;
  if (const char* iterations = std::getenv("MLPGR_REUSE_ITERATIONS"))
    config.solution.solver.reuseIterations = std::atoi(iterations);
  if (const char* background = std::getenv("MLPGR_BACKGROUND_FACTORISATION"))
    config.solution.solver.backgroundFactorisation = std::string(background) != "no";
  if (const char* smoother = std::getenv("MLPGR_AMG_SMOOTHER"))
    config.solution.solver.amgSmoother = linalg::amgSmootherFromWord(smoother);
  if (basis != "linear" && basis != "quadratic")
    throw InputError("basis '" + basis + "' is not a valid choice; expected one of linear, quadratic");
  if (basis == "quadratic") {
    config.schemes.basis = method::MlsBasis::Quadratic;
    config.schemes.mlsSupport = 2.6;
  }
  return config;
}

/// The figures of one run.
struct RunResult {
  std::size_t particles = 0;
  int steps = 0;
  double stepSeconds = 0.0;     ///< wall time per step without output [s]
  double stepCpuSeconds = 0.0;  ///< CPU time per step, all threads [s]
  double serialShare = 0.0;     ///< part of the step in the serial sparse LU (factorisation, solve)
  double iterations = 0.0;      ///< mean iterations of the pressure solve per step
  int factorisations = 0;       ///< numeric LU factorisations in the timed steps (UMFPACK, KLU)
  double setupSeconds = 0.0;    ///< building the solver and the warm-up step [s]
  double baselineMB = 0.0;      ///< peak memory before the particles were made [MB]
  double peakMB = 0.0;          ///< peak memory at the end [MB]
};

/// The default mode: the breakdown per phase, output every step.
int breakdownMode(int steps, const std::string& solverWord, double dx, const std::string& basis) {
  const double baseline = peakMemoryMB();
  method::FluidSolver solver(humpTank(tankLength, tankDepth, dx), dx, makeConfig(solverWord, basis));
  solver.solveStep(0.0, stepSize);  // warm-up: buffers reach their size
  solver.timing().reset();
  const int warmUpFactorisations = solver.lastStep().solve.factorisations;
  // Output: every step writes particles.vtp (binary) into a scratch folder, as a run writing at
  // every step would; the figure is the upper bound of the output cost.
  const auto outputDir = std::filesystem::temp_directory_path() / "mlpgrCaseBenchmark";
  std::filesystem::create_directories(outputDir);
  const int outputPhase = solver.timing().phase("output");
  const double start = wallClockSeconds(), cpuStart = cpuSeconds();
  double iterations = 0.0;
  for (int s = 1; s <= steps; ++s) {
    solver.solveStep(s * stepSize, stepSize);
    iterations += solver.lastStep().solve.iterations;
    ScopedTimer timer(solver.timing(), outputPhase);
    solver.write(outputDir, (s + 1) * stepSize, io::vtk::Format::Binary);
  }
  const double wall = wallClockSeconds() - start, cpu = cpuSeconds() - cpuStart;
  std::filesystem::remove_all(outputDir);
  const double n = static_cast<double>(solver.particleCount());
  const double particleSteps = steps * n;
  std::printf("caseBenchmark: %zu particles, %d steps, %s, %s basis, %d thread(s)\n", solver.particleCount(),
              steps, solverWord.c_str(), basis.c_str(), threadCount());
  const auto& t = solver.timing();
  for (std::size_t k = 0; k < t.names().size(); ++k)
    std::printf("  %-14s %8.3f us/particle-step\n", t.names()[k].c_str(),
                1e6 * t.seconds()[k] / particleSteps);
  std::printf("  %-14s %8.3f us/particle-step  (%.3f s per step)\n", "total", 1e6 * wall / particleSteps,
              wall / steps);
  std::printf("  %-14s %8.3f us/particle-step  (CPU time, all threads; the phases above are wall time)\n",
              "total CPU", 1e6 * cpu / particleSteps);
  std::printf("  %-14s %8.2f per step (last relative residual %.2e)\n", "solver iters", iterations / steps,
              solver.lastStep().solve.relativeResidual);
  if (solver.lastStep().solve.factorisations > 0)
    std::printf("  %-14s %8d in %d steps (+%d in the warm-up step), reuseFactorisation %d\n",
                "factorisations", solver.lastStep().solve.factorisations - warmUpFactorisations, steps,
                warmUpFactorisations, reuseFactorisation);
  const double peak = peakMemoryMB();
  std::printf("  peak memory    %8.1f MB (ru_maxrss), %.0f MB at start: %.2f KB/particle\n", peak, baseline,
              1024.0 * (peak - baseline) / n);
  return 0;
}

/// The part of the timed phases spent in the factorisation and the solve (serial in UMFPACK and KLU;
/// the other phases are OpenMP loops).
double luShare(const TimingBreakdown& timing) {
  double serial = 0.0;
  for (std::size_t k = 0; k < timing.names().size(); ++k)
    if (timing.names()[k] == "factorisation" || timing.names()[k] == "solve") serial += timing.seconds()[k];
  return timing.total() > 0.0 ? serial / timing.total() : 0.0;
}

/// One size of the scaling mode, without output.
RunResult timedRun(double targetParticles, int steps, const std::string& solverWord,
                   const std::string& basis) {
  RunResult r;
  r.baselineMB = peakMemoryMB();
  const double dx = std::sqrt(tankLength * tankDepth / targetParticles);
  const double dt = dx / scalingSpeed;
  const double setupStart = wallClockSeconds();
  method::FluidSolver solver(humpTank(scalingLength(), scalingDepth, dx), dx, makeConfig(solverWord, basis));
  solver.solveStep(0.0, dt);  // warm-up: symbolic analysis, buffers reach their size
  solver.timing().reset();
  const int warmUpFactorisations = solver.lastStep().solve.factorisations;
  r.setupSeconds = wallClockSeconds() - setupStart;
  const double start = wallClockSeconds(), cpuStart = cpuSeconds();
  for (int s = 1; s <= steps; ++s) {
    solver.solveStep(s * dt, dt);
    r.iterations += solver.lastStep().solve.iterations;
  }
  r.iterations /= steps;
  r.factorisations = solver.lastStep().solve.factorisations - warmUpFactorisations;
  r.stepSeconds = (wallClockSeconds() - start) / steps;
  r.stepCpuSeconds = (cpuSeconds() - cpuStart) / steps;
  r.serialShare = luShare(solver.timing());
  r.particles = solver.particleCount();
  r.steps = steps;
  r.peakMB = peakMemoryMB();
  return r;
}

std::vector<double> parseSizes(const std::string& text) {
  std::vector<double> sizes;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(value >= 100.0)) {
      std::fprintf(stderr, "caseBenchmark: '%s' is not a particle count >= 100 in -scaling %s\n",
                   item.c_str(), text.c_str());
      std::exit(1);
    }
    sizes.push_back(value);
  }
  return sizes;
}

/// Runs one size in a forked child (its own peak memory); the result comes back through a pipe.
bool runInChild(double target, int steps, const std::string& solverWord, const std::string& basis,
                RunResult& result) {
  int fds[2];
  if (::pipe(fds) != 0) return false;
  std::fflush(stdout);
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    ::close(fds[0]);
    try {
      const RunResult r = timedRun(target, steps, solverWord, basis);
      const bool ok = ::write(fds[1], &r, sizeof r) == static_cast<ssize_t>(sizeof r);
      ::_exit(ok ? 0 : 1);
    } catch (const std::exception& error) {
      std::printf("%10.0f  failed after %.1f MB peak: %s\n", target, peakMemoryMB(), error.what());
      std::fflush(stdout);
      ::_exit(1);
    }
  }
  ::close(fds[1]);
  const bool got = ::read(fds[0], &result, sizeof result) == static_cast<ssize_t>(sizeof result);
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return got && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/// Slope of log(y) against log(x) by least squares.
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

int scalingMode(const std::vector<double>& sizes, int steps, const std::string& solverWord,
                const std::string& basis) {
  std::printf(
      "caseBenchmark -scaling: hump tank %g m x %g m, dt = dx / (%g m/s), %d timed steps after one warm-up, "
      "%s, %s basis, "
      "%d thread(s), no output\n",
      scalingLength(), scalingDepth, scalingSpeed, steps, solverWord.c_str(), basis.c_str(), threadCount());
  std::printf("%10s %9s %10s %12s %12s %12s %9s %7s %7s %10s %12s\n", "particles", "dx [m]", "setup [s]",
              "step [s]", "us/p-step", "cpu us/p-s", "LU share", "iters", "LUs", "peak [MB]", "KB/particle");
  std::vector<double> counts, stepTimes;
  for (double target : sizes) {
    RunResult r;
    if (!runInChild(target, steps, solverWord, basis, r)) {
      std::printf("%10.0f  failed (an error above, or killed: out of memory?); stopping\n", target);
      break;
    }
    const double n = static_cast<double>(r.particles);
    std::printf("%10zu %9.5f %10.2f %12.4f %12.3f %12.3f %9.3f %7.1f %7d %10.1f %12.3f\n", r.particles,
                std::sqrt(tankLength * tankDepth / target), r.setupSeconds, r.stepSeconds,
                1e6 * r.stepSeconds / n, 1e6 * r.stepCpuSeconds / n, r.serialShare, r.iterations,
                r.factorisations, r.peakMB, 1024.0 * (r.peakMB - r.baselineMB) / n);
    std::fflush(stdout);
    counts.push_back(n);
    stepTimes.push_back(r.stepSeconds);
  }
  if (counts.size() >= 2) {
    const double p = logLogSlope(counts, stepTimes);
    std::printf("growth exponent of the step time, t_step ~ N^p: p = %.3f (us/particle-step ~ N^%.3f)\n", p,
                p - 1.0);
    for (std::size_t i = 1; i < counts.size(); ++i)
      std::printf("  %.0f -> %.0f particles: p = %.3f\n", counts[i - 1], counts[i],
                  std::log(stepTimes[i] / stepTimes[i - 1]) / std::log(counts[i] / counts[i - 1]));
  }
  return counts.empty() ? 1 : 0;
}

void printUsage() {
  std::printf(
      "Usage: caseBenchmark [steps=20] [solver=UMFPACK|KLU|BiCGSTAB|GMRES|BoomerAMG|BiCGSTAB/BoomerAMG] "
      "[spacing=0.05] "
      "[basis=linear|quadratic] [reuseFactorisation=0]\n"
      "       caseBenchmark -scaling N1,N2,... [steps=3] [solver] [basis] [reuseFactorisation=0] [depth=1]\n"
      "reuseFactorisation N > 0 (UMFPACK, KLU): an LU preconditions GMRES for up to N later steps\n"
      "(MLPGR_REUSE_ITERATIONS sets reuseIterations, default 5; MLPGR_AMG_SMOOTHER BoomerAMG's smoother:\n"
      "GaussSeidel, symGaussSeidel). BiCGSTAB/BoomerAMG: BoomerAMG with krylovSolver BiCGSTAB (BoomerAMG\n"
      "alone: GMRES).\n"
      "Prints microseconds per particle-step with the breakdown and the peak memory; -scaling runs the\n"
      "tank at about N1, N2, ... particles (each in a child process, no output) and fits the growth\n"
      "exponent of the step time; depth [m] makes the tank that deep and 40 m^2 / depth long (the same\n"
      "particle count, another depth in particles). Threads: OMP_NUM_THREADS.\n");
}

/// Stops with a message naming argument `index` (`name`), its word and what was expected, and the usage.
[[noreturn]] void rejectArgument(char** argv, int index, const char* name, const std::string& expected) {
  std::fprintf(stderr, "caseBenchmark: argument %d (%s) is '%s'; expected %s\n", index, name, argv[index],
               expected.c_str());
  printUsage();
  std::exit(1);
}

/// argv[index] as a whole number >= minimum, or `fallback` when absent.
int integerArgument(int argc, char** argv, int index, const char* name, int minimum, int fallback) {
  if (index >= argc) return fallback;
  char* end = nullptr;
  const long value = std::strtol(argv[index], &end, 10);
  if (end == argv[index] || *end != '\0' || value < minimum || value > 1000000000L)
    rejectArgument(argv, index, name, "a whole number >= " + std::to_string(minimum));
  return static_cast<int>(value);
}

/// argv[index] as a positive real number, or `fallback` when absent.
double positiveArgument(int argc, char** argv, int index, const char* name, double fallback) {
  if (index >= argc) return fallback;
  char* end = nullptr;
  const double value = std::strtod(argv[index], &end);
  if (end == argv[index] || *end != '\0' || !(value > 0.0) || !std::isfinite(value))
    rejectArgument(argv, index, name, "a positive number");
  return value;
}

int run(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (first == "-h" || first == "-help" || first == "--help") {
    printUsage();
    return 0;
  }
  if (first == "-scaling" || first == "--scaling") {
    if (argc < 3) {
      printUsage();
      return 1;
    }
    const std::vector<double> sizes = parseSizes(argv[2]);
    const int steps = integerArgument(argc, argv, 3, "steps", 1, 3);
    reuseFactorisation = integerArgument(argc, argv, 6, "reuseFactorisation", 0, 0);
    scalingDepth = positiveArgument(argc, argv, 7, "depth", tankDepth);
    if (scalingLength() < 4.0 * scalingDepth)
      rejectArgument(argv, 7, "depth", "a depth [m] with the tank (40 m^2 / depth long) at least 4 depths long");
    return scalingMode(sizes, steps, argc > 4 ? argv[4] : "UMFPACK", argc > 5 ? argv[5] : "linear");
  }
  const int steps = integerArgument(argc, argv, 1, "steps", 1, 20);
  const std::string solverWord = argc > 2 ? argv[2] : "UMFPACK";
  const double dx = positiveArgument(argc, argv, 3, "spacing", 0.05);
  const std::string basis = argc > 4 ? argv[4] : "linear";
  reuseFactorisation = integerArgument(argc, argv, 5, "reuseFactorisation", 0, 0);
  return breakdownMode(steps, solverWord, dx, basis);
}
}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const mlpgr::InputError& error) {
    std::fprintf(stderr, "caseBenchmark: %s\n", error.what());
    printUsage();
    return 1;
  } catch (const std::exception& error) {  // a solve that fails (NumericalError), a file not written
    std::fprintf(stderr, "caseBenchmark: the run stopped: %s\n", error.what());
    return 1;
  }
}
