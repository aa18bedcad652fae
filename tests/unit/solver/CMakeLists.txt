sph_add_gtest(solverTests SOURCES freeFallTest.cpp LIBS sphSolver LABELS unit)
