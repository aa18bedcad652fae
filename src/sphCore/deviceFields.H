// Device mirror of a ParticleFields set: one backend buffer per named field,
// same component-major layout. Physics kernels take typed pointers from it;
// reorder() applies the neighbour grid's permutation to every field and
// compact() drops particles from every field, so a field added by any physics
// module follows the particles automatically.
#pragma once
#include "deviceArray.H"
#include "hostDevice.H"
#include "particleFields.H"
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace sph
{
namespace fieldsDetail
{
// dst particle i = src particle order[i], for every component (src holds
// nSrc particles, dst nDst)
template <class T>
struct GatherComponents
{
    const T* src;
    T* dst;
    const std::uint32_t* order;
    std::size_t nSrc, nDst;
    int components;
    SPH_HD void operator()(std::size_t i) const
    {
        const std::size_t from = order[i];
        for (int k = 0; k < components; ++k) dst[k * nDst + i] = src[k * nSrc + from];
    }
};

// order[offset[i]] = i for the kept particles (offset: exclusive scan of keep)
struct KeptOrder
{
    const std::uint32_t *keep, *offset;
    std::uint32_t* order;
    SPH_HD void operator()(std::size_t i) const
    {
        if (keep[i]) order[offset[i]] = std::uint32_t(i);
    }
};
}

template <class Exec>
class DeviceFields
{
public:
    void upload(const ParticleFields& host)
    {
        count_ = host.count();
        buffers_.clear();
        for (const FieldArray& f : host.fields())
        {
            Buffer b;
            b.name = f.name;
            b.type = f.type;
            b.components = f.components;
            b.data.upload(f.bytes.data(), f.bytes.size());
            buffers_.push_back(std::move(b));
        }
    }

    // copies every field back into 'host' (fields are created as needed)
    void download(ParticleFields& host) const { copyToHost(host, nullptr); }
    // copies back only the fields named in 'names' that exist (the in-loop
    // samplers' fields: the rest stays on the device)
    void download(ParticleFields& host, const std::vector<std::string>& names) const { copyToHost(host, &names); }

    std::size_t count() const { return count_; }
    bool has(const std::string& name) const { return find(name) != nullptr; }

    // adds a zero-filled field on the device (for state that physics creates)
    template <class T> T* add(const std::string& name, int components = 1)
    {
        if (Buffer* b = find(name))
        {
            if (b->type != fieldTypeOf<T>() || b->components != components)
                throw FatalError("Field redefined", "device field '" + name + "' exists with another type");
            return reinterpret_cast<T*>(b->data.data());
        }
        Buffer b;
        b.name = name;
        b.type = fieldTypeOf<T>();
        b.components = components;
        b.data.resize(count_ * components * sizeof(T));
        Exec::fill(b.data.data(), b.data.size(), static_cast<unsigned char>(0));
        buffers_.push_back(std::move(b));
        return reinterpret_cast<T*>(buffers_.back().data.data());
    }

    template <class T> T* get(const std::string& name, int component = 0)
    {
        Buffer& b = require(name, fieldTypeOf<T>());
        return reinterpret_cast<T*>(b.data.data()) + std::size_t(component) * count_;
    }

    // applies order (new position k takes old particle order[k]) to every field
    void reorder(const std::uint32_t* order)
    {
        std::size_t widest = 0;
        for (const Buffer& b : buffers_) widest = fieldTypeSize(b.type) > widest ? fieldTypeSize(b.type) : widest;
        spare_.resize(widest * count_);
        for (Buffer& b : buffers_)
        {
            switch (fieldTypeSize(b.type))
            {
                case 1: gather<std::int8_t>(b, order); break;
                case 4: gather<std::int32_t>(b, order); break;
                case 8: gather<std::int64_t>(b, order); break;
            }
        }
    }

    // Keeps the particles with keep[i] == 1 (each keep[i] is 0 or 1; a device
    // array of count() flags), in their order, in every field; returns the new
    // count. Stream compaction: an exclusive scan of keep gives each kept
    // particle its new index, then every field is gathered into the shorter order.
    std::size_t compact(const std::uint32_t* keep)
    {
        const std::size_t n = count_;
        if (n == 0) return 0;
        DeviceArray<std::uint32_t, Exec> offset(n);
        Exec::exclusiveScan(keep, offset.data(), n);
        std::uint32_t last[2];
        Exec::toHost(&last[0], offset.data() + n - 1, 1);
        Exec::toHost(&last[1], keep + n - 1, 1);
        const std::size_t kept = std::size_t(last[0]) + std::size_t(last[1]);
        if (kept == n) return n;
        DeviceArray<std::uint32_t, Exec> order(kept);
        Exec::forEach(n, fieldsDetail::KeptOrder{keep, offset.data(), order.data()});
        select(order.data(), kept);
        return kept;
    }

    // Keeps the particles order[0..kept) (new particle k is old order[k]) in
    // every field: a gather into shorter buffers.
    void select(const std::uint32_t* order, std::size_t kept)
    {
        for (Buffer& b : buffers_)
        {
            const std::size_t typeSize = fieldTypeSize(b.type);
            DeviceArray<unsigned char, Exec> shorter(kept * std::size_t(b.components) * typeSize);
            switch (typeSize)
            {
                case 1: gatherInto<std::int8_t>(b, order, shorter, kept); break;
                case 4: gatherInto<std::int32_t>(b, order, shorter, kept); break;
                case 8: gatherInto<std::int64_t>(b, order, shorter, kept); break;
            }
            std::swap(b.data, shorter);
        }
        count_ = kept;
        spare_ = DeviceArray<unsigned char, Exec>();  // reorder()'s spare had the old size
    }

    std::size_t deviceBytes() const
    {
        std::size_t s = 0;
        for (const Buffer& b : buffers_) s += b.data.bytes();
        s += spare_.bytes();
        return s;
    }

private:
    void copyToHost(ParticleFields& host, const std::vector<std::string>* names) const
    {
        host = ParticleFields(count_);
        for (const Buffer& b : buffers_)
        {
            if (names && std::find(names->begin(), names->end(), b.name) == names->end()) continue;
            FieldArray& f = host.addRaw(b.name, b.type, b.components);
            b.data.download(f.bytes.data());
        }
    }
    struct Buffer
    {
        std::string name;
        FieldType type;
        int components;
        DeviceArray<unsigned char, Exec> data;
    };

    Buffer* find(const std::string& name)
    {
        for (Buffer& b : buffers_) if (b.name == name) return &b;
        return nullptr;
    }
    const Buffer* find(const std::string& name) const
    {
        for (const Buffer& b : buffers_) if (b.name == name) return &b;
        return nullptr;
    }
    Buffer& require(const std::string& name, FieldType type)
    {
        Buffer* b = find(name);
        if (!b) throw FatalError("Missing field", "the device state has no field '" + name + "'");
        if (b->type != type)
            throw FatalError("Field type mismatch", "device field '" + name + "' holds " + fieldTypeName(b->type));
        return *b;
    }

    // One spare buffer, one component of the widest type (8 bytes a
    // particle with the int64 ids), serves every gather: a field that fits
    // is gathered into it whole and copied back, a larger one component by
    // component (one extra pass over the fields instead of a spare copy of
    // the largest field).
    template <class T> void gather(Buffer& b, const std::uint32_t* order)
    {
        const int perPass = b.data.size() <= spare_.size() ? b.components : 1;
        const std::size_t bytes = std::size_t(perPass) * count_ * sizeof(T);
        for (int k = 0; k < b.components; k += perPass)
        {
            T* part = reinterpret_cast<T*>(b.data.data()) + std::size_t(k) * count_;
            Exec::forEach(count_, fieldsDetail::GatherComponents<T>{part, reinterpret_cast<T*>(spare_.data()), order,
                                                                  count_, count_, perPass});
            Exec::copy(reinterpret_cast<unsigned char*>(part), spare_.data(), bytes);
        }
    }
    template <class T>
    void gatherInto(const Buffer& b, const std::uint32_t* order, DeviceArray<unsigned char, Exec>& dst,
                    std::size_t kept) const
    {
        Exec::forEach(kept, fieldsDetail::GatherComponents<T>{reinterpret_cast<const T*>(b.data.data()),
                                                             reinterpret_cast<T*>(dst.data()), order, count_,
                                                             kept, b.components});
    }

    std::size_t count_ = 0;
    std::vector<Buffer> buffers_;
    DeviceArray<unsigned char, Exec> spare_;  // of reorder()
};
}
