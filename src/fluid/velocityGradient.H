// Velocity gradient and viscous stress of the fluid.
// First neighbour pass: l_i^{ab} = sum_j (m_j/rho_j) (v_j - v_i)^a gradW_ij^b, the SPH
// estimate of dv^a/dx^b in the same form as the solid's paper eq. (19).
// Viscous stress, paper eq. (3): tau^{ab} = mu_f (l^{ab} + l^{ba}).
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
};

// eq. (3), stored as a symmetric tensor
template <class T>
SPH_HD SPH_INLINE SymMat3T<T> viscousStress(const Mat3T<T>& velocityGradient, T mu)
{
    return symmetricPart(velocityGradient) * (T(2) * mu);
}

using VelocityGradientPair = VelocityGradientPairT<real>;
}
