sph_add_gtest(caseIOTests
  SOURCES stateFileTest.cpp timeDirectoriesTest.cpp xdmfSeriesTest.cpp
  LIBS sphCaseIO
  LABELS unit)
