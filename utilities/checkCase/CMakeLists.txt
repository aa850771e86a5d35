# checkCase reads the case with the fluid module, so it links once mlpgr::mlpgr exists.
if(TARGET mlpgr::mlpgr)
  mlpgr_executable(checkCase SOURCES main.cpp DEPENDS mlpgr::solvers mlpgr::mlpgr)
endif()
