# Portability macro, dispatch layer (OpenMP and CUDA backends), particle arrays,
# neighbour grid. sphCore is host-only; sphCoreCuda adds the CUDA backend.
add_library(sphCore STATIC fatalError.cpp particleFields.cpp hostExec.cpp)
target_link_libraries(sphCore PUBLIC sphBuildSettings)

if(SPH_HAVE_CUDA)
  add_library(sphCoreCuda STATIC cudaExec.cu)
  target_link_libraries(sphCoreCuda PUBLIC sphCore CUDA::cudart)
endif()
