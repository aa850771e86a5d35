mlpgr_test(beamTests
  SOURCES BeamStaticTest.cpp BeamModalTest.cpp HhtIntegratorTest.cpp BeamConfigTest.cpp StillWaterStaticsTest.cpp
  DEPENDS mlpgr::beam
  LABEL unit TIMEOUT 60)
mlpgr_test(corotationalBeamTests SOURCES CorotationalBeamTest.cpp DEPENDS mlpgr::beam LABEL unit TIMEOUT 120)
# The beamModes program on a small case (its own test so that the library tests do not wait on it).
if(TARGET beamModes)
  mlpgr_test(beamModesProgramTests
    SOURCES BeamModesProgramTest.cpp
    DEPENDS mlpgr::core
    LABEL unit TIMEOUT 60)
  add_dependencies(beamModesProgramTests beamModes)
  target_compile_definitions(beamModesProgramTests PRIVATE BEAM_MODES="$<TARGET_FILE:beamModes>")
endif()
