mlpgr_executable(mlpgrFsiFoam SOURCES main.cpp DEPENDS mlpgr::solvers mlpgr::fsi)
