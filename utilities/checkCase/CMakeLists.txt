# checkCase reads the case with the fluid module, as the solver does.
mlpgr_executable(checkCase SOURCES main.cpp DEPENDS mlpgr::solvers mlpgr::mlpgr)
