mlpgr_library(vtkio
  SOURCES VtkPolyData.cpp PvdSeries.cpp
  DEPENDS mlpgr::core
  PRIVATE_DEPENDS VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
