sph_add_gtest(samplingTests
  SOURCES timeSelectionTest.cpp frontTest.cpp particleSamplerTest.cpp bodySamplerTest.cpp
          pointSamplerTest.cpp errorMetricTest.cpp referenceDataTest.cpp probeHistoryTest.cpp
          crackSampleTest.cpp crackTipsTest.cpp forceSamplerTest.cpp
          crackSurfaceTest.cpp crackPathTest.cpp heightSamplerTest.cpp
          syntheticCase.cpp crackLattice.cpp
  LIBS sphSampling
  LABELS unit
  TIMEOUT 60)
target_include_directories(samplingTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/caseIO)
target_compile_definitions(samplingTests PRIVATE SPH_GNUPLOT_FOR_TESTS="${SPH_GNUPLOT_EXECUTABLE}")
if(NOT SPH_GNUPLOT_EXECUTABLE)
  message(WARNING "gnuplot not found: the probeHistory -plot tests will fail (install gnuplot-nox)")
endif()
