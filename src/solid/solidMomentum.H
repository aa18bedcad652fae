// Conservation equations of the solid with the corrected, spring-weighted
// gradient fWhat_ij = f_ij What_ij (eqs. 20-22). Pair contributions of
// partner j to particle i, with x_ij = x_i - x_j, v_ij = v_i - v_j.
//
// Momentum conservation: What_ij = B_i gradW_ij uses the correction matrix of
// particle i, while What_ji = B_j gradW_ji, so m_i a_ij + m_j a_ji = 0 holds
// only where B_i = B_j (e.g. the interior of a regular lattice); near free
// surfaces and cracks the total momentum is conserved only approximately.
// With B = I the pair terms are exactly antisymmetric (tested).
// The consequence at a loaded surface: a uniform stress sigma gives a surface
// particle the force 2 sigma.n dp^2 (solver/solidPasses.H, TractionLoad), and
// only part of a load applied there reaches the interior (an elastic layer
// under water carried ~0.7 of the water's weight, tests/regression/couplingTest.cpp).
// solidMomentumTermConservative is the pairwise antisymmetric alternative
// (sphSchemes solid { momentum { type conservative; } }): each stress term
// with its own particle's correction,
//   m_j [(sigma_i/rho_i^2 - Q_ij/2 I) B_i + (sigma_j/rho_j^2 - Q_ij/2 I) B_j] gradW_ij,
//   Q_ij = pi_ij + P^a_ij,
// so m_i a_ij + m_j a_ji = 0 for any B (gradW_ji = -gradW_ij, Q_ij = Q_ji).
#pragma once
#include "sphCore/mat3.H"

namespace sph
{
// section 3.2: sigma = S - p I
SPH_HD SPH_INLINE SymMat3 cauchyStress(const SymMat3& S, real p)
{
    return SymMat3(S.xx - p, S.yy - p, S.zz - p, S.xy, S.yz, S.xz);
}

// eqs. (14)/(22): m_j (sigma_i/rho_i^2 + sigma_j/rho_j^2 - (pi_ij + P^a_ij) I) . fWhat_ij
// piij: artificial viscosity (eq. 7); artificialPressure: P^a_ij (eq. 15)
SPH_HD SPH_INLINE Vec3 solidMomentumTerm(real mj, const SymMat3& sigmai, real rhoi, const SymMat3& sigmaj,
                                         real rhoj, real piij, real artificialPressure, const Vec3& fWhat)
{
    SymMat3 M = sigmai * (real(1) / (rhoi * rhoi)) + sigmaj * (real(1) / (rhoj * rhoj));
    const real isotropic = piij + artificialPressure;
    M.xx -= isotropic;
    M.yy -= isotropic;
    M.zz -= isotropic;
    return (M * fWhat) * mj;
}

// the conservative form above: fWhati = f_ij B_i gradW_ij, fWhatj = f_ij B_j gradW_ij
SPH_HD SPH_INLINE Vec3 solidMomentumTermConservative(real mj, const SymMat3& sigmai, real rhoi, const SymMat3& sigmaj,
                                                     real rhoj, real piij, real artificialPressure, const Vec3& fWhati,
                                                     const Vec3& fWhatj)
{
    const real halfIsotropic = real(0.5) * (piij + artificialPressure);
    SymMat3 Mi = sigmai * (real(1) / (rhoi * rhoi)), Mj = sigmaj * (real(1) / (rhoj * rhoj));
    Mi.xx -= halfIsotropic; Mi.yy -= halfIsotropic; Mi.zz -= halfIsotropic;
    Mj.xx -= halfIsotropic; Mj.yy -= halfIsotropic; Mj.zz -= halfIsotropic;
    return (Mi * fWhati + Mj * fWhatj) * mj;
}

// eqs. (13)/(21): m_j v_ij . fWhat_ij
SPH_HD SPH_INLINE real solidContinuityTerm(real mj, const Vec3& vij, const Vec3& fWhat)
{
    return mj * dot(vij, fWhat);
}
}
