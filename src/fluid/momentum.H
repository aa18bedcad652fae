// Momentum equation of the fluid, paper eq. (6). Pair contributions of
// neighbour j to dv_i/dt, with x_ij = x_i - x_j, v_ij = v_i - v_j,
// gradW_ij = grad_i W(|x_ij|):
//   pressure:               -m_j (p_i/rho_i^2 + p_j/rho_j^2) gradW_ij
//   viscous stress:          m_j (tau_i/rho_i^2 + tau_j/rho_j^2) gradW_ij   (tau from eq. (3))
//   artificial viscosity:   -m_j pi_ij gradW_ij                            (pi_ij from eq. (7))
// Eq. (6) writes the last one as "- pi_ij delta^{ab}" inside the first sum, which
// is the same standard Monaghan form: pi_ij >= 0 acts as an extra pressure, so it
// pushes approaching particles apart. Every term is antisymmetric under i <-> j
// (gradW_ji = -gradW_ij), so m_i a_ij + m_j a_ji = 0: momentum is conserved.
// Gravity g is added once per particle, outside the neighbour sum.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include "fluid/artificialViscosity.H"
#include "sphCore/mat3.H"

namespace sph
{
template <class T>
struct PressureForcePairT
{
    SPH_HD Vec3T<T> operator()(T pi, T pj, T rhoi, T rhoj, T mj, const Vec3T<T>& gradWij) const
    {
        return gradWij * (-mj * (pi / (rhoi * rhoi) + pj / (rhoj * rhoj)));
    }
};

template <class T>
struct ViscousForcePairT
{
    // (tau_i/rho_i^2 + tau_j/rho_j^2)^{ab} gradW^b
    SPH_HD Vec3T<T> operator()(const SymMat3T<T>& taui, const SymMat3T<T>& tauj, T rhoi, T rhoj, T mj,
                               const Vec3T<T>& gradWij) const
    {
        return (taui * (mj / (rhoi * rhoi)) + tauj * (mj / (rhoj * rhoj))) * gradWij;
    }
};

// All pair terms of eq. (6). A term a scheme switches off is a template
// argument, so its arithmetic is not compiled into the neighbour loop.
template <class T, bool WithArtificialViscosity = true, bool WithViscousStress = true>
struct FluidMomentumPairT
{
    ArtificialViscosityT<T> artificialViscosity;

    SPH_HD Vec3T<T> operator()(const Vec3T<T>& xij, const Vec3T<T>& vij, T rhoi, T rhoj, T pi, T pj, T mj,
                               const SymMat3T<T>& taui, const SymMat3T<T>& tauj,
                               const Vec3T<T>& gradWij) const
    {
        T isotropic = pi / (rhoi * rhoi) + pj / (rhoj * rhoj);
        if constexpr (WithArtificialViscosity) isotropic += artificialViscosity(xij, vij, rhoi, rhoj);
        Vec3T<T> a = gradWij * (-mj * isotropic);
        if constexpr (WithViscousStress) a += ViscousForcePairT<T>()(taui, tauj, rhoi, rhoj, mj, gradWij);
        return a;
    }
};

using PressureForcePair = PressureForcePairT<real>;
using ViscousForcePair = ViscousForcePairT<real>;
using FluidMomentumPair = FluidMomentumPairT<real>;
}
