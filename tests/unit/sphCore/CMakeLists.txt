sph_add_gtest(sphCoreTests SOURCES neighbourSearchTest.cpp LIBS sphCore LABELS unit)
