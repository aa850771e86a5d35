set(_omp)
if(MLPGR_OPENMP)
  set(_omp OpenMP::OpenMP_CXX)
endif()
mlpgr_library(particles
  SOURCES ParticleSet.cpp ParticleFile.cpp CellList.cpp FreeSurface.cpp
  DEPENDS mlpgr::core mlpgr::vtkio ${_omp})
