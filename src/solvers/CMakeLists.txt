mlpgr_library(solvers
  SOURCES Application.cpp CommandLine.cpp CaseSetup.cpp CostModel.cpp FunctionObject.cpp RunLoop.cpp RunStatistics.cpp
          Sampling.cpp PostProcessingFile.cpp SamplingFunctionObject.cpp WaveGauges.cpp Probes.cpp Forces.cpp
          TimeSelection.cpp PostProcess.cpp
  DEPENDS mlpgr::casedir mlpgr::particles
  PRIVATE_DEPENDS Boost::program_options)
target_compile_definitions(mlpgr_solvers PRIVATE MLPGR_VERSION="${PROJECT_VERSION}")
