# End-to-end tests of the applications: the real executables on temporary
# copies of the small cases in cases/ (restart, signals, atomic output, error
# exits, banner, write control, benchmark, in-loop functions). Support code shared with
# tests/tutorials is the library sphAppTestSupport.
add_library(sphAppTestSupport STATIC appTestSupport.cpp)
target_include_directories(sphAppTestSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphAppTestSupport PUBLIC sphCaseIO sphDictionary GTest::gtest)
target_compile_definitions(sphAppTestSupport PUBLIC
  SPH_BLOCK_PARTICLES_EXE="$<TARGET_FILE:blockParticles>"
  SPH_FSI_FOAM_EXE="$<TARGET_FILE:sphFsiFoam>"
  SPH_DICTIONARY_EXE="$<TARGET_FILE:sphDictionaryApp>"
  SPH_PROBE_HISTORY_EXE="$<TARGET_FILE:probeHistory>"
  SPH_APP_TEST_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases"
  SPH_STABILITY_TEST_CASES="${CMAKE_CURRENT_SOURCE_DIR}/../stability/cases")
add_dependencies(sphAppTestSupport blockParticles sphFsiFoam sphDictionaryApp probeHistory)

sph_add_gtest(applicationTests
  SOURCES restartTest.cpp signalTest.cpp errorExitTest.cpp bannerTest.cpp writeControlTest.cpp benchmarkTest.cpp
          functionsTest.cpp
  LIBS sphAppTestSupport
  LABELS regression
  TIMEOUT 400)

sph_add_gtest(stabilityTests
  SOURCES stabilityTest.cpp
  LIBS sphAppTestSupport sphSolver
  LABELS regression
  TIMEOUT 400)
