mlpgr_test(particlesTests SOURCES ParticlesTest.cpp DEPENDS mlpgr::particles LABEL unit)
