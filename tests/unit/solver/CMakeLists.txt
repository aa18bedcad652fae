sph_add_gtest(solverTests SOURCES freeFallTest.cpp LIBS sphSolver LABELS unit)
sph_add_gtest(solidEngineTests SOURCES solidEngineTest.cpp LIBS sphSolver LABELS unit)
sph_add_gtest(couplingEngineTests SOURCES couplingEngineTest.cpp LIBS sphSolver LABELS unit)
sph_add_gtest(solverSettingsTests SOURCES solverSettingsTest.cpp LIBS sphSolver LABELS unit)
