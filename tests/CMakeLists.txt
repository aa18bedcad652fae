# Test suite: GoogleTest executables registered with CTest.
# Labels: unit, regression, tutorial, gpu. CI runs everything but 'gpu'
# (ctest -LE gpu); the GPU machine runs 'ctest -L gpu' (bin/gpuCheck).
include(GoogleTest)

# sph_add_gtest(<name> SOURCES ... LIBS ... LABELS ... [TIMEOUT s])
# The timeouts catch hangs, not slowness: they are about 3.5 times the
# longest time seen on the project's 2-core VM, whose speed varies by a
# factor of 3 between machines (2026-12-15 and 2026-12-20).
function(sph_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT;COST" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SPH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 1000)
  endif()
  # COST: ctest starts costlier tests first (a fresh build has no timings of
  # its own), so minutes-long tests do not start last and run alone
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  # OpenMP threads that spin while waiting slow every other test that ctest
  # runs beside them on a small machine: passive waiting
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} COST ${T_COST} ENVIRONMENT "OMP_WAIT_POLICY=passive"
    DISCOVERY_TIMEOUT 60)
endfunction()

# sph_add_python_tests(<prefix> <script> LABELS <label> TIMEOUT <s> GROUPS <class>...)
# One CTest test <prefix>.<class> per unittest class of a Python test script,
# run with this build's executables (SPH_BUILD_DIR) on one thread.
find_program(SPH_PYTHON3 python3 REQUIRED)
function(sph_add_python_tests prefix script)
  cmake_parse_arguments(T "" "LABELS;TIMEOUT" "GROUPS" ${ARGN})
  foreach(group ${T_GROUPS})
    add_test(NAME ${prefix}.${group}
      COMMAND ${SPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/${script} -v ${group}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(${prefix}.${group} PROPERTIES
      LABELS ${T_LABELS} TIMEOUT ${T_TIMEOUT}
      ENVIRONMENT "SPH_BUILD_DIR=${PROJECT_BINARY_DIR};OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
  endforeach()
endfunction()

foreach(dir
    unit/sphCore unit/dictionary unit/caseIO unit/particleGeneration
    unit/fluid unit/solid unit/solver unit/sampling
    regression tutorials applications study deviceScripts stability paraview gpu fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
