# The stability matrix of docs/stability.md: the CPU-feasible extremes that
# no other test covers (a step at half and at five times the predicted
# limit, a wall thinner than the kernel support, a solid whose springs break
# at once, a fracturing solid above its stable step, water at rest without
# density diffusion and artificial viscosity, a scene without
# particles, a nearly incompressible solid), on the coarse cases of cases/ run by stabilityRun with this build's executables.
# The studies themselves (*.studyDict) are run by hand with bin/sphStudy.
find_program(SPH_PYTHON3 python3 REQUIRED)
foreach(group TankTimeStep ThinWall AllSpringsBroken SolidAboveItsStep WaterWithoutDissipation EmptyScene Plate)
  add_test(NAME stability.${group}
    COMMAND ${SPH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/stabilityTest.py -v ${group}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(stability.${group} PROPERTIES
    LABELS regression TIMEOUT 400
    ENVIRONMENT "SPH_BUILD_DIR=${PROJECT_BINARY_DIR};OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
endforeach()
# about 6300 steps of the tank before the audit stops it (45 s alone on one core)
set_tests_properties(stability.WaterWithoutDissipation PROPERTIES TIMEOUT 600)
