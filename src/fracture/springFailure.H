// Brittle failure of pseudo-springs and the damage index (paper section 3.3).
// A spring's interaction level f_ij is 1 while intact and drops to 0 for good
// once its strain reaches the failure strain (tension only: compression never
// breaks a spring, and a broken spring never heals).
#pragma once
#include "sphCore/hostDevice.H"
#include <cstdint>

namespace sph
{
struct SpringFailure
{
    real failureStrain;  // eps_f^max (paper: 0.01 for the pre-notched obstacle)

    // f_ij after a step with strain eps_ij: 0 if already 0 or eps_ij >= failureStrain
    // (a NaN strain breaks the spring)
    SPH_HD std::uint8_t operator()(std::uint8_t state, real strain) const
    {
        return (state != 0 && strain < failureStrain) ? std::uint8_t(1) : std::uint8_t(0);
    }
};

// number of set bits
SPH_HD SPH_INLINE int bitCount(std::uint32_t v)
{
#ifdef __CUDA_ARCH__
    return __popc(v);
#else
    return __builtin_popcount(v);
#endif
}

// D_i = broken springs / springs of particle i, from its broken-spring mask
// (springNetworkView.H); 0 for a particle without springs (nothing to break)
SPH_HD SPH_INLINE real damageOfMask(std::uint32_t brokenMask, int springs)
{
    return springs > 0 ? real(bitCount(brokenMask)) / real(springs) : real(0);
}

// Fewer intact springs than the corner particle of an intact lattice block
// has: no meaningful corrected gradient (solver/solidPasses.H), a fragment
// (breakSprings.H, DetachFragments)
inline constexpr int minIntactSprings = 7;

// intact springs of a particle of damage D = broken / springs
SPH_HD SPH_INLINE int intactSpringsOfDamage(real damage, int springs)
{
    return springs - int(damage * real(springs) + real(0.5));
}
}
