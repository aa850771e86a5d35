add_subdirectory(seedParticles)
add_subdirectory(checkCase)
# Post-processing scripts (Debian's /usr/bin/python3 with python3-vtk9 and python3-matplotlib).
install(PROGRAMS plotCase/plotCase.py plotCase/gaugeStats.py DESTINATION ${CMAKE_INSTALL_BINDIR})
