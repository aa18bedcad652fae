# The stability matrix of docs/stability.md: the CPU-feasible extremes that
# no other test covers (a step at half and at five times the predicted
# limit, a wall thinner than the kernel support, a solid whose springs break
# at once, a fracturing solid above its stable step, water at rest without
# density diffusion and artificial viscosity, a scene without
# particles, a nearly incompressible solid), on the coarse cases of cases/ run by stabilityRun with this build's executables.
# The studies themselves (*.studyDict) are run by hand with bin/sphStudy.
sph_add_python_tests(stability stabilityTest.py LABELS regression TIMEOUT 400
  GROUPS TankTimeStep ThinWall AllSpringsBroken SolidAboveItsStep WaterWithoutDissipation EmptyScene Plate)
# about 6300 steps of the tank before the audit stops it (45 s alone on one core)
set_tests_properties(stability.WaterWithoutDissipation PROPERTIES TIMEOUT 600)
