// Host-side particle state: an ordered set of named, typed per-particle arrays
// (structure of arrays; a vector field of c components stores component k of
// particle i at [k*count + i]). Everything that is written to disk, read back
// for restart, or mirrored on the device lives here, so later physics adds a
// field by name and output/restart pick it up without change.
#pragma once
#include "fatalError.H"
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace sph
{
enum class FieldType : std::uint8_t { int8, int32, int64, float32, float64 };

template <class T> constexpr FieldType fieldTypeOf();
template <> constexpr FieldType fieldTypeOf<std::int8_t>() { return FieldType::int8; }
template <> constexpr FieldType fieldTypeOf<std::int32_t>() { return FieldType::int32; }
template <> constexpr FieldType fieldTypeOf<std::int64_t>() { return FieldType::int64; }
template <> constexpr FieldType fieldTypeOf<float>() { return FieldType::float32; }
template <> constexpr FieldType fieldTypeOf<double>() { return FieldType::float64; }

std::size_t fieldTypeSize(FieldType t);
const char* fieldTypeName(FieldType t);

struct FieldArray
{
    std::string name;
    FieldType type = FieldType::float64;
    int components = 1;
    std::vector<unsigned char> bytes;  // components * count * fieldTypeSize(type)

    std::size_t count() const { return bytes.size() / (components * fieldTypeSize(type)); }
    template <class T> T* data() { check<T>(); return reinterpret_cast<T*>(bytes.data()); }
    template <class T> const T* data() const { check<T>(); return reinterpret_cast<const T*>(bytes.data()); }
    // component k of all particles
    template <class T> T* component(int k) { return data<T>() + std::size_t(k) * count(); }
    template <class T> const T* component(int k) const { return data<T>() + std::size_t(k) * count(); }

private:
    template <class T> void check() const
    {
        if (fieldTypeOf<std::remove_cv_t<T>>() != type)
            throw FatalError("Field type mismatch", "field '" + name + "' holds " +
                             fieldTypeName(type) + ", requested " +
                             fieldTypeName(fieldTypeOf<std::remove_cv_t<T>>()));
    }
};

class ParticleFields
{
public:
    explicit ParticleFields(std::size_t count = 0) : count_(count) {}

    std::size_t count() const { return count_; }
    // resize every field (new entries zero)
    void resize(std::size_t n);

    // add a zero-initialised field; adding an existing name with the same type
    // and components returns it, otherwise it is an error
    template <class T> T* add(const std::string& name, int components = 1)
    {
        return reinterpret_cast<T*>(addRaw(name, fieldTypeOf<T>(), components).bytes.data());
    }
    FieldArray& addRaw(const std::string& name, FieldType type, int components);

    bool has(const std::string& name) const { return find(name) != nullptr; }
    const FieldArray* find(const std::string& name) const;
    FieldArray* find(const std::string& name);
    FieldArray& field(const std::string& name);             // error if missing
    const FieldArray& field(const std::string& name) const; // error if missing
    template <class T> T* get(const std::string& name) { return field(name).template data<T>(); }
    template <class T> const T* get(const std::string& name) const { return field(name).template data<T>(); }
    void remove(const std::string& name);

    const std::vector<FieldArray>& fields() const { return fields_; }
    std::vector<FieldArray>& fields() { return fields_; }

    // keep only particles with keep[i] != 0, in order
    void compact(const std::vector<char>& keep);
    // append all particles of another set with the same fields
    void append(const ParticleFields& other);
    // exact byte equality of every field (for restart and round-trip tests)
    bool identical(const ParticleFields& other) const;

private:
    std::size_t count_;
    std::vector<FieldArray> fields_;
};

// Names of the core fields every state has (written by blockParticles).
namespace fieldName
{
inline constexpr const char* position = "position";  // real x3
inline constexpr const char* velocity = "velocity";  // real x3
inline constexpr const char* density = "density";    // real
inline constexpr const char* pressure = "pressure";  // real
inline constexpr const char* mass = "mass";          // real
inline constexpr const char* kind = "kind";          // int8, ParticleKind
inline constexpr const char* body = "body";          // int32, index into the case's bodies (-1: none)
inline constexpr const char* material = "material";  // int32, index into materials (-1: none)
inline constexpr const char* tag = "tag";            // int32, bit flags (ParticleTag)
inline constexpr const char* id = "id";              // int64, global particle id, stable for life

// fields of solid particles (zero elsewhere): blockParticles writes the load of
// traction zones, the solver adds the others (solver/solidModel.H)
inline constexpr const char* tractionStress = "tractionStress";        // real x3, prescribed stress vector [Pa]
inline constexpr const char* deviatoricStress = "deviatoricStress";    // real x6 (xx yy zz xy yz xz) [Pa]
inline constexpr const char* strain = "strain";                        // real x6, integrated strain rate
inline constexpr const char* referencePosition = "referencePosition";  // real x3, X at t = 0
inline constexpr const char* springSlot = "springSlot";                // int32, pseudo-spring slot, -1: none
inline constexpr const char* displacement = "displacement";            // real x3, u = x - X (with fracture)
inline constexpr const char* brokenSpringMask = "brokenSpringMask";    // int32, bit k: k-th spring broken (fracture)
inline constexpr const char* damage = "damage";                        // real, D_i = broken / all springs (fracture)
// fields of structure particles in scenes with water (solver/couplingPasses.H)
inline constexpr const char* fluidForce = "fluidForce";                        // real x3, force of the water, eq. (24) [N]
inline constexpr const char* structureAcceleration = "structureAcceleration";  // real x3, a_a of eq. (9) [m/s^2]
}

// Bit flags in the "tag" field.
enum ParticleTag : std::int32_t
{
    tagClamped = 1 << 0,   // solid particle held fixed
    tagTraction = 1 << 1,  // solid particle carrying a traction-zone load
    tagProbe = 1 << 2      // particle chosen as a named probe point
};
}
