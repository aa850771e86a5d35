mlpgr_test(vtkTests
  SOURCES VtkPolyDataTest.cpp PvdSeriesTest.cpp VtkTestSupport.hpp
  DEPENDS mlpgr::vtkio VTK::IOXML VTK::CommonCore VTK::CommonDataModel
  LABEL unit)
