mlpgr_library(casedir
  SOURCES CaseStart.cpp ControlDict.cpp RunTime.cpp TimeDirectory.cpp TimeDirectoryWriter.cpp
  DEPENDS mlpgr::dictionary mlpgr::vtkio mlpgr::core)
