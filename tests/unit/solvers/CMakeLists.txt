# The test-only ballistic module and the two programs built from it (not installed): the solver
# application path (runApplication) and checkCase (runCheckCase).
add_library(mlpgr_test_ballistic STATIC BallisticModule.cpp)
target_link_libraries(mlpgr_test_ballistic PUBLIC mlpgr::build_flags mlpgr::solvers)
target_include_directories(mlpgr_test_ballistic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(ballisticFoam ballisticFoam.cpp)
target_link_libraries(ballisticFoam PRIVATE mlpgr::build_flags mlpgr_test_ballistic)
add_executable(ballisticCheckCase ballisticCheckCase.cpp)
target_link_libraries(ballisticCheckCase PRIVATE mlpgr::build_flags mlpgr_test_ballistic)
set_target_properties(ballisticFoam ballisticCheckCase PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

mlpgr_test(test_solvers
  SOURCES ApplicationTest.cpp FunctionObjectTest.cpp
  DEPENDS mlpgr_test_ballistic
  LABEL unit)
add_dependencies(test_solvers ballisticFoam ballisticCheckCase)
target_compile_definitions(test_solvers PRIVATE
  BALLISTIC_FOAM="$<TARGET_FILE:ballisticFoam>"
  BALLISTIC_CHECK_CASE="$<TARGET_FILE:ballisticCheckCase>")
# The real checkCase (fluid module) in a test of its own, so that the tests above do not wait on
# the physics module building.
if(TARGET checkCase)
  mlpgr_test(test_checkCase
    SOURCES CheckCaseProgramTest.cpp
    DEPENDS mlpgr::core
    LABEL unit)
  add_dependencies(test_checkCase checkCase)
  target_compile_definitions(test_checkCase PRIVATE CHECK_CASE="$<TARGET_FILE:checkCase>")
endif()
# Sampling (gauges, probes, forces), the postProcessing files and the post-processing utilities.
mlpgr_test(test_sampling
  SOURCES SamplingTest.cpp PostProcessingFileTest.cpp SamplingFunctionObjectTest.cpp PostProcessTest.cpp
  DEPENDS mlpgr::solvers mlpgr::particles
  LABEL unit)
if(TARGET mlpgrProbes AND TARGET sampleFreeSurface)
  add_dependencies(test_sampling mlpgrProbes sampleFreeSurface)
  target_compile_definitions(test_sampling PRIVATE
    MLPGR_PROBES_PROGRAM="$<TARGET_FILE:mlpgrProbes>"
    SAMPLE_FREE_SURFACE_PROGRAM="$<TARGET_FILE:sampleFreeSurface>")
endif()
# The dry-run cost model, and mlpgrFsiFoam -dryRun and checkCase -dryRun on a copy of the damBreak template.
if(TARGET mlpgrFsiFoam AND TARGET seedParticles AND TARGET checkCase)
  mlpgr_test(test_dryRun
    SOURCES DryRunTest.cpp CostModelTest.cpp
    DEPENDS mlpgr::solvers mlpgr::particles mlpgr::casedir
    LABEL unit)
  add_dependencies(test_dryRun mlpgrFsiFoam seedParticles checkCase)
endif()
# utilities/mlpgrStudy/mlpgrStudy.py (Debian's /usr/bin/python3) on two coarse damBreak runs.
if(TARGET mlpgrFsiFoam AND TARGET seedParticles)
  mlpgr_test(test_mlpgrStudy
    SOURCES MlpgrStudyTest.cpp
    LABEL unit)
  add_dependencies(test_mlpgrStudy mlpgrFsiFoam seedParticles)
endif()
