# Post-processing of the written states: time selection (-time, -latestTime),
# samplers selected by type (front, particle, body, point, force), reference
# data, error metrics, gnuplot plots, and the fracture summary, fragments
# (intact pseudo-spring components) and crack-tip analysis (crackTips: tips,
# branches, tip speed) of crackSample.
find_program(SPH_GNUPLOT_EXECUTABLE gnuplot)
if(NOT SPH_GNUPLOT_EXECUTABLE)
  message(STATUS "sphFsiFoam: gnuplot not found; probeHistory -plot and crackSample -plot will stop with an error")
  set(SPH_GNUPLOT_EXECUTABLE "")
endif()

add_library(sphSampling STATIC
  timeSelection.cpp
  stateFieldAccess.cpp
  caseBodies.cpp
  frontPosition.cpp
  shepardInterpolation.cpp
  sampler.cpp
  frontSampler.cpp
  particleSampler.cpp
  bodySampler.cpp
  forceSampler.cpp
  pointSampler.cpp
  samplerRegistry.cpp
  referenceData.cpp
  errorMetric.cpp
  samplerOutput.cpp
  gnuplotPlot.cpp
  probeHistory.cpp
  fractureSummary.cpp
  crackTips.cpp
  fragments.cpp
  crackSurface.cpp
  crackPath.cpp
  heightSampler.cpp
  solverFunctions.cpp
  samplerSetup.cpp
  crackSample.cpp)
target_link_libraries(sphSampling PUBLIC sphCaseIO sphDictionary)
target_compile_definitions(sphSampling PRIVATE SPH_GNUPLOT_EXECUTABLE="${SPH_GNUPLOT_EXECUTABLE}")
