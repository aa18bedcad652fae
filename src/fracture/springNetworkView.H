// Device view of the pseudo-spring network (fracture/pseudoSpringNetwork.H)
// while the particles are re-sorted every step. The network is built once,
// over "spring slots": slot s is a solid particle's position in the network,
// kept for life in its "springSlot" field. After each sort, indexOfSlot[s]
// gives the current index of that particle (-1 once it left the domain), so
// the CSR arrays are never rebuilt or permuted.
//
// Interaction levels (paper section 3.3): f_ij = 0 where bit k of the
// particle's broken-spring mask is set (k: the spring's rank in its CSR
// range), 1 otherwise; without fracture there is no mask and every spring is
// intact.
#pragma once
#include "sphCore/hostDevice.H"
#include <cstddef>
#include <cstdint>

namespace sph
{
struct SpringNetworkView
{
    const std::int32_t* offsets;      // per slot: CSR range, nSlots + 1
    const std::int32_t* partner;      // per spring: slot of the other end
    const std::int32_t* slot;         // per particle: its slot, -1 for particles without springs
    const std::int32_t* indexOfSlot;  // per slot: the particle's current index, -1 once removed
    const std::int32_t* brokenMask;   // per particle: bit k set = k-th spring broken; nullptr: no fracture

    SPH_HD bool intact(std::size_t i, int k) const
    {
        return brokenMask == nullptr || ((std::uint32_t(brokenMask[i]) >> k) & 1u) == 0u;
    }

    // f(j, k, present) for each spring k of particle i; j is the partner's
    // current index, present false (j undefined) once the partner was removed
    template <class F>
    SPH_HD void forEachSpring(std::size_t i, F&& f) const
    {
        const std::int32_t s = slot[i];
        if (s < 0) return;
        const std::int32_t begin = offsets[s], end = offsets[s + 1];
        for (std::int32_t k = begin; k < end; ++k)
        {
            const std::int32_t j = indexOfSlot[partner[k]];
            f(std::size_t(j < 0 ? 0 : j), int(k - begin), j >= 0);
        }
    }

    // f(j, k) for each intact spring of i whose partner is present: the
    // neighbour set of the solid's sums (eqs. 20-22)
    template <class F>
    SPH_HD void forEachIntactSpring(std::size_t i, F&& f) const
    {
        forEachSpring(i, [&](std::size_t j, int k, bool present) {
            if (present && intact(i, k)) f(j, k);
        });
    }

    SPH_HD int springCount(std::size_t i) const
    {
        const std::int32_t s = slot[i];
        return s < 0 ? 0 : int(offsets[s + 1] - offsets[s]);
    }
};
}
