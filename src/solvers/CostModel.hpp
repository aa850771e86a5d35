#pragma once
// The measured cost model behind `mlpgrFsiFoam -dryRun`: wall time per particle-step [us] of the
// IMLPG_R fluid step as a function of the particle count N and the thread count, the peak resident
// memory [bytes] and the size of one written time directory [bytes] as functions of N. The
// constants (CostModel.cpp) were measured on the development machine with the command recorded
// there; other machines, solvers than UMFPACK and the quadratic basis differ.
#include <string>
#include <vector>

namespace mlpgr::solvers {

/// One measured size of the model: us/particle-step with 1 and 2 threads, peak memory [MB].
struct CostSample {
  double particles = 0.0;
  double microsOneThread = 0.0;
  double microsTwoThreads = 0.0;
  double peakMB = 0.0;
};

/// The measured samples, in increasing particle count.
const std::vector<CostSample>& costSamples();

/// Wall time per particle-step [us] for `particles` particles on `threads` threads: log-log
/// interpolation in N between the samples (the end slopes beyond them) and Amdahl's law in the
/// thread count, with the serial fraction from the 1- and 2-thread figures.
double microsPerParticleStep(double particles, int threads);

/// Peak resident memory of a run [bytes]: a fixed part plus a linear cost per particle.
double peakMemoryBytes(double particles);

/// Size of one time directory (binary particles.vtp and uniform/time) [bytes].
double timeDirectoryBytes(double particles);

/// Where the constants come from: the command, the machine and the date (for the dry-run report).
std::string costModelSource();

}  // namespace mlpgr::solvers
