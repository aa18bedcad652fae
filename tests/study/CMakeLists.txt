# bin/sphStudy: its Pareto front and dictionary parsing on fixed inputs, and
# studies of the tiny dam break in cases/damBreakTiny (a 2 x 1 sweep of dp
# and a run the solver refuses; bad study dictionaries). studyTest.py runs
# the suite's executables of this build (SPH_BUILD_DIR).
find_program(SPH_PYTHON3 python3 REQUIRED)
foreach(group ParetoFront DictionaryText StudyRuns BadStudies)
  add_test(NAME sphStudy.${group}
    COMMAND ${SPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/studyTest.py -v ${group}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(sphStudy.${group} PROPERTIES
    LABELS unit TIMEOUT 400
    ENVIRONMENT "SPH_BUILD_DIR=${PROJECT_BINARY_DIR};OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endforeach()
