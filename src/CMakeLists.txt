# One library per folder; dependencies point one way (see ARCHITECTURE.md):
# core <- dictionary, vtkio, linalg, geometry <- particles <- casedir, mlpgr <- solvers.
add_subdirectory(core)
add_subdirectory(io/dictionary)
add_subdirectory(io/vtk)
add_subdirectory(linalg)
add_subdirectory(geometry)
add_subdirectory(particles)
add_subdirectory(io/case)
add_subdirectory(mlpgr)
add_subdirectory(solvers)
