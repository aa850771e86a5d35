# The solver links only once the physics module (mlpgr::mlpgr) exists.
if(TARGET mlpgr::mlpgr)
  mlpgr_executable(mlpgrFsiFoam SOURCES main.cpp DEPENDS mlpgr::solvers mlpgr::mlpgr)
endif()
