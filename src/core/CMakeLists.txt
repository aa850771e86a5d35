mlpgr_library(core
  SOURCES AtomicFile.cpp Log.cpp Timer.cpp
  DEPENDS Eigen3::Eigen)
