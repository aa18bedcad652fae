// OpenMP backend of the dispatch layer. Same interface as CudaExec
// (cudaExec.cuh): allocation, copies, a parallel loop over a functor, and
// sort/scan/reduce from Thrust's OpenMP system. Physics functors are launched
// only through this interface, so one source serves both backends.
#pragma once
#include "hostDevice.H"
#include <cstddef>
#include <cstring>
#include <string>
#include <thrust/reduce.h>
#include <thrust/scan.h>
#include <thrust/sort.h>
#include <thrust/system/omp/execution_policy.h>
#include <thrust/transform_reduce.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/functional.h>

namespace sph
{
struct HostExec
{
    static constexpr const char* name = "cpu";
    static constexpr bool onDevice = false;

    // "OpenMP, N threads"
    static std::string description();

    template <class T> static T* allocate(std::size_t n) { return n ? new T[n] : nullptr; }
    template <class T> static void release(T* p) { delete[] p; }
    template <class T> static void toDevice(T* dst, const T* src, std::size_t n) { if (n) std::memcpy(dst, src, n * sizeof(T)); }
    template <class T> static void toHost(T* dst, const T* src, std::size_t n) { if (n) std::memcpy(dst, src, n * sizeof(T)); }
    template <class T> static void copy(T* dst, const T* src, std::size_t n) { if (n) std::memcpy(dst, src, n * sizeof(T)); }
    template <class T> static void fill(T* dst, std::size_t n, T value)
    {
        forEach(n, [=](std::size_t i) { dst[i] = value; });
    }

    // f(i) for i in [0, n), in parallel. Each thread calls its own copy of
    // f: the functor's pointers and sizes then stay in registers, where
    // through a reference they are reloaded after every store (which might
    // alias them) - a gather of one field took 28 instructions an element.
    template <class F> static void forEach(std::size_t n, const F& f)
    {
        const long long m = static_cast<long long>(n);
#pragma omp parallel
        {
            const F local = f;
#pragma omp for schedule(static)
            for (long long i = 0; i < m; ++i) local(static_cast<std::size_t>(i));
        }
    }

    // sort keys ascending and permute values with them (stable)
    template <class K, class V> static void sortByKey(K* keys, V* values, std::size_t n)
    {
        thrust::stable_sort_by_key(thrust::omp::par, keys, keys + n, values);
    }
    template <class T> static void exclusiveScan(const T* in, T* out, std::size_t n)
    {
        thrust::exclusive_scan(thrust::omp::par, in, in + n, out);
    }
    // reduce op(f(i)) over i in [0, n)
    template <class T, class F, class Op> static T transformReduce(std::size_t n, const F& f, T init, Op op)
    {
        return thrust::transform_reduce(thrust::omp::par, thrust::counting_iterator<std::size_t>(0),
                                        thrust::counting_iterator<std::size_t>(n), f, init, op);
    }
    static void synchronize() {}
};
}
