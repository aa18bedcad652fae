// Energies of one solid particle, for the energy diagnostics (not an equation
// of the paper): the kinetic energy 1/2 m |v|^2 and the elastic energy of the
// linear elastic material of section 3.2,
//   V [ S:S / (4 mu) + p^2 / (2 K) ],  V = m / rho,
// the deviatoric part S:S/(4 mu) and the volumetric part p^2/(2K) of the
// strain energy density. Used by the solver's energy audit (solidPasses.H)
// and by the body sampler of probeHistory.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/mat3.H"

namespace sph
{
template <class T> SPH_HD SPH_INLINE T kineticEnergy(T mass, const Vec3T<T>& v) { return T(0.5) * mass * dot(v, v); }

// the deviatoric part V S:S/(4 mu) and the volumetric part V p^2/(2K)
template <class T> SPH_HD SPH_INLINE T deviatoricEnergy(T mass, T rho, const SymMat3T<T>& S, T mu)
{
    return mass / rho * doubleDot(S, S) / (T(4) * mu);
}

template <class T> SPH_HD SPH_INLINE T volumetricEnergy(T mass, T rho, T p, T K)
{
    return mass / rho * p * p / (T(2) * K);
}

template <class T>
SPH_HD SPH_INLINE T elasticEnergy(T mass, T rho, const SymMat3T<T>& S, T p, T mu, T K)
{
    return deviatoricEnergy(mass, rho, S, mu) + volumetricEnergy(mass, rho, p, K);
}
}
