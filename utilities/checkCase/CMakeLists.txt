# checkCase reads the case with the FSI module, as the solver does.
mlpgr_executable(checkCase SOURCES main.cpp DEPENDS mlpgr::solvers mlpgr::fsi)
