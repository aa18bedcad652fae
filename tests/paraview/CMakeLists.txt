# ParaView check of the case XDMF index: renderState.py run by pvbatch under
# xvfb-run. Without pvbatch/xvfb-run the test is still built and fails,
# saying what is missing (CI installs paraview, python3-paraview and xvfb).
find_program(SPH_PVBATCH pvbatch)
find_program(SPH_XVFB_RUN xvfb-run)
sph_add_gtest(paraviewRenderTests
  SOURCES renderStateTest.cpp
  LIBS sphCaseIO
  LABELS unit paraview
  TIMEOUT 400)
target_include_directories(paraviewRenderTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/caseIO)
target_compile_definitions(paraviewRenderTests PRIVATE
  SPH_PVBATCH="${SPH_PVBATCH}"
  SPH_XVFB_RUN="${SPH_XVFB_RUN}"
  SPH_RENDER_STATE_PY="${CMAKE_CURRENT_SOURCE_DIR}/renderState.py")

# ParaView check of crackSample's crack surface (.vtp, .pvd): checkCrackSurface.py
# run by pvpython (reading only, no display needed).
find_program(SPH_PVPYTHON pvpython)
sph_add_gtest(paraviewCrackSurfaceTests
  SOURCES crackSurfaceParaviewTest.cpp
          ${PROJECT_SOURCE_DIR}/tests/unit/sampling/syntheticCase.cpp
          ${PROJECT_SOURCE_DIR}/tests/unit/sampling/crackLattice.cpp
  LIBS sphSampling
  LABELS unit paraview
  TIMEOUT 400)
target_include_directories(paraviewCrackSurfaceTests PRIVATE
  ${PROJECT_SOURCE_DIR}/tests/unit/caseIO ${PROJECT_SOURCE_DIR}/tests/unit/sampling)
target_compile_definitions(paraviewCrackSurfaceTests PRIVATE
  SPH_PVPYTHON="${SPH_PVPYTHON}"
  SPH_CHECK_CRACK_SURFACE_PY="${CMAKE_CURRENT_SOURCE_DIR}/checkCrackSurface.py")
