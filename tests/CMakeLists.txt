# Tests mirror the source tree; ctest labels: unit, verification, regression, validation.
foreach(dir unit/core unit/io/dictionary unit/io/vtk unit/linalg unit/geometry unit/particles unit/io/case unit/mlpgr unit/solvers verification cases regression validation fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
