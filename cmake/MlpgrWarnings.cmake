# Warnings and sanitizers applied to every mlpgrFsi target through mlpgr_target_defaults().
add_library(mlpgr_build_flags INTERFACE)
add_library(mlpgr::build_flags ALIAS mlpgr_build_flags)
target_compile_options(mlpgr_build_flags INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string at -O2/-O3
  # (GCC bug 105329); they are not in our code.
  target_compile_options(mlpgr_build_flags INTERFACE -Wno-restrict)
endif()
if(MLPGR_WERROR)
  target_compile_options(mlpgr_build_flags INTERFACE -Werror)
endif()
if(MLPGR_SANITIZE)
  target_compile_options(mlpgr_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mlpgr_build_flags INTERFACE -fsanitize=address,undefined)
endif()

# mlpgr_library(name SOURCES ... DEPENDS ...): one library target per src/ folder, alias mlpgr::name.
function(mlpgr_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(mlpgr_${name} STATIC ${ARG_SOURCES})
  add_library(mlpgr::${name} ALIAS mlpgr_${name})
  target_include_directories(mlpgr_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(mlpgr_${name} PUBLIC mlpgr::build_flags ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  set_target_properties(mlpgr_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# mlpgr_executable(name SOURCES ... DEPENDS ...): a program in bin/, installed.
function(mlpgr_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE mlpgr::build_flags ${ARG_DEPENDS})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
