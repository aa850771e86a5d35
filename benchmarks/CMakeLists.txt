add_subdirectory(caseBenchmark)
add_subdirectory(kernels)
add_subdirectory(modelCost)
