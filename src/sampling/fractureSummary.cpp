#include "fractureSummary.H"
#include "sphCore/particleKind.H"
#include "stateFieldAccess.H"
#include <algorithm>
#include <cstdint>

namespace sph
{
FractureSummary summariseFracture(const ParticleFields& fields, double damageThreshold)
{
    FractureSummary s;
    const FieldArray* kind = fields.find(fieldName::kind);
    const FieldArray* damage = fields.find(damageFieldName);
    const FieldArray* broken = fields.find(brokenSpringsFieldName);
    s.hasDamage = damage != nullptr;
    s.hasBrokenSprings = broken != nullptr;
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
        if (broken) brokenEnds += (long long)valueAsDouble(*broken, 0, i);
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
