# Partitioned fluid-structure coupling (NSCP iteration); sees the participants only through vectors.
mlpgr_library(coupling
  SOURCES CouplingConfig.cpp Relaxation.cpp CouplingLoop.cpp
  DEPENDS mlpgr::core mlpgr::dictionary Eigen3::Eigen)
