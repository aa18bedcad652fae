// Velocity gradient, strain rate and spin of a solid particle.
#pragma once
#include "fluid/velocityGradient.H"
#include "sphCore/mat3.H"

namespace sph
{
// eq. (19) with the corrected, spring-weighted gradient of eqs. (20)-(22):
// one partner's term of l_i^{ab} = sum_j (m_j/rho_j) (v_j - v_i)^a (f_ij What_ij)_b
// fWhat = f_ij * What_ij; the same pair term as the fluid's (fluid/velocityGradient.H)
// with the corrected gradient in place of grad W
SPH_HD SPH_INLINE Mat3 velocityGradientTerm(real mj, real rhoj, const Vec3& vi, const Vec3& vj, const Vec3& fWhat)
{
    return VelocityGradientPair()(vi - vj, rhoj, mj, fWhat);
}

// eq. (17): epsdot^{ab} = (l^{ab} + l^{ba}) / 2
SPH_HD SPH_INLINE SymMat3 strainRate(const Mat3& l) { return symmetricPart(l); }

// eq. (18): omega^{ab} = (l^{ab} - l^{ba}) / 2
SPH_HD SPH_INLINE Mat3 spin(const Mat3& l) { return skewPart(l); }
}
