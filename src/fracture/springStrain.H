// Strain of a pseudo-spring (paper section 3.3) from displacements.
//
// eps_ij = (|x_ij| - r0_ij) / r0_ij, x_ij = X_ij + u_ij, with X_ij the
// reference separation and u = x - X the displacement of each particle.
// In FP32 the positions of a body 0.1 m from the origin carry ~1e-8 m of
// rounding, as much as the whole stretch of a 0.2 mm spring at 5e-4 strain, so
// |x_i - x_j| - r0 from positions is useless there. Instead
//   |X + u| - |X| = (2 X.u + u.u) / (|X + u| + |X|)
// is evaluated from X_ij (differences of nearby reference coordinates are exact
// in floating point) and u_ij (small numbers with full relative precision):
// the error is relative to the stretch, not to the absolute coordinates. This
// needs the displacement as particle state, integrated with the same scheme as
// the position (u^{n+1} = u^n + dt v^{n+1/2}), never recomputed as x - X.
// The expression is exactly antisymmetric in (X_ij, u_ij) -> (-X_ij, -u_ij), so
// both stored directions of a spring get the same strain, bit for bit.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/mat3.H"
#include "sphCore/vec3.H"
#include <cmath>

namespace sph
{
// Xij = X_i - X_j (reference), uij = u_i - u_j, r0 = |X_ij| stored per spring
template <class T>
SPH_HD SPH_INLINE T springStrain(const Vec3T<T>& Xij, const Vec3T<T>& uij, T r0)
{
    const T stretch = (T(2) * dot(Xij, uij) + dot(uij, uij)) / (norm(Xij + uij) + norm(Xij));
    return stretch / r0;
}

// The other strain of a spring (solid { springStrain { type particleStrain; } }):
// the paper's springs fail "upon reaching critical stress or strain" (section
// 3.3) without saying whose strain. Here it is the normal strain along the
// spring's reference direction of the mean of its two particles' strain
// tensors (the epsilon that Algorithm 1 integrates from the corrected velocity
// gradient, eqs. (17)-(20)): n . ((eps_i + eps_j) / 2) . n, n = X_ij / |X_ij|.
// It is a kernel average over each particle's springs, so it is smoother at a
// crack tip than the spring's own elongation (springStrain above).
template <class T>
SPH_HD SPH_INLINE T meanNormalStrain(const SymMat3T<T>& epsI, const SymMat3T<T>& epsJ, const Vec3T<T>& Xij)
{
    const Vec3T<T> n = Xij * (T(1) / norm(Xij));
    return T(0.5) * (dot(n, epsI * n) + dot(n, epsJ * n));
}
}
