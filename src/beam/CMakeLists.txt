# Euler-Bernoulli beam finite elements for elastic plates (METHOD.md Sec. 9): no fluid code here.
mlpgr_library(beam
  SOURCES BeamLine.cpp BeamModel.cpp DofMap.cpp HhtIntegrator.cpp BeamConfig.cpp CorotationalBeam.cpp
          StillWaterStatics.cpp
  DEPENDS mlpgr::core mlpgr::dictionary Eigen3::Eigen)
