# beamModes: dry natural frequencies of the plates of a case (constant/structureProperties).
mlpgr_executable(beamModes SOURCES main.cpp DEPENDS mlpgr::beam Boost::program_options)
