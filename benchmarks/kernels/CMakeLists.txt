# Google Benchmark kernels of one fluid step (neighbour search, pressure assembly and solve, SFDI
# gradient) on still-water tanks of 1e3 to 1e5 particles. Not a test: run build/bin/kernelBenchmarks.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark (libbenchmark-dev) not found: benchmarks/kernels is not built")
  return()
endif()
add_executable(kernelBenchmarks KernelBenchmarks.cpp)
target_link_libraries(kernelBenchmarks PRIVATE mlpgr::build_flags mlpgr::mlpgr benchmark::benchmark)
# The still-water tank of the tests (tests/support/TankParticles.hpp).
target_include_directories(kernelBenchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests)
