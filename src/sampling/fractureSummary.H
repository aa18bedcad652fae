// What the fracture fields of one state say (paper section 3.3):
//   damage         real per particle, D_i = broken / all pseudo-springs of i
//   brokenSprings  int32 per particle, broken springs of i; every spring has
//                  two ends, so the state's broken springs are the sum / 2
// Either may be absent; only solid particles (kind field) are counted.
#pragma once
#include "sphCore/particleFields.H"
#include <cstddef>

namespace sph
{
inline constexpr const char* damageFieldName = "damage";
inline constexpr const char* brokenSpringsFieldName = "brokenSprings";

struct FractureSummary
{
    bool hasDamage = false, hasBrokenSprings = false;
    std::size_t solidParticles = 0;
    std::size_t damagedParticles = 0;  // D > damageThreshold
    double damagedFraction = 0;        // damagedParticles / solidParticles
    double maxDamage = 0, meanDamage = 0;
    long long brokenSprings = 0;
    bool hasFractureFields() const { return hasDamage || hasBrokenSprings; }
};

FractureSummary summariseFracture(const ParticleFields& fields, double damageThreshold);
}
