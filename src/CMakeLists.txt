# One library per folder; dependencies point one way (see ARCHITECTURE.md).
foreach(module core io/dictionary io/vtk linalg geometry particles io/case mlpgr solvers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
