// CUDA backend of the dispatch layer: the same interface as HostExec
// (hostExec.H), included only by .cu translation units.
#pragma once
#include "hostDevice.H"
#include "fatalError.H"
#include <cstddef>
#include <string>
#include <cuda_runtime.h>
#include <thrust/execution_policy.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/reduce.h>
#include <thrust/scan.h>
#include <thrust/sort.h>
#include <thrust/transform_reduce.h>

namespace sph
{
void cudaCheck(cudaError_t e, const char* what);

template <class F>
__global__ void forEachKernel(std::size_t n, F f)
{
    const std::size_t i = std::size_t(blockIdx.x) * blockDim.x + threadIdx.x;
    if (i < n) f(i);
}

template <class T> struct FillFunctor
{
    T* dst;
    T value;
    __device__ void operator()(std::size_t i) const { dst[i] = value; }
};

struct CudaExec
{
    static constexpr const char* name = "gpu";
    static constexpr bool onDevice = true;
    static constexpr int blockSize = 256;

    // "CUDA, <GPU name>, compute capability x.y, N GiB"
    static std::string description();
    // true when a CUDA device can be used
    static bool available();

    template <class T> static T* allocate(std::size_t n)
    {
        T* p = nullptr;
        if (n) cudaCheck(cudaMalloc(&p, n * sizeof(T)), "cudaMalloc");
        return p;
    }
    template <class T> static void release(T* p) { if (p) cudaFree(p); }
    template <class T> static void toDevice(T* dst, const T* src, std::size_t n)
    {
        if (n) cudaCheck(cudaMemcpy(dst, src, n * sizeof(T), cudaMemcpyHostToDevice), "cudaMemcpy H2D");
    }
    template <class T> static void toHost(T* dst, const T* src, std::size_t n)
    {
        if (n) cudaCheck(cudaMemcpy(dst, src, n * sizeof(T), cudaMemcpyDeviceToHost), "cudaMemcpy D2H");
    }
    template <class T> static void copy(T* dst, const T* src, std::size_t n)
    {
        if (n) cudaCheck(cudaMemcpy(dst, src, n * sizeof(T), cudaMemcpyDeviceToDevice), "cudaMemcpy D2D");
    }
    template <class T> static void fill(T* dst, std::size_t n, T value)
    {
        forEach(n, FillFunctor<T>{dst, value});
    }

    template <class F> static void forEach(std::size_t n, const F& f)
    {
        if (!n) return;
        const unsigned blocks = unsigned((n + blockSize - 1) / blockSize);
        forEachKernel<<<blocks, blockSize>>>(n, f);
        cudaCheck(cudaGetLastError(), "kernel launch");
    }

    template <class K, class V> static void sortByKey(K* keys, V* values, std::size_t n)
    {
        thrust::stable_sort_by_key(thrust::device, keys, keys + n, values);
    }
    template <class T> static void exclusiveScan(const T* in, T* out, std::size_t n)
    {
        thrust::exclusive_scan(thrust::device, in, in + n, out);
    }
    template <class T, class F, class Op> static T transformReduce(std::size_t n, const F& f, T init, Op op)
    {
        return thrust::transform_reduce(thrust::device, thrust::counting_iterator<std::size_t>(0),
                                        thrust::counting_iterator<std::size_t>(n), f, init, op);
    }
    static void synchronize() { cudaCheck(cudaDeviceSynchronize(), "cudaDeviceSynchronize"); }
};
}
