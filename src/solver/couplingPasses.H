// The structure side of the fluid-structure coupling (paper section 4):
// StructureLoads adds the force of the water, eq. (24), to the rates of the
// structure particles. Launched over the list of solid particles after the
// solid's own rates (SolidModel::rates) and the fluid passes (fluidRates.H),
// which computed the boundary state p_a, rho_a, m~_a of the structure
// particles near the water (WallExtrapolation).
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
template <bool ArtificialVisc>
struct StructureLoads
{
    using Pair = FluidMomentumPairT<real, ArtificialVisc, false>;  // eq. (24) = eq. (23) seen from a
    StateView s;
    WendlandC2 kernel;
    Pair momentum;
    const CellIndex* solidList;
    const std::uint8_t* nearBoundary;  // particle-indexed (FlagNearBoundary)
    const std::int32_t* tag;
    real *ax, *ay, *az;             // particle-indexed rates (the solid's, completed here)
    real* fluidForce;               // 3 n
    real* acceleration;             // 3 n, structureAcceleration
    std::size_t n;

    struct Sum
    {
        const StructureLoads& pass;
        Vec3 va;
        real rhoa;
        FluidMomentumSumT<real> acc;
        SPH_HD void operator()(std::size_t i, real dx, real dy, real dz, real r2)
        {
            const StateView& s = pass.s;
            if (!s.isFluid(i)) return;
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
            forEachNeighbour(s.grid, s.x, s.y, s.z, a, kernel.supportRadius(), sum);
            force = momentum.total(sum.acc, s.structure.p[a] / (rhoa * rhoa), SymMat3()) * s.structure.mass[a];
        }
        fluidForce[a] = force.x;
        fluidForce[n + a] = force.y;
        fluidForce[2 * n + a] = force.z;
        const real invMass = real(1) / s.mass[a];
        const Vec3 total = Vec3(ax[a], ay[a], az[a]) + force * invMass;
        ax[a] = total.x;
        ay[a] = total.y;
        az[a] = total.z;
        const Vec3 moving = (tag[a] & tagClamped) ? Vec3() : total;
        acceleration[a] = moving.x;
        acceleration[n + a] = moving.y;
        acceleration[2 * n + a] = moving.z;
    }
};
}
