# Regression tests: the real executables on (coarse, shortened) tutorial cases,
# the written state compared with physics; ctest -L regression.

# the applications a regression test runs (regressionCase.H), by path
function(sph_regression_applications target)
  target_compile_definitions(${target} PRIVATE
    SPH_BLOCKPARTICLES_EXE="$<TARGET_FILE:blockParticles>"
    SPH_SPHFSIFOAM_EXE="$<TARGET_FILE:sphFsiFoam>"
    SPH_CRACKSAMPLE_EXE="$<TARGET_FILE:crackSample>"
    SPH_PROBEHISTORY_EXE="$<TARGET_FILE:probeHistory>")
  add_dependencies(${target} blockParticles sphFsiFoam crackSample probeHistory)
endfunction()

# each well under 3 minutes on 2 cores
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
    loneDropTest.cpp
    periodicLayerTest.cpp
  LIBS sphCaseIO sphDictionary
  LABELS regression
  TIMEOUT 1500)
sph_regression_applications(regressionTests)

# The coupled tutorials' coarse variants: 5-9 minutes each on one thread (the
# 2-core VM of 2026-12-15 and 2026-12-22; about 25 on the three times slower
# one of 2026-12-20), so they get a timeout of their own and start first.
sph_add_gtest(coupledTutorialTests
  SOURCES
    regressionCase.cpp
    elasticObstacleTest.cpp
    breakingObstacleTest.cpp
    notchedObstacleTest.cpp
  LIBS sphCaseIO sphDictionary
  LABELS regression
  TIMEOUT 3000
  COST 1000)
sph_regression_applications(coupledTutorialTests)
