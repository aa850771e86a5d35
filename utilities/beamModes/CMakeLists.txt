# beamModes: dry natural frequencies of the plates of a case (constant/structureProperties), and their
# static deflection under still water (-waterLevel; rho and g from constant/physicalProperties).
mlpgr_executable(beamModes SOURCES main.cpp DEPENDS mlpgr::beam mlpgr::mlpgr Boost::program_options)
