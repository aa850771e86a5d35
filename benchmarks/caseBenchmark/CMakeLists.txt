add_executable(caseBenchmark caseBenchmark.cpp)
target_link_libraries(caseBenchmark PRIVATE mlpgr::build_flags mlpgr::mlpgr)
