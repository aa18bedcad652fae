// The energy audits of the health check (health rules, not in the paper):
// after every step the kinetic energy K of a phase may not exceed
// EnergyAudit::factor times the energy the phase was given, plus a floor
// below which K is not judged. A stable scheme dissipates (artificial
// viscosity, viscosity, fracture), so K stays below what it was given; an
// unstable one gains energy from nowhere, slowly (the tank without density
// diffusion and artificial viscosity, docs/stability.md) or fast (a solid
// above its stable step), long before a speed runs away.
//   solid (SphEngine::auditSolidEnergy): given = E0 + int P dt, its kinetic
//     and elastic energy at the start and the work of its loads (gravity,
//     traction zones, the water), P at the ends of each step (trapezoidal rule);
//   fluid (SphEngine::auditFluidEnergy): given = K0 + Phi0 - Phi - int P_w dt,
//     its kinetic energy at the start, the potential energy Phi (gravity and
//     compression, fluid/fluidEnergy.H) it has released since, less the work
//     P_w of the water on the structure (the solid audit's water power).
//     A fluid particle that leaves the domain takes its kinetic and
//     potential energy with it: they are taken off K0 + Phi0.
#pragma once
#include "fluid/fluidEnergy.H"
#include "fluid/taitEos.H"
#include "solid/solidEnergy.H"
#include "sphCore/neighbourGrid.H"
#include "sphCore/particleKind.H"
#include <cstdint>
#include <limits>

namespace sph
{
struct EnergyAudit
{
    static constexpr double factor = 2;
    static constexpr std::uint64_t noFault = std::numeric_limits<std::uint64_t>::max();
    bool started = false;
    double reference = 0;  // solid: E0; fluid: K0 + Phi0 [J]
    double work = 0;       // solid: int P dt; fluid: int P_w dt [J]
    double power = 0;      // P (solid) or P_w (fluid) at the current state [W]
    double given = 0;      // the energy given, by the rule above [J]
    double kinetic = 0;    // K of the current state [J]
    double floor = 0;      // [J]
    std::uint64_t fault = noFault;
    double largest = -1, largestAt = 0;  // the largest K / bound so far and its time (-1: never judged)

    // once, at the first step
    void start(double referenceEnergy, double powerNow, double floorEnergy)
    {
        started = true;
        reference = referenceEnergy;
        power = powerNow;
        floor = floorEnergy;
    }
    // trapezoidal rule over a step of deltaT to the power now
    void integrate(double powerNow, double deltaT)
    {
        work += 0.5 * (power + powerNow) * deltaT;
        power = powerNow;
    }
    // a negative given (rounding, a potential that rose) counts as none
    double bound() const { return factor * (given > 0 ? given : 0) + floor; }
    // judges the kinetic energy K of the state at time t; true when above the bound
    bool exceeded(double K, double t)
    {
        kinetic = K;
        const double ratio = K / bound();
        if (ratio > largest) largest = ratio, largestAt = t;
        return K > bound();
    }
};

// The fastest particle of a list (the one an audit fault names; the lowest
// index of equal speeds): |v|^2 and its particle index.
struct FastestParticle
{
    real speed2 = -1;
    std::uint32_t index = 0;
};

struct FasterOf
{
    SPH_HD FastestParticle operator()(const FastestParticle& a, const FastestParticle& b) const
    {
        return a.speed2 > b.speed2 || (a.speed2 == b.speed2 && a.index < b.index) ? a : b;
    }
};

namespace fluidPasses
{
// sums over the fluid list (doubles: Phi0 - Phi is a small difference)
struct FluidEnergySummary
{
    double kinetic = 0, potential = 0, mass = 0;
};

struct CombineFluidEnergy
{
    SPH_HD FluidEnergySummary operator()(const FluidEnergySummary& a, const FluidEnergySummary& b) const
    {
        return {a.kinetic + b.kinetic, a.potential + b.potential, a.mass + b.mass};
    }
};

struct FluidEnergyTerms
{
    const CellIndex* list;
    const real *x, *y, *z, *vx, *vy, *vz, *mass, *rho;
    TaitEos eos;
    Vec3T<double> gravity, datum;
    SPH_HD FluidEnergySummary operator()(std::size_t k) const { return of(list[k]); }
    SPH_HD FluidEnergySummary of(std::size_t i) const
    {
        const double m = mass[i];
        const Vec3T<double> v(vx[i], vy[i], vz[i]);
        const Vec3T<double> fromDatum = Vec3T<double>(x[i], y[i], z[i]) - datum;
        return {kineticEnergy(m, v),
                potentialEnergy(m, gravity, fromDatum) + m * compressionEnergyPerMass(eos, rho[i]), m};
    }
};

// the energies of the fluid particles that leave the domain (keep[i] = 0,
// before they are removed), over all particles
struct LeavingFluidEnergy
{
    FluidEnergyTerms terms;
    const std::int8_t* kind;
    const std::uint32_t* keep;
    SPH_HD FluidEnergySummary operator()(std::size_t i) const
    {
        return kind[i] == std::int8_t(ParticleKind::fluid) && !keep[i] ? terms.of(i) : FluidEnergySummary{};
    }
};

// the speed of fluid particle list[k] (the fluid audit's fault names the fastest)
struct FluidSpeed
{
    const CellIndex* list;
    const real *vx, *vy, *vz;
    SPH_HD FastestParticle operator()(std::size_t k) const
    {
        const std::size_t i = list[k];
        return {vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i], std::uint32_t(i)};
    }
};
}
}
