// Owning array in the memory of an execution backend (host for HostExec,
// GPU for CudaExec). Move-only; no implicit host<->device traffic.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

namespace sph
{
template <class T, class Exec>
class DeviceArray
{
public:
    DeviceArray() = default;
    explicit DeviceArray(std::size_t n) { resize(n); }
    ~DeviceArray() { Exec::release(ptr_); }
    DeviceArray(const DeviceArray&) = delete;
    DeviceArray& operator=(const DeviceArray&) = delete;
    DeviceArray(DeviceArray&& o) noexcept : ptr_(o.ptr_), n_(o.n_) { o.ptr_ = nullptr; o.n_ = 0; }
    DeviceArray& operator=(DeviceArray&& o) noexcept
    {
        std::swap(ptr_, o.ptr_);
        std::swap(n_, o.n_);
        return *this;
    }

    // contents are lost when the size changes
    void resize(std::size_t n)
    {
        if (n == n_) return;
        Exec::release(ptr_);
        ptr_ = Exec::template allocate<T>(n);
        n_ = n;
    }
    // at least n elements: grows to n and an eighth more when shorter, never
    // shrinks (for sizes that vary a little from step to step: no
    // reallocation each step); contents are lost when it grows
    void growTo(std::size_t n)
    {
        if (n > n_) resize(n + n / 8);
    }
    void upload(const T* host, std::size_t n) { resize(n); Exec::toDevice(ptr_, host, n); }
    void upload(const std::vector<T>& host) { upload(host.data(), host.size()); }
    void download(T* host) const { Exec::toHost(host, ptr_, n_); }
    std::vector<T> download() const { std::vector<T> h(n_); download(h.data()); return h; }

    T* data() { return ptr_; }
    const T* data() const { return ptr_; }
    std::size_t size() const { return n_; }
    std::size_t bytes() const { return n_ * sizeof(T); }

private:
    T* ptr_ = nullptr;
    std::size_t n_ = 0;
};
}
