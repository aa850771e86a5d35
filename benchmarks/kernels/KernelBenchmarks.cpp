// Google Benchmark kernels of the IMLPG_R fluid step on a tank of still water with N fluid
// particles (N = 1e3, 1e4, 1e5; tests/support/TankParticles.hpp, dx = 0.05 m, 4:1 wide): the cell
// list and neighbour list builds, the MLS shape functions of the inner rows (at each particle and K
// points of its Rankine circle, candidates gathered once), the pressure equation assembly, the
// factorisation and the solve (UMFPACK, KLU, BiCGSTAB), the SFDI pressure gradient and the IMLPG_R
// velocity interpolation. The set-up follows
// FluidSolver (src/mlpgr/FluidSolver.cpp): the default FluidConfig (linear MLS basis), neighbours within 1.05
// x the largest support, wet boundary particles and the free surface marked before assembly. The counter
// "per_particle" is the wall time per particle [s] of one kernel call; threads: OMP_NUM_THREADS. Prints
// figures; asserts nothing.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "linalg/LinearSolver.hpp"
#include "mlpgr/FluidConfig.hpp"
#include "mlpgr/MlsShapeFunctions.hpp"
#include "mlpgr/PressureEquation.hpp"
#include "mlpgr/SfdiGradient.hpp"
#include "mlpgr/VelocityInterpolation.hpp"
#include "particles/CellList.hpp"
#include "particles/FreeSurface.hpp"
#include "support/TankParticles.hpp"

namespace {

using namespace mlpgr;

constexpr double spacing = 0.05;  // dx [m]
constexpr double dt = 0.01;       // [s]

/// A still tank of about `fluidParticles` fluid particles, four times as wide as deep, with the
/// neighbours, wet flags, surface flags and hydrostatic pressure of the start of a step.
struct TankStep {
  explicit TankStep(std::int64_t fluidParticles) {
    const double columns = std::sqrt(4.0 * static_cast<double>(fluidParticles));
    const double width = std::round(columns + 1.0) * spacing, depth = std::round(columns / 4.0) * spacing;
    set = testsupport::stillTank(width, depth, spacing, 3);
    radius = neighbourRadius(config.schemes) * spacing;
    cells.build(set.position, radius);
    neighbours.build(cells, radius);
    particles::markActive(set, set.position, neighbours, spacing, config.schemes.wetRadius, active);
    particles::FreeSurfaceDetector(config.schemes.freeSurface)
        .identify(set, set.position, neighbours, spacing, active.data());
    uStar.assign(set.size(), Vec2::Zero());
    boundaryVelocity.assign(set.size(), Vec2::Zero());
    for (std::size_t i = 0; i < set.size(); ++i) {
      if (particles::isFluid(set.kind[i])) uStar[i] = dt * config.physical.g;  // the predictor of still water
      set.pressure[i] = config.physical.rho * 9.81 * std::max(0.0, depth - set.position[i].y());
    }
  }

  /// FluidSolver::neighbourRadius() / dx: the largest support with a 5 % margin.
  static double neighbourRadius(const method::SchemeSettings& s) {
    return 1.05 * std::max({s.mlsSupport + s.rankineRadius, s.gradientSupport, s.interpolationSupport,
                            s.freeSurface.radius, s.freeSurface.scanRadius});
  }

  method::PressureEquationSettings equationSettings() const {
    method::PressureEquationSettings pe;
    pe.basis = config.schemes.basis;
    pe.circlePoints = config.schemes.circlePoints;
    pe.rankineRadius = config.schemes.rankineRadius;
    pe.mlsSupport = config.schemes.mlsSupport;
    pe.rho = config.physical.rho;
    return pe;
  }

  void assemble(method::PressureEquation& equation) const {
    equation.assemble(set, set.position, uStar, boundaryVelocity, neighbours, active, spacing, dt);
  }

  method::FluidConfig config;
  particles::ParticleSet set;
  double radius = 0.0;
  particles::CellList cells;
  particles::NeighbourList neighbours;
  std::vector<std::uint8_t> active;
  std::vector<Vec2> uStar, boundaryVelocity;
};

/// One tank per size, built once for all the kernels.
const TankStep& tank(std::int64_t fluidParticles) {
  static std::map<std::int64_t, std::unique_ptr<TankStep>> tanks;
  auto& entry = tanks[fluidParticles];
  if (!entry) entry = std::make_unique<TankStep>(fluidParticles);
  return *entry;
}

/// Labels the run with the particle count and reports the time per particle.
void perParticle(benchmark::State& state, std::size_t particles) {
  state.counters["particles"] = static_cast<double>(particles);
  state.counters["per_particle"] =
      benchmark::Counter(static_cast<double>(particles),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_CellListBuild(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  particles::CellList cells;
  for (auto _ : state) {
    cells.build(t.set.position, t.radius);
    benchmark::ClobberMemory();
  }
  perParticle(state, t.set.size());
}

void BM_NeighbourListBuild(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  particles::NeighbourList neighbours;
  for (auto _ : state) {
    neighbours.build(t.cells, t.radius);
    benchmark::DoNotOptimize(neighbours.totalPairs());
  }
  perParticle(state, t.set.size());
  state.counters["neighbours"] =
      static_cast<double>(t.neighbours.totalPairs()) / static_cast<double>(t.set.size());
}

/// The MLS evaluations of the inner rows (PressureEquation::innerRow): at every active particle and
/// at the K points x_i + R e_k of its Rankine circle, from candidates gathered once per particle.
void BM_MlsInnerRowEvaluations(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  const method::PressureEquationSettings pe = t.equationSettings();
  const method::MlsShapeFunctions mls(pe.basis);
  const double rw = pe.mlsSupport * spacing, radius = pe.rankineRadius * spacing;
  std::vector<Vec2> circle;
  for (int k = 0; k < pe.circlePoints; ++k)
    circle.emplace_back(std::cos(2.0 * pi * k / pe.circlePoints), std::sin(2.0 * pi * k / pe.circlePoints));
  method::MlsCandidates candidates;
  method::MlsResult result;
  for (auto _ : state) {
    double sum = 0.0;
    for (std::size_t i = 0; i < t.set.size(); ++i) {
      if (!t.active[i]) continue;
      method::MlsShapeFunctions::gather(t.set.position[i], t.neighbours.begin(i), t.neighbours.end(i),
                                        t.set.position, candidates, t.active.data());
      mls.evaluate(candidates, Vec2::Zero(), rw, false, result);
      sum += result.phi.empty() ? 0.0 : result.phi[0];
      for (const Vec2& e : circle) {
        mls.evaluate(candidates, radius * e, rw, false, result);
        sum += result.phi.empty() ? 0.0 : result.phi[0];
      }
    }
    benchmark::DoNotOptimize(sum);
  }
  perParticle(state, t.set.size());
}

void BM_PressureAssemble(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  method::PressureEquation equation(t.equationSettings());
  for (auto _ : state) {
    t.assemble(equation);
    benchmark::DoNotOptimize(equation.rhs().data());
  }
  perParticle(state, t.set.size());
  state.counters["nnz_per_row"] =
      static_cast<double>(equation.matrix().nonZeros()) / static_cast<double>(equation.matrix().rows());
}

/// The IMLPG_R velocity interpolation of every inner particle (FluidSolver::interpolateVelocities):
/// data sites a quarter spacing off the particles, the targets another quarter off, a sheared
/// velocity field; the paper's smoothed estimate (Eq. 23) with its SFDI gradient.
void BM_VelocityInterpolation(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  const method::VelocityInterpolation interpolation(t.config.schemes.interpolationSupport * spacing,
                                                    t.config.schemes.interpolationAlpha);
  const std::size_t n = t.set.size();
  std::vector<Vec2> sites(n), targets(n), velocity(n), result(n, Vec2::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& r = t.set.position[i];
    sites[i] = r + Vec2(0.25 * spacing * std::sin(7.0 * r.y()), 0.25 * spacing * std::cos(5.0 * r.x()));
    targets[i] = sites[i] + Vec2(0.25 * spacing, -0.1 * spacing);
    velocity[i] = Vec2(0.3 * r.y() + 0.1 * std::sin(r.x()), -0.05 * r.x());
  }
  const auto all = [](std::size_t) { return true; };
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i)
      if (t.set.kind[i] == particles::Kind::Inner)
        result[i] = interpolation.interpolate(targets[i], i, t.neighbours.begin(i), t.neighbours.end(i),
                                              sites, velocity, all);
    benchmark::DoNotOptimize(result.data());
  }
  perParticle(state, n);
}

linalg::LinearSolverConfig solverConfig(std::int64_t kind) {
  linalg::LinearSolverConfig c;
  c.kind = static_cast<linalg::SolverKind>(kind);
  return c;
}

/// compute(): UMFPACK and KLU reuse the symbolic analysis of an unchanged pattern (as here after
/// the first call), BiCGSTAB builds its ILUT preconditioner.
void BM_PressureFactorise(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  method::PressureEquation equation(t.equationSettings());
  t.assemble(equation);
  auto solver = linalg::makeLinearSolver(solverConfig(state.range(1)));
  state.SetLabel(solver->name());
  for (auto _ : state) solver->compute(equation.matrix());
  perParticle(state, t.set.size());
}

/// solve() with the factorisation of one compute(), from a zero initial guess.
void BM_PressureSolve(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  method::PressureEquation equation(t.equationSettings());
  t.assemble(equation);
  auto solver = linalg::makeLinearSolver(solverConfig(state.range(1)));
  solver->compute(equation.matrix());
  state.SetLabel(solver->name());
  linalg::Vector x;
  linalg::SolveStats stats;
  for (auto _ : state) {
    x.setZero(equation.rhs().size());
    stats = solver->solve(equation.rhs(), x);
    benchmark::DoNotOptimize(x.data());
  }
  perParticle(state, t.set.size());
  state.counters["iterations"] = stats.iterations;
  state.counters["residual"] = stats.relativeResidual;
}

/// The SFDI pressure gradient of every non-dummy particle (the correction step's stencil).
void BM_SfdiGradient(benchmark::State& state) {
  const TankStep& t = tank(state.range(0));
  const method::SfdiGradient sfdi(t.config.schemes.gradientSupport * spacing);
  const std::uint8_t* active = t.active.data();
  const auto activeOnly = [active](std::size_t j) { return active[j] != 0; };
  std::vector<Vec2> gradients(t.set.size(), Vec2::Zero());
  for (auto _ : state) {
    for (std::size_t i = 0; i < t.set.size(); ++i) {
      Vec2 mpg;
      sfdi.gradient(t.set.position[i], t.set.pressure[i], t.neighbours.begin(i), t.neighbours.end(i),
                    t.set.position, t.set.pressure, activeOnly, gradients[i], &mpg);
    }
    benchmark::DoNotOptimize(gradients.data());
  }
  perParticle(state, t.set.size());
}

constexpr std::int64_t umfpack = static_cast<std::int64_t>(linalg::SolverKind::UmfPack);
constexpr std::int64_t klu = static_cast<std::int64_t>(linalg::SolverKind::Klu);
constexpr std::int64_t bicgstab = static_cast<std::int64_t>(linalg::SolverKind::BiCgStab);

void sizes(benchmark::internal::Benchmark* b) {
  for (std::int64_t n : {1000, 10000, 100000}) b->Arg(n);
  b->ArgName("N")->Unit(benchmark::kMillisecond);
}

void sizesAndSolvers(benchmark::internal::Benchmark* b) {
  for (std::int64_t kind : {umfpack, klu, bicgstab})
    for (std::int64_t n : {1000, 10000, 100000}) b->Args({n, kind});
  b->ArgNames({"N", "solver"})->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_CellListBuild)->Apply(sizes);
BENCHMARK(BM_NeighbourListBuild)->Apply(sizes);
BENCHMARK(BM_MlsInnerRowEvaluations)->Apply(sizes);
BENCHMARK(BM_PressureAssemble)->Apply(sizes);
BENCHMARK(BM_PressureFactorise)->Apply(sizesAndSolvers);
BENCHMARK(BM_PressureSolve)->Apply(sizesAndSolvers);
BENCHMARK(BM_SfdiGradient)->Apply(sizes);
BENCHMARK(BM_VelocityInterpolation)->Apply(sizes);

}  // namespace

BENCHMARK_MAIN();
