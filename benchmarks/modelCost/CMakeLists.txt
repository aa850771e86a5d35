# modelCostBenchmark: the cost of the models a case does not use (structure code, viscous term,
# free-surface detection, function objects) and of one coupling iteration. Not a test: run
# build/bin/modelCostBenchmark. modelCostFluidOnly links the fluid solver without any structure code
# (no mlpgr::fsi, beam, coupling or waves); modelCostBenchmark starts it as a child process.
add_library(modelCostRun STATIC ModelCostRun.cpp)
target_link_libraries(modelCostRun PUBLIC mlpgr::build_flags mlpgr::solvers mlpgr::mlpgr)
target_include_directories(modelCostRun PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(modelCostFluidOnly modelCostFluidOnly.cpp)
target_link_libraries(modelCostFluidOnly PRIVATE mlpgr::build_flags modelCostRun)

add_executable(modelCostBenchmark modelCostBenchmark.cpp)
target_link_libraries(modelCostBenchmark PRIVATE mlpgr::build_flags modelCostRun mlpgr::fsi mlpgr::seeding)
target_compile_definitions(modelCostBenchmark PRIVATE MLPGR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(modelCostBenchmark modelCostFluidOnly)
