# Python utilities (utilities/plotProbes, utilities/mlpgrRender, utilities/linearHydroelastic) run by Debian's /usr/bin/python3
# (python3-vtk9, python3-matplotlib, python3-numpy, python3-pil). Each entry runs a selection (-k) of
# the unittest cases of one script; a backend this machine lacks (VTK with neither an X display nor
# Xvfb, ffmpeg) is reported as skipped.
set(_python /usr/bin/python3)
if(NOT EXISTS ${_python})
  message(STATUS "tests/unit/utilities: ${_python} not found, the utility tests are not registered")
  return()
endif()

function(mlpgr_python_test name script)
  add_test(NAME ${name} COMMAND ${_python} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 120 SKIP_REGULAR_EXPRESSION "OK \\(skipped=")
endfunction()

mlpgr_python_test(utilitiesPlotProbesReadingTests testPlotProbes.py
                  -k test_reads -k test_units -k test_restart -k test_reference)
mlpgr_python_test(utilitiesPlotProbesCommandLineTests testPlotProbes.py -k test_plot -k test_missing)
mlpgr_python_test(utilitiesRenderMatplotlibTests testMlpgrRender.py
                  -k matplotlib -k nearest -k unknownField -k missingCase)
mlpgr_python_test(utilitiesRenderVtkTests testMlpgrRender.py -k vtk)
mlpgr_python_test(utilitiesRenderMovieTests testMlpgrRender.py -k movie)
mlpgr_python_test(utilitiesLinearHydroelasticTests testLinearHydroelastic.py)
