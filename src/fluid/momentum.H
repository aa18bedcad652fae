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
//
// Summed over the neighbours, the factors of particle i come out of the sum:
//   sum_j a_ij = (T_i - P_i I) G_i + sum_j m_j (T_j - (P_j + pi_ij) I) gradW_ij,
//   P = p/rho^2,  T = tau/rho^2,  G_i = sum_j m_j gradW_ij.
// FluidMomentumPairT::add/total accumulate this form (the same terms, fewer
// operations per pair; the result differs from the pair-by-pair sum by round-off);
// operator() is the one-pair case of it.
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

// Running sum of eq. (6) over the neighbours of particle i (see above).
template <class T>
struct FluidMomentumSumT
{
    Vec3T<T> massGradient;    // G_i = sum_j m_j gradW_ij
    Vec3T<T> neighbourTerms;  // sum_j m_j (T_j - (P_j + pi_ij) I) gradW_ij
};

// All pair terms of eq. (6). A term a scheme switches off is a template
// argument, so its arithmetic is not compiled into the neighbour loop.
template <class T, bool WithArtificialViscosity = true, bool WithViscousStress = true>
struct FluidMomentumPairT
{
    ArtificialViscosityT<T> artificialViscosity;

    // neighbour j of i: pjOverRhoj2 = p_j/rho_j^2, tauOverRhoj2 = tau_j/rho_j^2
    SPH_HD void add(FluidMomentumSumT<T>& sum, const Vec3T<T>& xij, const Vec3T<T>& vij, T rhoi, T rhoj,
                    T pjOverRhoj2, T mj, const SymMat3T<T>& tauOverRhoj2, const Vec3T<T>& gradWij) const
    {
        const Vec3T<T> mGradW = gradWij * mj;
        T isotropic = pjOverRhoj2;
        if constexpr (WithArtificialViscosity) isotropic += artificialViscosity(xij, vij, rhoi, rhoj);
        sum.massGradient += mGradW;
        sum.neighbourTerms -= mGradW * isotropic;
        if constexpr (WithViscousStress) sum.neighbourTerms += tauOverRhoj2 * mGradW;
    }

    // dv_i/dt without gravity: piOverRhoi2 = p_i/rho_i^2, tauOverRhoi2 = tau_i/rho_i^2
    SPH_HD Vec3T<T> total(const FluidMomentumSumT<T>& sum, T piOverRhoi2, const SymMat3T<T>& tauOverRhoi2) const
    {
        Vec3T<T> a = sum.neighbourTerms - sum.massGradient * piOverRhoi2;
        if constexpr (WithViscousStress) a += tauOverRhoi2 * sum.massGradient;
        return a;
    }

    // the contribution of one neighbour j to dv_i/dt
    SPH_HD Vec3T<T> operator()(const Vec3T<T>& xij, const Vec3T<T>& vij, T rhoi, T rhoj, T pi, T pj, T mj,
                               const SymMat3T<T>& taui, const SymMat3T<T>& tauj,
                               const Vec3T<T>& gradWij) const
    {
        FluidMomentumSumT<T> sum;
        add(sum, xij, vij, rhoi, rhoj, pj / (rhoj * rhoj), mj, tauj * (T(1) / (rhoj * rhoj)), gradWij);
        return total(sum, pi / (rhoi * rhoi), taui * (T(1) / (rhoi * rhoi)));
    }
};

using PressureForcePair = PressureForcePairT<real>;
using ViscousForcePair = ViscousForcePairT<real>;
using FluidMomentumPair = FluidMomentumPairT<real>;
}
