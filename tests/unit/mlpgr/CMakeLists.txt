mlpgr_test(mlpgrTests SOURCES MlsAndSfdiTest.cpp DEPENDS mlpgr::mlpgr LABEL unit)
