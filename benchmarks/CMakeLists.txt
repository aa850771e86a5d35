add_subdirectory(caseBenchmark)
add_subdirectory(kernels)
