mlpgr_executable(mlpgrProbes SOURCES main.cpp DEPENDS mlpgr::solvers)
