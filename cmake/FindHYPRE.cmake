# FindHYPRE: imported target HYPRE::HYPRE (LLNL hypre, for its BoomerAMG algebraic multigrid).
# Debian 12 ships hypre 2.26 (libhypre-dev) with its headers in include/hypre, built with MPI
# (OpenMPI), without a pkg-config file or a CMake package. When HYPRE_config.h says hypre was built
# with MPI, MPI::MPI_CXX is linked (the C library only: MPI_CXX_SKIP_MPICXX; the project is C++ only). Sets HYPRE_FOUND, HYPRE_VERSION, HYPRE_WITH_MPI.
# Only the 32-bit index build is accepted (HYPRE_Int = HYPRE_BigInt = int, like the Eigen matrices).
find_path(HYPRE_INCLUDE_DIR NAMES HYPRE.h HYPRE_config.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY NAMES HYPRE)
set(HYPRE_WITH_MPI FALSE)
set(_hypre_index_ok FALSE)
if(HYPRE_INCLUDE_DIR AND EXISTS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h")
  file(STRINGS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h" _hypre_version_line
       REGEX "^#define HYPRE_RELEASE_VERSION \"[0-9.]+\"")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" HYPRE_VERSION "${_hypre_version_line}")
  file(STRINGS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h" _hypre_mpi_line REGEX "^#define HYPRE_HAVE_MPI 1")
  if(_hypre_mpi_line)
    set(HYPRE_WITH_MPI TRUE)
  endif()
  file(STRINGS "${HYPRE_INCLUDE_DIR}/HYPRE_config.h" _hypre_bigint_line
       REGEX "^#define HYPRE_(BIGINT|MIXEDINT) 1")
  if(NOT _hypre_bigint_line)
    set(_hypre_index_ok TRUE)
  endif()
endif()
set(_hypre_mpi_ok TRUE)
if(HYPRE_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI QUIET COMPONENTS CXX)
  set(_hypre_mpi_ok ${MPI_CXX_FOUND})
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(HYPRE
  REQUIRED_VARS HYPRE_LIBRARY HYPRE_INCLUDE_DIR _hypre_index_ok _hypre_mpi_ok
  VERSION_VAR HYPRE_VERSION)
if(HYPRE_FOUND AND NOT TARGET HYPRE::HYPRE)
  add_library(HYPRE::HYPRE UNKNOWN IMPORTED)
  set_target_properties(HYPRE::HYPRE PROPERTIES
    IMPORTED_LOCATION "${HYPRE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}")
  if(HYPRE_WITH_MPI)
    set_property(TARGET HYPRE::HYPRE APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
  endif()
endif()
mark_as_advanced(HYPRE_INCLUDE_DIR HYPRE_LIBRARY)
