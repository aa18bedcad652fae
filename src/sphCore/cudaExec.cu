#include "cudaExec.cuh"

namespace sph
{
void cudaCheck(cudaError_t e, const char* what)
{
    if (e != cudaSuccess)
        throw FatalError("CUDA error", std::string(what) + ": " + cudaGetErrorString(e));
}

bool CudaExec::available()
{
    int n = 0;
    return cudaGetDeviceCount(&n) == cudaSuccess && n > 0;
}

std::string CudaExec::description()
{
    int dev = 0;
    cudaCheck(cudaGetDevice(&dev), "cudaGetDevice");
    cudaDeviceProp p{};
    cudaCheck(cudaGetDeviceProperties(&p, dev), "cudaGetDeviceProperties");
    char buf[256];
    snprintf(buf, sizeof buf, "CUDA, %s, compute capability %d.%d, %.1f GiB", p.name, p.major, p.minor,
             double(p.totalGlobalMem) / (1024.0 * 1024.0 * 1024.0));
    return buf;
}
}
