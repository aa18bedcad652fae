# The solver library: case settings, the particle engine (one source, two
# backends) and the host time loop. sphFsiFoam's main() only calls runSolver().
add_library(sphSolver STATIC solverSettings.cpp timeControl.cpp engineHost.cpp solverRun.cpp)
target_link_libraries(sphSolver PUBLIC sphCore sphDictionary sphCaseIO sphSampling)
if(SPH_HAVE_CUDA)
  add_library(sphSolverCuda STATIC engineCuda.cu)
  target_link_libraries(sphSolverCuda PUBLIC sphCoreCuda sphDictionary)
  target_link_libraries(sphSolver PUBLIC sphSolverCuda)
endif()
