// Energies of one fluid particle, for the fluid's energy audit (not an
// equation of the paper; SphEngine::auditFluidEnergy):
//   compression energy per unit mass of the Tait fluid of eq. (4),
//     e(rho) = int_rho0^rho p(r) / r^2 dr
//            = p0 / rho0 [ (x^(gamma-1) - 1) / (gamma - 1) + 1/x - 1 ],  x = rho / rho0,
//   so de/drho = p / rho^2 (the work of the pressure on a particle whose
//   density changes) and e >= 0, with e = 0 at rho0;
//   gravitational potential energy -m g.(x - datum).
// Evaluated in double: e is of second order in (x - 1), which single precision
// would lose to cancellation.
#pragma once
#include "fluid/taitEos.H"
#include "sphCore/vec3.H"
#include <cmath>

namespace sph
{
template <class T> SPH_HD SPH_INLINE double compressionEnergyPerMass(const TaitEosT<T>& eos, T rho)
{
    const double y = double(rho) / double(eos.rho0) - 1;
    const double g1 = double(eos.gamma) - 1;
    // (x^(gamma-1) - 1)/(gamma-1) + 1/x - 1 without the cancellation of its linear terms
    return double(eos.p0) / double(eos.rho0) * (std::expm1(g1 * std::log1p(y)) / g1 - y / (1 + y));
}

SPH_HD SPH_INLINE double potentialEnergy(double mass, const Vec3T<double>& gravity, const Vec3T<double>& fromDatum)
{
    return -mass * dot(gravity, fromDatum);
}
}
