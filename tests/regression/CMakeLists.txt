# Regression tests: the real executables on (coarse, shortened) tutorial cases,
# the written state compared with physics. Each test takes well under 3 minutes
# on 2 cores; ctest -L regression.
sph_add_gtest(regressionTests
  SOURCES
    regressionCase.cpp
    stateMetrics.cpp
    hydrostaticTankTest.cpp
    damBreakFrontTest.cpp
    timeStepRefusalTest.cpp
    crackBranchingTest.cpp
    couplingTest.cpp
    oscillatingPlateTest.cpp
    rubberGateTest.cpp
    wallContactTest.cpp
  LIBS sphCaseIO sphDictionary
  LABELS regression
  TIMEOUT 400)
target_compile_definitions(regressionTests PRIVATE
  SPH_BLOCKPARTICLES_EXE="$<TARGET_FILE:blockParticles>"
  SPH_SPHFSIFOAM_EXE="$<TARGET_FILE:sphFsiFoam>"
  SPH_CRACKSAMPLE_EXE="$<TARGET_FILE:crackSample>"
  SPH_PROBEHISTORY_EXE="$<TARGET_FILE:probeHistory>")
add_dependencies(regressionTests blockParticles sphFsiFoam crackSample probeHistory)

# The coupled tutorials' coarse variants: minutes each on one thread, so
# they get a timeout of their own.
sph_add_gtest(coupledTutorialTests
  SOURCES
    regressionCase.cpp
    elasticObstacleTest.cpp
    breakingObstacleTest.cpp
  LIBS sphCaseIO sphDictionary
  LABELS regression
  TIMEOUT 900
  COST 1000)
target_compile_definitions(coupledTutorialTests PRIVATE
  SPH_BLOCKPARTICLES_EXE="$<TARGET_FILE:blockParticles>"
  SPH_SPHFSIFOAM_EXE="$<TARGET_FILE:sphFsiFoam>"
  SPH_CRACKSAMPLE_EXE="$<TARGET_FILE:crackSample>"
  SPH_PROBEHISTORY_EXE="$<TARGET_FILE:probeHistory>")
add_dependencies(coupledTutorialTests blockParticles sphFsiFoam crackSample probeHistory)
