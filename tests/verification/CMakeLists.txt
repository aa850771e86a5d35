mlpgr_test(pressureManufacturedTests SOURCES PressureManufacturedTest.cpp DEPENDS mlpgr::mlpgr LABEL verification)
mlpgr_test(hydrostaticTests SOURCES HydrostaticTest.cpp DEPENDS mlpgr::mlpgr LABEL verification)
