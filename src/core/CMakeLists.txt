mlpgr_library(core
  SOURCES AtomicFile.cpp Log.cpp Threads.cpp Timer.cpp
  DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS mlpgr::openmp)
