// The structure side of the fluid-structure coupling (paper section 4):
// StructureLoads adds the force of the water, eq. (24), to the rates of the
// structure particles. Launched over the list of solid particles after the
// solid's own rates (SolidModel::rates) and the fluid passes (fluidRates.H),
// which computed the boundary state p_a, rho_a, m~_a of the structure
// particles near the water (WallExtrapolation). With solid sub-cycling the
// rates it completes are replaced by the sub-steps' (HeldFluidForce below).
// Per structure particle a it also writes
//   fluidForce             f_a^F [N] (zero for a particle without water around)
//   structureAcceleration  a_a, the total acceleration of this evaluation (zero
//                          for a clamped particle), which eq. (9) of the next
//                          evaluation uses
#pragma once
#include "fluidRates.H"
#include "sphCore/particleFields.H"

namespace sph::fluidPasses
{
// a <- a + f / m for structure particle a, and the structure acceleration
// eq. (9) sees (zero for a clamped particle)
struct ApplyStructureForce
{
    const std::int32_t* tag;
    real *ax, *ay, *az;
    real* acceleration;  // 3 n, structureAcceleration
    std::size_t n;
    SPH_HD void operator()(std::size_t a, const Vec3& force, real mass) const
    {
        const Vec3 total = Vec3(ax[a], ay[a], az[a]) + force * (real(1) / mass);
        ax[a] = total.x;
        ay[a] = total.y;
        az[a] = total.z;
        const Vec3 moving = (tag[a] & tagClamped) ? Vec3() : total;
        acceleration[a] = moving.x;
        acceleration[n + a] = moving.y;
        acceleration[2 * n + a] = moving.z;
    }
};

template <bool ArtificialVisc>
struct StructureLoads
{
    using Pair = FluidMomentumPairT<real, ArtificialVisc, false>;  // eq. (24) = eq. (23) seen from a
    StateView s;
    WendlandC2 kernel;
    Pair momentum;
    const CellIndex* solidList;
    const std::uint8_t* nearBoundary;  // particle-indexed (FlagNearBoundary)
    ApplyStructureForce apply;         // onto the solid's rates
    real* fluidForce;                  // 3 n

    struct Sum
    {
        const StructureLoads& pass;
        Vec3 va;
        real rhoa;
        FluidMomentumSumT<real> acc;
        SPH_HD void operator()(std::size_t i, real dx, real dy, real dz, real r2)
        {
            const StateView& s = pass.s;
            const Vec3 xai(dx, dy, dz);
            const Vec3 gradW = xai * pass.kernel.gradientFactor(sqrt(r2));
            const real rhoi = s.rho[i];
            pass.momentum.add(acc, xai, va - s.velocity(i), rhoa, rhoi, s.p[i] / (rhoi * rhoi), s.mass[i], SymMat3(),
                              gradW);
        }
    };

    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t a = solidList[k];
        Vec3 force;
        if (nearBoundary[a])
        {
            const real rhoa = s.structure.rho[a];
            Sum sum{*this, s.velocity(a), rhoa, FluidMomentumSumT<real>()};
            forEachLeadingNeighbour(s.grid, s.x, s.y, s.z, a, kernel.supportRadius(), sum);  // the water around a
            force = momentum.total(sum.acc, s.structure.p[a] / (rhoa * rhoa), SymMat3()) * s.structure.mass[a];
        }
        const std::size_t n = apply.n;
        fluidForce[a] = force.x;
        fluidForce[n + a] = force.y;
        fluidForce[2 * n + a] = force.z;
        apply(a, force, s.mass[a]);
    }
};

// Solid sub-cycling (SphEngine::subCycleSolid): the water's force on structure
// particle a held over the sub-steps of a half step. The first half holds
// f^n, the force of the evaluation at n; the second half holds
// 2 f^{n+1/2} - f^n, so that the impulse over the step, dt/2 (f^n + 2
// f^{n+1/2} - f^n) = dt f^{n+1/2}, is the very impulse the water receives
// (eq. 23 in the corrector, v^{n+1} = v^n + dt a^{n+1/2}): the exchanged
// momentum still sums to zero.
struct HeldFluidForce
{
    const CellIndex* solidList;
    const real* mass;
    const real* fluidForce;  // 3 n, of the latest evaluation
    const real* forceAtN;    // 3 count, solid-list order: f^n (second half); nullptr in the first half
    ApplyStructureForce apply;
    std::size_t count;
    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t a = solidList[k], n = apply.n;
        Vec3 force(fluidForce[a], fluidForce[n + a], fluidForce[2 * n + a]);
        if (forceAtN) force = force * real(2) - Vec3(forceAtN[k], forceAtN[count + k], forceAtN[2 * count + k]);
        apply(a, force, mass[a]);
    }
};

// f^n of each structure particle, in solid-list order (HeldFluidForce::forceAtN)
struct SaveFluidForce
{
    const CellIndex* solidList;
    const real* fluidForce;  // 3 n
    real* forceAtN;          // 3 count
    std::size_t n, count;
    SPH_HD void operator()(std::size_t k) const
    {
        const std::size_t a = solidList[k];
        for (int c = 0; c < 3; ++c) forceAtN[c * count + k] = fluidForce[c * n + a];
    }
};
}
