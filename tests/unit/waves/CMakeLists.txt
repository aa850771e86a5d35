mlpgr_test(test_waves
  SOURCES PaddleLawTest.cpp WaveMakerTest.cpp
  DEPENDS mlpgr::waves
  LABEL unit)
