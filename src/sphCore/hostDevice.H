// Host/device qualifier macro and the floating-point type of the build.
// Every physics functor is written once with SPH_HD and runs unchanged in the
// OpenMP loop (host compiler) and in a CUDA kernel (nvcc).
#pragma once

#if defined(__CUDACC__)
#define SPH_HD __host__ __device__
#define SPH_INLINE __forceinline__
#else
#define SPH_HD
#define SPH_INLINE inline
#endif

#ifndef SPH_REAL
#define SPH_REAL float
#endif

namespace sph
{
// Working precision of particle state and arithmetic (CMake option SPH_PRECISION).
using real = SPH_REAL;
}
