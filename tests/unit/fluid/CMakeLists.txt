sph_add_gtest(fluidUnitTests
  SOURCES
    wendlandKernelTest.cpp
    taitEosTest.cpp
    continuityTest.cpp
    momentumTest.cpp
    generalizedWallTest.cpp
    timeStepLimitsTest.cpp
    predictorCorrectorTest.cpp
    fluidSumsTest.cpp
    fluidEnergyTest.cpp
  LIBS sphCore
  LABELS unit)
