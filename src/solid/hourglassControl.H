// Hourglass control of the nearest-neighbour solid. NOT part of the paper:
// an addition (after Ganzenmueller 2015, "An hourglass control algorithm for
// Lagrangian SPH", Comput. Methods Appl. Mech. Engrg. 286) that the sphSchemes
// entry solid { hourglassControl { type none; } } switches off.
//
// Why: the solid's sums run over the immediate neighbours only (section 3.3),
// so eqs. (19) and (22) are central differences on a 3x3x3 stencil: a field
// that alternates from particle to particle (the odd-even or "hourglass"
// mode) produces no velocity gradient and no force, and nothing restores it.
// A bar under traction settles with spacings alternating by +-13% around a 1%
// mean strain, and the spring strains of that pattern break a brittle plate
// everywhere instead of along a crack.
//
// The control penalises only the part of the deformation that no linear map
// explains, between interior particles (all 26 springs intact). F_i, the deformation gradient of particle i's intact springs, is
// the least-squares linear map from reference to current separations:
//   G_i = sum_j w_j x_ji (x) gradW(X_ij),  A0_i = sum_j w_j X_ji (x) gradW(X_ij),
//   F_i = G_i A0_i^-1      (exact for any homogeneous deformation x = F X + c)
// and each intact spring between two interior particles gets the central,
// restoring pair force along the current bond direction n_ij
//   f_i = -k_ij (e_ij . n) n,  e_ij = (F_i + F_j)/2 X_ji - x_ji,  k_ij = alpha E dp^2 / |X_ij|
// (f_j = -f_i: linear and angular momentum are conserved). e_ij vanishes for
// rigid motion, homogeneous strain and, with the symmetric interior stencil,
// quadratic fields (bending), while the odd-even mode gets a stiffness of
// order alpha E dp. Particles of a surface or a crack face (fewer springs)
// take no part: there the one-sided F of a bending field has an O(dp) error
// that the penalty turned into a spurious softening.
#pragma once
#include "solid/kernelGradientCorrection.H"
#include "sphCore/mat3.H"

namespace sph
{
struct DeformationGradientSums
{
    Mat3 G, A0;
    // w: weight of partner j (its reference volume), Xji = X_j - X_i, xji = x_j - x_i,
    // gradW0 = grad_i W at the reference separation X_ij
    SPH_HD void add(real w, const Vec3& Xji, const Vec3& xji, const Vec3& gradW0)
    {
        G += outer(xji, gradW0) * w;
        A0 += outer(Xji, gradW0) * w;
    }
    // F = G A0^-1; the zero matrix (no valid F) when A0 is degenerate
    SPH_HD Mat3 deformationGradient(const KernelGradientCorrection& inverse) const
    {
        if (!inverse.invertible(A0)) return Mat3();
        return G * inverse.invert(A0);
    }
};

// a zero F marks a particle without a valid deformation gradient
SPH_HD SPH_INLINE bool validDeformationGradient(const Mat3& F) { return determinant(F) > real(0); }

struct HourglassControl
{
    // springs of an interior lattice particle (the 3x3x3 block): only particles
    // with all of them intact get a deformation gradient and the control
    static constexpr int fullStencil = 26;

    real alpha;  // dimensionless coefficient (0: off)

    // force on i from its spring to j; E: Young's modulus, dp: particle spacing
    SPH_HD Vec3 force(const Mat3& Fi, const Mat3& Fj, const Vec3& Xji, const Vec3& xji, real E, real dp) const
    {
        const Vec3 e = (Fi + Fj) * real(0.5) * Xji - xji;
        const real r = norm(xji);
        const Vec3 n = xji * (real(1) / r);
        return n * (-alpha * E * dp * dp / norm(Xji) * dot(e, n));
    }
};
}
