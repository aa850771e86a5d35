set(_omp)
if(MLPGR_OPENMP)
  set(_omp OpenMP::OpenMP_CXX)
endif()
mlpgr_library(mlpgr
  SOURCES MlsShapeFunctions.cpp PressureEquation.cpp FluidConfig.cpp FluidSolver.cpp
  DEPENDS mlpgr::particles mlpgr::linalg mlpgr::dictionary mlpgr::vtkio ${_omp})
