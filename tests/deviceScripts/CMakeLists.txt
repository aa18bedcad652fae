# bin/gpuCheck and bin/gpuBatch, the scripts of the GPU machine, run here on
# the CPU backend (-device cpu) with the tiny dam break of tests/study:
# --keep goes on from the latest state in a second call, a run cut off at
# its time limit writes its state for the next, and gpuBatch returns the
# output in one archive, a study's (bin/sphStudy) tables and logs included. deviceScriptsTest.py runs the executables of this
# build (SPH_BUILD_DIR).
sph_add_python_tests(deviceScripts deviceScriptsTest.py LABELS unit TIMEOUT 300
  GROUPS KeepGoesOn BatchPacking)
