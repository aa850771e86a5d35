# Documentation that must not drift from the programs: the dictionary reference and the error table.

# doc/dictionaries.md is what mlpgrDictionaryReference generates now.
add_test(NAME dictionaryReference_upToDate
  COMMAND mlpgrDictionaryReference -check ${PROJECT_SOURCE_DIR}/doc/dictionaries.md)
set_tests_properties(dictionaryReference_upToDate PROPERTIES LABELS unit TIMEOUT 60)

mlpgr_test(test_dictionaryReference
  SOURCES ReferenceDocumentTest.cpp
  DEPENDS mlpgr_dictref
  LABEL unit)

# The error table: its parser and edits, then every row run through the real programs.
add_library(mlpgr_test_errortable STATIC ErrorTable.cpp)
target_link_libraries(mlpgr_test_errortable PUBLIC mlpgr::build_flags)
target_include_directories(mlpgr_test_errortable PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

mlpgr_test(test_errorTable
  SOURCES ErrorTableTest.cpp
  DEPENDS mlpgr_test_errortable
  LABEL unit)

mlpgr_test(test_errorMessages
  SOURCES ErrorMessagesTest.cpp
  DEPENDS mlpgr_test_errortable
  LABEL unit)
add_dependencies(test_errorMessages checkCase seedParticles mlpgrFsiFoam)
target_compile_definitions(test_errorMessages PRIVATE
  CHECK_CASE_PROGRAM="$<TARGET_FILE:checkCase>"
  SEED_PARTICLES_PROGRAM="$<TARGET_FILE:seedParticles>"
  MLPGR_FSI_FOAM_PROGRAM="$<TARGET_FILE:mlpgrFsiFoam>")

# The table lives in the README (between <!-- error-table-begin --> and <!-- error-table-end -->).
set_tests_properties(test_errorMessages PROPERTIES ENVIRONMENT MLPGR_ERROR_TABLE=${PROJECT_SOURCE_DIR}/README.md)
