mlpgr_test(test_casedir
  SOURCES TimeDirectoryTest.cpp ControlDictTest.cpp RunTimeTest.cpp TimeDirectoryWriterTest.cpp
  DEPENDS mlpgr::casedir
  LABEL unit)
