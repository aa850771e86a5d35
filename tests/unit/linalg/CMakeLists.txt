mlpgr_test(linalgTests
  SOURCES LinearSolverTest.cpp
  DEPENDS mlpgr::linalg
  LABEL unit)
