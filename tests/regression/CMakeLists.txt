# Every case template, shortened to a few time steps and run with the built programs
# (seedParticles, checkCase, mlpgrFsiFoam from ${CMAKE_BINARY_DIR}/bin).
mlpgr_test(caseTemplateRegression
  SOURCES CaseTemplateRegressionTest.cpp
  DEPENDS mlpgr::particles
  LABEL regression
  TIMEOUT 900)
foreach(program seedParticles checkCase mlpgrFsiFoam)
  if(TARGET ${program})
    add_dependencies(caseTemplateRegression ${program})
  else()
    message(STATUS "caseTemplateRegression: target ${program} does not exist yet; the test will fail until it does")
  endif()
endforeach()
