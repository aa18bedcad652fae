// Owning wrapper of an HDF5 identifier (file, group, dataset, ...), closed
// with the matching H5?close on destruction, plus the one-time silencing of
// HDF5's own error printing (errors are reported as sph::FatalError instead).
#pragma once
#include <hdf5.h>
#include <utility>

namespace sph
{
class Hdf5Handle
{
public:
    using Closer = herr_t (*)(hid_t);
    Hdf5Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    ~Hdf5Handle() { close(); }
    Hdf5Handle(const Hdf5Handle&) = delete;
    Hdf5Handle& operator=(const Hdf5Handle&) = delete;
    Hdf5Handle(Hdf5Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
    Hdf5Handle& operator=(Hdf5Handle&&) = delete;

    hid_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }
    // closes now; false if HDF5 reports a failure (e.g. flushing a file)
    bool close()
    {
        const hid_t id = std::exchange(id_, H5I_INVALID_HID);
        return id < 0 || closer_(id) >= 0;
    }

private:
    hid_t id_;
    Closer closer_;
};

// Turns off HDF5's automatic error stack printing (idempotent).
inline void silenceHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
}
