#include "fractureSummary.H"
#include "sphCore/particleKind.H"
#include "stateFieldAccess.H"
#include <algorithm>
#include <bitset>
#include <cstdint>

namespace sph
{
std::uint64_t brokenSpringBits(const FieldArray& mask, std::size_t i)
{
    switch (mask.type)
    {
        case FieldType::int8: return std::uint8_t(mask.data<std::int8_t>()[i]);
        case FieldType::int32: return std::uint32_t(mask.data<std::int32_t>()[i]);
        case FieldType::int64: return std::uint64_t(mask.data<std::int64_t>()[i]);
        case FieldType::float32:
        case FieldType::float64: break;
    }
    throw FatalError("Bad field type", "field '" + mask.name + "' holds " + fieldTypeName(mask.type) +
                                           ", expected an integer bit mask of broken pseudo-springs (int32)");
}

int brokenSpringCount(const FieldArray& mask, std::size_t i)
{
    return int(std::bitset<64>(brokenSpringBits(mask, i)).count());
}

FractureSummary summariseFracture(const ParticleFields& fields, double damageThreshold)
{
    FractureSummary s;
    const FieldArray* kind = fields.find(fieldName::kind);
    const FieldArray* damage = fields.find(damageFieldName);
    const FieldArray* mask = fields.find(brokenSpringMaskFieldName);
    s.hasDamage = damage != nullptr;
    s.hasBrokenSpringMask = mask != nullptr;
    long long brokenEnds = 0;
    double sum = 0;
    for (std::size_t i = 0; i < fields.count(); ++i)
    {
        if (kind && valueAsDouble(*kind, 0, i) != double(std::int8_t(ParticleKind::solid))) continue;
        ++s.solidParticles;
        if (damage)
        {
            const double d = valueAsDouble(*damage, 0, i);
            sum += d;
            s.maxDamage = std::max(s.maxDamage, d);
            if (d > damageThreshold) ++s.damagedParticles;
        }
        if (mask) brokenEnds += brokenSpringCount(*mask, i);
    }
    s.brokenSprings = brokenEnds / 2;
    if (s.solidParticles)
    {
        s.damagedFraction = double(s.damagedParticles) / double(s.solidParticles);
        s.meanDamage = sum / double(s.solidParticles);
    }
    return s;
}
}
