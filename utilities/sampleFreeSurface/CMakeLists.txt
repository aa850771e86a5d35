mlpgr_executable(sampleFreeSurface SOURCES main.cpp DEPENDS mlpgr::solvers)
