#include "particleFields.H"
#include <algorithm>
#include <cstring>

namespace sph
{
std::size_t fieldTypeSize(FieldType t)
{
    switch (t)
    {
        case FieldType::int8: return 1;
        case FieldType::int32: return 4;
        case FieldType::int64: return 8;
        case FieldType::float32: return 4;
        case FieldType::float64: return 8;
    }
    return 1;
}

const char* fieldTypeName(FieldType t)
{
    switch (t)
    {
        case FieldType::int8: return "int8";
        case FieldType::int32: return "int32";
        case FieldType::int64: return "int64";
        case FieldType::float32: return "float32";
        case FieldType::float64: return "float64";
    }
    return "?";
}

void ParticleFields::resize(std::size_t n)
{
    for (auto& f : fields_)
    {
        const std::size_t es = fieldTypeSize(f.type);
        std::vector<unsigned char> nb(f.components * n * es, 0);
        const std::size_t keep = std::min(n, count_);
        for (int k = 0; k < f.components; ++k)
            std::memcpy(nb.data() + k * n * es, f.bytes.data() + k * count_ * es, keep * es);
        f.bytes.swap(nb);
    }
    count_ = n;
}

FieldArray& ParticleFields::addRaw(const std::string& name, FieldType type, int components)
{
    if (FieldArray* f = find(name))
    {
        if (f->type != type || f->components != components)
            throw FatalError("Field redefined", "field '" + name + "' already exists with another type or size");
        return *f;
    }
    FieldArray f;
    f.name = name;
    f.type = type;
    f.components = components;
    f.bytes.assign(components * count_ * fieldTypeSize(type), 0);
    fields_.push_back(std::move(f));
    return fields_.back();
}

const FieldArray* ParticleFields::find(const std::string& name) const
{
    for (const auto& f : fields_) if (f.name == name) return &f;
    return nullptr;
}

FieldArray* ParticleFields::find(const std::string& name)
{
    for (auto& f : fields_) if (f.name == name) return &f;
    return nullptr;
}

FieldArray& ParticleFields::field(const std::string& name)
{
    if (FieldArray* f = find(name)) return *f;
    throw FatalError("Missing field", "the particle state has no field '" + name + "'");
}

const FieldArray& ParticleFields::field(const std::string& name) const
{
    if (const FieldArray* f = find(name)) return *f;
    throw FatalError("Missing field", "the particle state has no field '" + name + "'");
}

void ParticleFields::remove(const std::string& name)
{
    fields_.erase(std::remove_if(fields_.begin(), fields_.end(),
                                 [&](const FieldArray& f) { return f.name == name; }),
                  fields_.end());
}

void ParticleFields::compact(const std::vector<char>& keep)
{
    std::size_t n = 0;
    for (char k : keep) n += (k != 0);
    for (auto& f : fields_)
    {
        const std::size_t es = fieldTypeSize(f.type);
        std::vector<unsigned char> nb(f.components * n * es);
        for (int c = 0; c < f.components; ++c)
        {
            std::size_t j = 0;
            for (std::size_t i = 0; i < count_; ++i)
                if (keep[i])
                    std::memcpy(nb.data() + (c * n + j++) * es, f.bytes.data() + (c * count_ + i) * es, es);
        }
        f.bytes.swap(nb);
    }
    count_ = n;
}

void ParticleFields::append(const ParticleFields& other)
{
    const std::size_t n0 = count_, n1 = other.count_;
    resize(n0 + n1);
    for (auto& f : fields_)
    {
        const FieldArray& o = other.field(f.name);
        if (o.type != f.type || o.components != f.components)
            throw FatalError("Field mismatch", "cannot append field '" + f.name + "' of another type");
        const std::size_t es = fieldTypeSize(f.type);
        for (int c = 0; c < f.components; ++c)
            std::memcpy(f.bytes.data() + (c * (n0 + n1) + n0) * es, o.bytes.data() + c * n1 * es, n1 * es);
    }
}

bool ParticleFields::identical(const ParticleFields& other) const
{
    if (count_ != other.count_ || fields_.size() != other.fields_.size()) return false;
    for (const auto& f : fields_)
    {
        const FieldArray* o = other.find(f.name);
        if (!o || o->type != f.type || o->components != f.components || o->bytes != f.bytes) return false;
    }
    return true;
}
}
