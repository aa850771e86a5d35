#pragma once
// Number of threads the OpenMP loops use (1 in a build without OpenMP), and a scope that runs
// single-threaded.

namespace mlpgr {

int threadCount();

/// Sets the number of threads of the calling thread's later OpenMP regions (at least 1; ignored in a
/// build without OpenMP) and returns the previous number.
int setThreadCount(int count);

/// While alive, OpenMP (and an OpenMP-built BLAS such as Debian's libopenblas0-openmp, which sizes its
/// teams from omp_get_max_threads()) runs on one thread; the previous count is restored on exit.
/// Used around UMFPACK and KLU: their dense frontal blocks are too small for a threaded BLAS to pay
/// (2 threads made the factorisation of the 16,841-particle benchmark 20 % slower than 1).
class SingleThreadedScope {
 public:
  SingleThreadedScope();
  ~SingleThreadedScope();
  SingleThreadedScope(const SingleThreadedScope&) = delete;
  SingleThreadedScope& operator=(const SingleThreadedScope&) = delete;

 private:
  int previous_;
};

}  // namespace mlpgr
