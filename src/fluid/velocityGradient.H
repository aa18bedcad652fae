// Velocity gradient and viscous stress of the fluid.
// First neighbour pass: l_i^{ab} = sum_j (m_j/rho_j) (v_j - v_i)^a gradW_ij^b, the SPH
// estimate of dv^a/dx^b in the same form as the solid's paper eq. (19).
// Viscous stress, paper eq. (3): tau^{ab} = mu_f (l^{ab} + l^{ba}).
// The stress needs only the symmetric part d = (l + l^T)/2 (tau = 2 mu_f d), so
// the fluid's neighbour loop sums the pairs' symmetric parts (6 components,
// VelocityGradientPairT::symmetric) instead of the full l (9).
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include "sphCore/mat3.H"

namespace sph
{
template <class T>
struct VelocityGradientPairT
{
    // contribution of neighbour j to l_i; v_ij = v_i - v_j, gradW_ij = grad_i W(|x_i - x_j|)
    SPH_HD Mat3T<T> operator()(const Vec3T<T>& vij, T rhoj, T mj, const Vec3T<T>& gradWij) const
    {
        return outer(vij * (-mj / rhoj), gradWij);
    }

    // symmetric part of the same contribution, (l_ij + l_ij^T)/2
    SPH_HD SymMat3T<T> symmetric(const Vec3T<T>& vij, T rhoj, T mj, const Vec3T<T>& gradWij) const
    {
        const Vec3T<T> a = vij * (-mj / rhoj);
        const Vec3T<T>& b = gradWij;
        return SymMat3T<T>(a.x * b.x, a.y * b.y, a.z * b.z, T(0.5) * (a.x * b.y + a.y * b.x),
                           T(0.5) * (a.y * b.z + a.z * b.y), T(0.5) * (a.x * b.z + a.z * b.x));
    }
};

// eq. (3), stored as a symmetric tensor
template <class T>
SPH_HD SPH_INLINE SymMat3T<T> viscousStress(const Mat3T<T>& velocityGradient, T mu)
{
    return symmetricPart(velocityGradient) * (T(2) * mu);
}

// eq. (3) from the symmetric part d of the velocity gradient: tau = 2 mu d
template <class T>
SPH_HD SPH_INLINE SymMat3T<T> viscousStressOfStrainRate(const SymMat3T<T>& strainRate, T mu)
{
    return strainRate * (T(2) * mu);
}

using VelocityGradientPair = VelocityGradientPairT<real>;
}
