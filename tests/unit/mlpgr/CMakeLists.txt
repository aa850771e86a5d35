mlpgr_test(mlpgrTests SOURCES MlsAndSfdiTest.cpp FluidSolverFailureTest.cpp DEPENDS mlpgr::mlpgr LABEL unit)
