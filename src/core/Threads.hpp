#pragma once
// Number of threads the OpenMP loops use (1 in a build without OpenMP).

namespace mlpgr {

int threadCount();

}  // namespace mlpgr
