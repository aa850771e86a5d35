# The README tutorial, run as a new user pastes it (runTutorial.py), and the extraction of its
# commands from the Markdown (testTutorialBlocks.py). Debian's /usr/bin/python3 (numpy, PIL).
set(_python /usr/bin/python3)
if(NOT EXISTS ${_python})
  message(STATUS "tests/tutorial: ${_python} not found, the tutorial tests are not registered")
  return()
endif()

# The tutorial is read from README.md, between <!-- tutorial-begin --> and <!-- tutorial-end -->.
set(_tutorialDoc ${PROJECT_SOURCE_DIR}/README.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md)

add_test(NAME tutorialBlocksTests COMMAND ${_python} ${CMAKE_CURRENT_SOURCE_DIR}/testTutorialBlocks.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorialBlocksTests PROPERTIES LABELS unit TIMEOUT 60
                     ENVIRONMENT MLPGR_TUTORIAL_DOC=${_tutorialDoc})

# About 15 s on an idle machine (a 200-step run of 688 particles, a plot, a snapshot).
add_test(NAME tutorialCommands
         COMMAND ${_python} ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.py -build ${CMAKE_BINARY_DIR}
                 -source ${PROJECT_SOURCE_DIR} -doc ${_tutorialDoc}
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(tutorialCommands PROPERTIES LABELS regression TIMEOUT 300)
