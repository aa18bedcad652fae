// What the fracture fields of one state say (paper section 3.3):
//   damage            real per particle, D_i = broken / all pseudo-springs of i
//   brokenSpringMask  int32 per particle, bit j set when pseudo-spring j of i
//                     is broken; its popcount is the broken springs of i, and
//                     as every spring has two ends the state's broken springs
//                     are the sum of the popcounts / 2
// Either may be absent; only solid particles (kind field) are counted.
#pragma once
#include "sphCore/particleFields.H"
#include <cstddef>
#include <cstdint>

namespace sph
{
inline constexpr const char* damageFieldName = "damage";
inline constexpr const char* brokenSpringMaskFieldName = "brokenSpringMask";

struct FractureSummary
{
    bool hasDamage = false, hasBrokenSpringMask = false;
    std::size_t solidParticles = 0;
    std::size_t damagedParticles = 0;  // D > damageThreshold
    double damagedFraction = 0;        // damagedParticles / solidParticles
    double maxDamage = 0, meanDamage = 0;
    long long brokenSprings = 0;       // from brokenSpringMask
    bool hasFractureFields() const { return hasDamage || hasBrokenSpringMask; }
};

// The broken-spring bits of particle i (an integer field; FatalError naming
// the field if it holds reals).
std::uint64_t brokenSpringBits(const FieldArray& brokenSpringMask, std::size_t i);
// Broken springs of particle i: the popcount of its mask.
int brokenSpringCount(const FieldArray& brokenSpringMask, std::size_t i);

FractureSummary summariseFracture(const ParticleFields& fields, double damageThreshold);
}
