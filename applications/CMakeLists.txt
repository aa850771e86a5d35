if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/solvers/mlpgrFsiFoam/CMakeLists.txt)
  add_subdirectory(solvers/mlpgrFsiFoam)
endif()
