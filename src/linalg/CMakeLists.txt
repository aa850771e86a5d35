mlpgr_library(linalg
  SOURCES LinearSolver.cpp DirectSolvers.cpp KrylovSolvers.cpp
  DEPENDS mlpgr::core Eigen3::Eigen
  PRIVATE_DEPENDS SuiteSparse::UMFPACK SuiteSparse::KLU)
