mlpgr_library(fsi
  SOURCES FsiSolver.cpp
  DEPENDS mlpgr::mlpgr mlpgr::waves mlpgr::solvers)
