# Tutorial checks: damBreak3D's initial state opened and rendered by ParaView
# (pvbatch + tests/paraview/renderState.py under xvfb-run), and every tutorial
# with an Allrun has dictionaries that parse and expand.
find_program(SPH_PVBATCH pvbatch)
find_program(SPH_XVFB_RUN xvfb-run)
sph_add_gtest(tutorialTests
  SOURCES damBreak3DRenderTest.cpp tutorialDictionariesTest.cpp
  LIBS sphAppTestSupport
  LABELS tutorial paraview
  TIMEOUT 600)
target_compile_definitions(tutorialTests PRIVATE
  SPH_PVBATCH="${SPH_PVBATCH}"
  SPH_XVFB_RUN="${SPH_XVFB_RUN}"
  SPH_RENDER_STATE_PY="${PROJECT_SOURCE_DIR}/tests/paraview/renderState.py"
  SPH_TUTORIALS_DIR="${PROJECT_SOURCE_DIR}/tutorials"
  SPH_TUTORIAL_PNG_DIR="${CMAKE_CURRENT_BINARY_DIR}")
