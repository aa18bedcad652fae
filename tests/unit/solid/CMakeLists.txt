sph_add_gtest(solidUnitTests
  SOURCES mat3Test.cpp elasticMaterialTest.cpp kernelGradientCorrectionTest.cpp
          deviatoricStressRateTest.cpp uniaxialStressTest.cpp solidMomentumTest.cpp wallContactTest.cpp
  LIBS sphCore LABELS unit)
sph_add_gtest(fractureUnitTests
  SOURCES pseudoSpringNetworkTest.cpp springFailureTest.cpp springStrainPrecisionTest.cpp
  LIBS sphCore LABELS unit)
