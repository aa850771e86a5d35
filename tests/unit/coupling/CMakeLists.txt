mlpgr_test(couplingTests
  SOURCES LinearFixedPointTest.cpp AddedMassTest.cpp CouplingLoopTest.cpp
  DEPENDS mlpgr::coupling
  LABEL unit)
