mlpgr_library(waves
  SOURCES PaddleLaw.cpp WaveMakerConfig.cpp WaveMaker.cpp
  DEPENDS mlpgr::particles mlpgr::dictionary mlpgr::core)
