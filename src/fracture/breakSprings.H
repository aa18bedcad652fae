// Per-particle fracture update, for HostExec/CudaExec::forEach over the
// particles: particle i evaluates the strain of each of its springs
// (springStrain.H), breaks those at or above the failure strain
// (springFailure.H) and writes its damage D_i. It writes only its own CSR range,
// and both stored directions of a spring compute the same strain bit for bit,
// so the two copies break in the same step with no race.
// Coordinates are component arrays (component k of particle i at [k*n + i]).
#pragma once
#include "fracture/springFailure.H"
#include "fracture/springStrain.H"
#include <cstddef>
#include <cstdint>

namespace sph
{
struct BreakSprings
{
    std::size_t n;                  // particle count (component stride)
    const real* reference;          // X, 3 components
    const real* displacement;       // u = x - X, 3 components
    const std::int32_t* offsets;    // CSR, n + 1
    const std::int32_t* partner;
    const real* restLength;         // r0 per spring
    std::uint8_t* state;            // f_ij per spring, updated in place
    real* damageOut;                // D_i, n
    SpringFailure failure;

    SPH_HD Vec3 at(const real* f, std::size_t i) const { return Vec3(f[i], f[n + i], f[2 * n + i]); }

    SPH_HD void operator()(std::size_t i) const
    {
        const Vec3 Xi = at(reference, i), ui = at(displacement, i);
        for (std::int32_t s = offsets[i]; s < offsets[i + 1]; ++s)
        {
            const std::size_t j = std::size_t(partner[s]);
            state[s] = failure(state[s], springStrain(Xi - at(reference, j), ui - at(displacement, j), restLength[s]));
        }
        damageOut[i] = damage(state, offsets[i], offsets[i + 1]);
    }
};
}
