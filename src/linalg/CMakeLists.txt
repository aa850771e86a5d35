mlpgr_library(linalg
  SOURCES LinearSolver.cpp AssembledMatrix.cpp DirectSolvers.cpp UmfPackLu.cpp TwoWaySplit.cpp KrylovSolvers.cpp HypreSolver.cpp
  DEPENDS mlpgr::core Eigen3::Eigen
  PRIVATE_DEPENDS SuiteSparse::UMFPACK SuiteSparse::KLU SuiteSparse::CAMD mlpgr::openmp)

# The BoomerAMG backend needs hypre (Debian: libhypre-dev). Without it the project still builds and
# pressureSolver BoomerAMG is an InputError naming the package.
option(MLPGR_HYPRE "Build the hypre BoomerAMG pressure solver when hypre is found" ON)
if(MLPGR_HYPRE)
  find_package(HYPRE)
endif()
if(HYPRE_FOUND)
  message(STATUS "linalg: BoomerAMG backend with hypre ${HYPRE_VERSION} (${HYPRE_LIBRARY})")
  target_link_libraries(mlpgr_linalg PRIVATE HYPRE::HYPRE)
  target_compile_definitions(mlpgr_linalg PRIVATE MLPGR_HAVE_HYPRE=1)
elseif(MLPGR_HYPRE)
  message(STATUS "linalg: hypre not found (Debian package libhypre-dev): no BoomerAMG backend")
else()
  message(STATUS "linalg: MLPGR_HYPRE=OFF: no BoomerAMG backend")
endif()
