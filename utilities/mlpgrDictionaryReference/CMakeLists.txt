# mlpgrDictionaryReference: the Markdown reference of every dictionary (doc/dictionaries.md).
# Every library that declares schemas is in this one list. They are linked whole, so that
# schemas registered at static initialisation are present even if nothing here calls into them;
# schemas registered lazily also need their accessors in SchemaSources.cpp.
set(MLPGR_SCHEMA_LIBRARIES
  mlpgr::casedir
  mlpgr::mlpgr
  mlpgr::solvers
  mlpgr::seeding
  mlpgr::waves
  mlpgr::beam
  mlpgr::coupling
  mlpgr::fsi)

add_library(mlpgr_dictref STATIC SchemaSources.cpp ReferenceDocument.cpp)
target_include_directories(mlpgr_dictref PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mlpgr_dictref PUBLIC mlpgr::build_flags ${MLPGR_SCHEMA_LIBRARIES})

mlpgr_executable(mlpgrDictionaryReference SOURCES main.cpp DEPENDS mlpgr_dictref)
target_compile_definitions(mlpgrDictionaryReference PRIVATE
  MLPGR_REGENERATE_COMMAND="cmake --build ${CMAKE_BINARY_DIR} --target dictionary-reference")
foreach(library IN LISTS MLPGR_SCHEMA_LIBRARIES)
  get_target_property(real ${library} ALIASED_TARGET)
  set_property(TARGET mlpgrDictionaryReference PROPERTY LINK_LIBRARY_OVERRIDE_${real} WHOLE_ARCHIVE)
endforeach()

# Regenerates the committed reference: cmake --build build --target dictionary-reference
add_custom_target(dictionary-reference
  COMMAND mlpgrDictionaryReference -o ${PROJECT_SOURCE_DIR}/doc/dictionaries.md
  COMMENT "Regenerating doc/dictionaries.md"
  VERBATIM)
