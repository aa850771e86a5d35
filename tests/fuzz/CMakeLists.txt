# libFuzzer targets: built only with -DMLPGR_FUZZ=ON and clang (see README.md for the commands).
if(NOT MLPGR_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MLPGR_FUZZ=ON needs clang, e.g. -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(MLPGR_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_executable(dictionaryFuzz ${CMAKE_CURRENT_LIST_DIR}/dictionaryFuzz.cpp)
target_compile_options(dictionaryFuzz PRIVATE ${MLPGR_FUZZ_FLAGS})
target_link_options(dictionaryFuzz PRIVATE ${MLPGR_FUZZ_FLAGS})
target_link_libraries(dictionaryFuzz PRIVATE mlpgr::build_flags mlpgr::dictionary)
set_target_properties(dictionaryFuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
