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

// D_i = broken springs / springs of particle i, over its CSR range [begin, end);
// 0 for a particle without springs (nothing to break)
SPH_HD SPH_INLINE real damage(const std::uint8_t* state, std::int32_t begin, std::int32_t end)
{
    if (end <= begin) return real(0);
    std::int32_t broken = 0;
    for (std::int32_t s = begin; s < end; ++s) broken += state[s] == 0 ? 1 : 0;
    return real(broken) / real(end - begin);
}
}
