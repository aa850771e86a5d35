mlpgr_library(mlpgr
  SOURCES Kernels.cpp MlsShapeFunctions.cpp PressureEquation.cpp FluidConfig.cpp FluidSolver.cpp ParticleShifting.cpp
  DEPENDS mlpgr::particles mlpgr::linalg mlpgr::dictionary mlpgr::vtkio mlpgr::openmp)

# The MLS fits at the K Rankine circle points run across the points in SIMD lanes
# (MlsShapeFunctions::fitLinearAt), and so do the SFDI and interpolation weights of a stencil
# (Kernels.cpp): that needs sqrt without errno and the support test as a select, which GCC and Clang
# vectorise only without FP-trap semantics. Neither option changes a value (no reassociation, no
# contraction); nothing in the project reads errno or FP traps.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(MlsShapeFunctions.cpp Kernels.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
endif()
