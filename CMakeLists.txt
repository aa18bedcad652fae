cmake_minimum_required(VERSION 3.24)
project(sphFsiFoam VERSION 0.1.0 LANGUAGES C CXX)

# ---- options ---------------------------------------------------------------
option(SPH_ENABLE_CUDA "Build the CUDA backend when nvcc is found" ON)
set(SPH_PRECISION "single" CACHE STRING "Working precision of particle state: single or double")
set_property(CACHE SPH_PRECISION PROPERTY STRINGS single double)
set(SPH_CUDA_ARCH "90" CACHE STRING "CUDA architectures (CMAKE_CUDA_ARCHITECTURES), default sm_90 (H100)")
# The CPU instruction set of the host code (the CPU backend and every
# application): -march=SPH_CPU_ARCH. The default x86-64-v3 (AVX2, FMA: Intel
# since 2013, AMD since 2015) took 19 % fewer instructions than the
# compiler's baseline for the walled breaking-obstacle slice on the
# development VM (docs/performance.md); "native" tunes for the building
# machine only; an empty value keeps the compiler's default (the default on
# a CPU that is not x86-64, and the choice for a machine without AVX2).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(SPH_CPU_ARCH_DEFAULT "x86-64-v3")
else()
  set(SPH_CPU_ARCH_DEFAULT "")
endif()
set(SPH_CPU_ARCH "${SPH_CPU_ARCH_DEFAULT}" CACHE STRING
  "CPU instruction set of the host code, -march=SPH_CPU_ARCH (x86-64-v3, native, ...; empty: the compiler's default)")
option(SPH_BUILD_TESTS "Build the test suite" ON)
option(SPH_BUILD_FUZZER "Build the libFuzzer target for the dictionary parser (needs clang)" OFF)
# C++ compiles through ccache when it is installed: a second build directory
# of the same sources (bin/testSuite's CUDA variant after the CPU one) gets
# the objects of every source whose preprocessed text is the same
option(SPH_USE_CCACHE "Compile C++ through ccache when it is found" ON)
if(SPH_USE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(SPH_CCACHE_PROGRAM ccache)
  if(SPH_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${SPH_CCACHE_PROGRAM}")
  endif()
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# ---- dependencies ----------------------------------------------------------
find_package(OpenMP REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CUDAToolkit REQUIRED)   # Thrust/CUB headers (CCCL) for both backends

# CCCL (Thrust, CUB, libcu++) lives under the toolkit's include/cccl
find_path(SPH_CCCL_INCLUDE thrust/sort.h
  HINTS ${CUDAToolkit_INCLUDE_DIRS} PATH_SUFFIXES cccl REQUIRED)

set(SPH_HAVE_CUDA OFF)
if(SPH_ENABLE_CUDA)
  include(CheckLanguage)
  check_language(CUDA)
  if(CMAKE_CUDA_COMPILER)
    if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
      set(CMAKE_CUDA_ARCHITECTURES ${SPH_CUDA_ARCH})
    endif()
    enable_language(CUDA)
    set(CMAKE_CUDA_STANDARD 17)
    set(SPH_HAVE_CUDA ON)
  endif()
endif()
message(STATUS "sphFsiFoam: CUDA backend ${SPH_HAVE_CUDA}, precision ${SPH_PRECISION}, CPU -march=${SPH_CPU_ARCH}, "
               "${CMAKE_GENERATOR}, compiler launcher '${CMAKE_CXX_COMPILER_LAUNCHER}'")

if(SPH_PRECISION STREQUAL "double")
  set(SPH_REAL_TYPE double)
elseif(SPH_PRECISION STREQUAL "single")
  set(SPH_REAL_TYPE float)
else()
  message(FATAL_ERROR "SPH_PRECISION must be single or double, not '${SPH_PRECISION}'")
endif()

# Settings every target of the suite shares
add_library(sphBuildSettings INTERFACE)
target_include_directories(sphBuildSettings INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_include_directories(sphBuildSettings SYSTEM INTERFACE ${SPH_CCCL_INCLUDE})
target_compile_definitions(sphBuildSettings INTERFACE
  SPH_REAL=${SPH_REAL_TYPE}
  SPH_ETC_DIR="${PROJECT_SOURCE_DIR}/etc"
  SPH_VERSION="${PROJECT_VERSION}"
  $<$<COMPILE_LANGUAGE:CXX>:THRUST_DEVICE_SYSTEM=THRUST_DEVICE_SYSTEM_OMP>)
target_compile_options(sphBuildSettings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wno-unused-parameter>
  $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -Xcompiler=-fopenmp>)
target_link_libraries(sphBuildSettings INTERFACE OpenMP::OpenMP_CXX)
if(SPH_CPU_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=${SPH_CPU_ARCH}" SPH_CPU_ARCH_SUPPORTED)
  if(NOT SPH_CPU_ARCH_SUPPORTED)
    message(FATAL_ERROR "SPH_CPU_ARCH: ${CMAKE_CXX_COMPILER} does not accept -march=${SPH_CPU_ARCH}; "
                        "set -DSPH_CPU_ARCH= (the compiler's default) or another instruction set")
  endif()
  target_compile_options(sphBuildSettings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-march=${SPH_CPU_ARCH}>)
endif()
target_compile_definitions(sphBuildSettings INTERFACE SPH_CPU_ARCH="${SPH_CPU_ARCH}")
if(SPH_HAVE_CUDA)
  target_compile_definitions(sphBuildSettings INTERFACE SPH_HAVE_CUDA=1)
endif()

if(SPH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_subdirectory(src)
add_subdirectory(applications)
if(SPH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
