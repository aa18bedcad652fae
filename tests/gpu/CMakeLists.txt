# Tests of the CUDA backend: built whenever CUDA is enabled (CI compiles them),
# run only on a machine with a GPU (ctest -L gpu).
if(SPH_HAVE_CUDA)
  sph_add_gtest(gpuBackendTests SOURCES gpuBackendTest.cu cpuGpuAgreementTest.cu gpuCompactionTest.cu LIBS sphSolver LABELS gpu)
endif()
