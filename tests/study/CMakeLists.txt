# bin/sphStudy: its Pareto front and dictionary parsing on fixed inputs, and
# studies of the tiny dam break in cases/damBreakTiny (a 2 x 1 sweep of dp
# and a run the solver refuses; bad study dictionaries; every tutorial's study
# dictionary checked against its tutorial with -list). studyTest.py runs
# the suite's executables of this build (SPH_BUILD_DIR).
sph_add_python_tests(sphStudy studyTest.py LABELS unit TIMEOUT 400
  GROUPS ParetoFront DictionaryText StudyRuns BadStudies ShippedStudies)
