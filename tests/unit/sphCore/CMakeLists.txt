sph_add_gtest(sphCoreTests SOURCES neighbourSearchTest.cpp powerIncrementTest.cpp LIBS sphCore LABELS unit)
