#include "core/Threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mlpgr {

int threadCount() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

int setThreadCount(int count) {
  const int previous = threadCount();
#ifdef _OPENMP
  omp_set_num_threads(count < 1 ? 1 : count);
#else
  (void)count;
#endif
  return previous;
}

SingleThreadedScope::SingleThreadedScope() : previous_(setThreadCount(1)) {}

SingleThreadedScope::~SingleThreadedScope() { setThreadCount(previous_); }

}  // namespace mlpgr
