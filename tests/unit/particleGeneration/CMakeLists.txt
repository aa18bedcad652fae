sph_add_gtest(particleGenerationUnitTests
  SOURCES generateParticlesTest.cpp caseSummaryTest.cpp readBlockParticlesDictTest.cpp
          initialVelocityTest.cpp
  LIBS sphParticleGeneration
  LABELS unit)

# runs the executable: build it with the test
sph_add_gtest(blockParticlesAppTests
  SOURCES blockParticlesAppTest.cpp
  LIBS sphCaseIO
  LABELS unit)
add_dependencies(blockParticlesAppTests blockParticles)
