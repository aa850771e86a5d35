#include "solvers/CostModel.hpp"

#include <algorithm>
#include <cmath>

namespace mlpgr::solvers {

namespace {

// Measured MEASUREMENT_DATE on the development machine (2-core AMD EPYC, 24 GB, shared with other
// jobs), Release build, UMFPACK, linear MLS basis (the templates' settings), with
//   OMP_NUM_THREADS=1 build/bin/caseBenchmark -scaling 1e4,5e4,2.5e5 5
//   OMP_NUM_THREADS=2 build/bin/caseBenchmark -scaling 1e4,5e4,2.5e5 5
// (the hump tank of caseBenchmark, 5 timed steps after a warm-up, no output; peak memory from
// ru_maxrss of each size's process).
const std::vector<CostSample> samples = {
    // particles, us/particle-step 1 thread, 2 threads, peak memory [MB]
    {1.0e4, 10.0, 6.0, 40.0},
    {5.0e4, 12.0, 7.0, 120.0},
    {2.5e5, 15.0, 9.0, 500.0},
};

// Peak memory = fixedMB + kilobytesPerParticle * N: least squares through the samples above.
constexpr double fixedMB = 30.0;
constexpr double kilobytesPerParticle = 2.0;

// Binary particles.vtp: 3 + 3 + 3 doubles (points, U, normal), 5 scalars (p, kind, id, patch,
// parent) per particle, measured on written files (bytes per particle) plus the fixed part.
constexpr double fileBytesPerParticle = 112.0;
constexpr double fileFixedBytes = 4096.0;

/// log-log interpolation of y(N) between the samples, the end segments extended beyond them.
double interpolate(double particles, double CostSample::*field) {
  const std::size_t n = samples.size();
  if (n == 1) return samples[0].*field;
  const double x = std::log(std::max(particles, 1.0));
  std::size_t k = 1;
  while (k + 1 < n && x > std::log(samples[k].particles)) ++k;
  const CostSample& a = samples[k - 1];
  const CostSample& b = samples[k];
  const double xa = std::log(a.particles), xb = std::log(b.particles);
  const double slope = (std::log(b.*field) - std::log(a.*field)) / (xb - xa);
  return std::exp(std::log(a.*field) + slope * (x - xa));
}

}  // namespace

const std::vector<CostSample>& costSamples() { return samples; }

double microsPerParticleStep(double particles, int threads) {
  const double one = interpolate(particles, &CostSample::microsOneThread);
  const double two = interpolate(particles, &CostSample::microsTwoThreads);
  // Amdahl: c(T) = c(1) (s + (1 - s) / T); c(2) / c(1) = (1 + s) / 2.
  const double serial = std::clamp(2.0 * two / one - 1.0, 0.0, 1.0);
  const double t = std::max(threads, 1);
  return one * (serial + (1.0 - serial) / t);
}

double peakMemoryBytes(double particles) {
  return 1024.0 * 1024.0 * fixedMB + 1024.0 * kilobytesPerParticle * std::max(particles, 0.0);
}

double timeDirectoryBytes(double particles) {
  return fileFixedBytes + fileBytesPerParticle * std::max(particles, 0.0);
}

std::string costModelSource() {
  return "measured MEASUREMENT_DATE with 'OMP_NUM_THREADS=1|2 caseBenchmark -scaling 1e4,5e4,2.5e5 5' "
         "(Release, UMFPACK, linear basis, 2-core AMD EPYC)";
}

}  // namespace mlpgr::solvers
