// Device mirror of a ParticleFields set: one backend buffer per named field,
// same component-major layout. Physics kernels take typed pointers from it;
// reorder() applies the neighbour grid's permutation to every field, so a
// field added by any physics module follows the particles automatically.
#pragma once
#include "deviceArray.H"
#include "hostDevice.H"
#include "particleFields.H"
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sph
{
namespace fieldsDetail
{
template <class T>
struct GatherComponents
{
    const T* src;
    T* dst;
    const std::uint32_t* order;
    std::size_t n;
    int components;
    SPH_HD void operator()(std::size_t i) const
    {
        const std::size_t from = order[i];
        for (int k = 0; k < components; ++k) dst[k * n + i] = src[k * n + from];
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
    void download(ParticleFields& host) const
    {
        host = ParticleFields(count_);
        for (const Buffer& b : buffers_)
        {
            FieldArray& f = host.addRaw(b.name, b.type, b.components);
            b.data.download(f.bytes.data());
        }
    }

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

    std::size_t deviceBytes() const
    {
        std::size_t s = 0;
        for (const Buffer& b : buffers_) s += b.data.bytes();
        for (const auto& kv : scratch_) s += kv.second.bytes();
        return s;
    }

private:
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

    // gathers into a scratch buffer of the same byte size, then swaps: one
    // spare buffer per distinct field size, reused every step
    template <class T> void gather(Buffer& b, const std::uint32_t* order)
    {
        const std::size_t bytes = b.data.size();
        DeviceArray<unsigned char, Exec>& spare = scratch_[bytes];
        spare.resize(bytes);
        Exec::forEach(count_, fieldsDetail::GatherComponents<T>{reinterpret_cast<const T*>(b.data.data()),
                                                               reinterpret_cast<T*>(spare.data()), order,
                                                               count_, b.components});
        std::swap(b.data, spare);
    }

    std::size_t count_ = 0;
    std::vector<Buffer> buffers_;
    std::map<std::size_t, DeviceArray<unsigned char, Exec>> scratch_;
};
}
