sph_add_gtest(solverTests SOURCES freeFallTest.cpp LIBS sphSolver LABELS unit)
sph_add_gtest(solidEngineTests SOURCES solidEngineTest.cpp LIBS sphSolver LABELS unit)
