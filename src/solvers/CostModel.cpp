#include "solvers/CostModel.hpp"

#include <algorithm>
#include <cmath>

namespace mlpgr::solvers {

namespace {

// Measured 2026-12-12 on the development machine (2 vCPU AMD EPYC, 24 GB, shared with other jobs:
// load average 3-13), Release build, UMFPACK, linear MLS basis (the templates' settings), with
//   OMP_NUM_THREADS=1 build/bin/caseBenchmark -scaling 1e3,3e3,1e4 5
//   OMP_NUM_THREADS=1 build/bin/caseBenchmark -scaling 1e4,3e4,1e5,2.5e5 3
//   OMP_NUM_THREADS=1 build/bin/caseBenchmark -scaling 1e6 2
// (the hump tank of caseBenchmark, 40 m x 1 m, dt = dx / (5 m/s), timed steps after a warm-up, no
// output). us/particle-step is the CPU time of the 1-thread process (steadier than the wall time on
// the shared machine); the LU share is the factorisation and solve part of the step; KB/particle is
// the peak resident memory (ru_maxrss) of the size's own process above its start, per particle.
const std::vector<CostSample> directSamples = {
    // particles, us/particle-step (1 thread), LU share, KB/particle
    {1212, 7.888, 0.271, 3.726},     {3478, 8.700, 0.321, 3.244},    {10777, 14.843, 0.505, 2.823},
    {30716, 19.188, 0.624, 3.386},   {102101, 23.155, 0.673, 3.058}, {253120, 38.065, 0.822, 3.885},
    {1005992, 55.832, 0.873, 3.288},
};

// `pressureSolver BoomerAMG` (hypre GMRES(50) + BoomerAMG), measured 2026-12-13 the same way with
//   OMP_NUM_THREADS=1 build/bin/caseBenchmark -scaling 1e4,3e4,1e5,2.5e5 3 BoomerAMG
//   OMP_NUM_THREADS=1 build/bin/caseBenchmark -scaling 1e6 2 BoomerAMG
// (benchmarks/README.md, "Algebraic multigrid"); the share is the AMG set-up and the iterations.
const std::vector<CostSample> multigridSamples = {
    // particles, us/particle-step (1 thread), solver share, KB/particle
    {10777, 9.2, 0.36, 3.68},   {30716, 10.6, 0.42, 2.68},   {102101, 10.0, 0.36, 2.36},
    {253120, 11.8, 0.44, 2.28}, {1005992, 10.7, 0.38, 2.16},
};

const std::vector<CostSample>& samplesOf(CostTable table) {
  return table == CostTable::Multigrid ? multigridSamples : directSamples;
}

// The fixed part of the peak memory of mlpgrFsiFoam: libraries, dictionaries, the VTK writer
// (measured: 17 MB for -help, 24.1 MB for the 1081-particle damBreak template) [MB].
constexpr double fixedMB = 20.0;

// A time directory: binary particles.vtp (points, U, normal, p, kind, id, patch, parent) and
// uniform/time; measured 150,967 bytes for the 1081 particles of damBreak.
constexpr double fileBytesPerParticle = 136.0;
constexpr double fileFixedBytes = 4096.0;

/// The segment of the samples around x = log N: index k with samples k-1 and k (1 <= k < size).
std::size_t segment(const std::vector<CostSample>& samples, double logN) {
  std::size_t k = 1;
  while (k + 1 < samples.size() && logN > std::log(samples[k].particles)) ++k;
  return k;
}

/// y(N) interpolated linearly in (log N, log y) between the samples.
double logLog(const std::vector<CostSample>& samples, double particles, double CostSample::*field) {
  const double x = std::log(particles);
  const std::size_t k = segment(samples, x);
  const CostSample& a = samples[k - 1];
  const CostSample& b = samples[k];
  const double xa = std::log(a.particles), xb = std::log(b.particles);
  const double slope = (std::log(b.*field) - std::log(a.*field)) / (xb - xa);
  return std::exp(std::log(a.*field) + slope * (x - xa));
}

/// y(N) interpolated linearly in log N between the samples, constant beyond them.
double logLinear(const std::vector<CostSample>& samples, double particles, double CostSample::*field) {
  const double x = std::clamp(std::log(particles), std::log(samples.front().particles),
                              std::log(samples.back().particles));
  const std::size_t k = segment(samples, x);
  const CostSample& a = samples[k - 1];
  const CostSample& b = samples[k];
  const double t = (x - std::log(a.particles)) / (std::log(b.particles) - std::log(a.particles));
  return a.*field + t * (b.*field - a.*field);
}

}  // namespace

const std::vector<CostSample>& costSamples(CostTable table) { return samplesOf(table); }

double microsPerParticleStep(double particles, int threads, CostTable table) {
  const std::vector<CostSample>& samples = samplesOf(table);
  const double n = std::max(particles, samples.front().particles);
  const double one = logLog(samples, n, &CostSample::microsOneThread);
  const double serial = std::clamp(logLinear(samples, n, &CostSample::luShare), 0.0, 1.0);
  return one * (serial + (1.0 - serial) / std::max(threads, 1));
}

double peakMemoryBytes(double particles, CostTable table) {
  const double n = std::max(particles, 0.0);
  const double kilobytes =
      n > 0.0 ? logLinear(samplesOf(table), n, &CostSample::kilobytesPerParticle) * n : 0.0;
  return 1024.0 * 1024.0 * fixedMB + 1024.0 * kilobytes;
}

double timeDirectoryBytes(double particles) {
  return fileFixedBytes + fileBytesPerParticle * std::max(particles, 0.0);
}

std::string costModelSource(CostTable table) {
  if (table == CostTable::Multigrid)
    return "measured 2026-12-13 with 'OMP_NUM_THREADS=1 caseBenchmark -scaling 1e4,...,1e6 3 BoomerAMG' "
           "(Release, linear basis, 40 m x 1 m tank, 2-vCPU AMD EPYC); "
           "threads > 1: Amdahl's law, the solver share serial";
  return "measured 2026-12-12 with 'OMP_NUM_THREADS=1 caseBenchmark -scaling 1e3,...,1e6' (Release, UMFPACK, "
         "linear basis, 40 m x 1 m tank, 2-vCPU AMD EPYC; used for KLU and the ILUT Krylov solvers too); "
         "threads > 1: Amdahl's law, the LU share serial";
}

}  // namespace mlpgr::solvers
