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

}  // namespace mlpgr
