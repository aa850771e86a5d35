mlpgr_library(solvers
  SOURCES Application.cpp CaseSetup.cpp FunctionObject.cpp RunLoop.cpp RunStatistics.cpp
  DEPENDS mlpgr::casedir
  PRIVATE_DEPENDS Boost::program_options)
target_compile_definitions(mlpgr_solvers PRIVATE MLPGR_VERSION="${PROJECT_VERSION}")
