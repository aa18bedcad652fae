// Kernel-gradient correction of the solid (paper eq. 20):
//   A_i^{ba} = -sum_j f_ij (m_j/rho_j) x_ij^b W_ij,a ,  B_i = A_i^{-1},
//   What_ij,b = B_i^{ba} W_ij,a .
// The sum runs over the pseudo-spring partners of i only (section 3.3).
//
// Interaction level: each term carries f_ij, the same weight the corrected
// gradient gets in eqs. (21)-(22). A broken spring then drops out of A as it
// drops out of the sums, so a crack face is treated like any free surface and
// the corrected gradient still reproduces linear fields there exactly.
//
// Index convention: the paper's What = A^{-1} gradW is the consistent
// correction (Bonet and Lok) A^{-T} gradW because A is symmetric for a radial
// kernel gradient W_ij,a = x_ij^a F(r_ij); the code follows the paper.
//
// Degenerate A: a particle without partners (isolated, fully broken: A = 0)
// or with partners on a plane or a line only (A of rank < 3) has no inverse.
// invert() then returns the identity, i.e. the plain kernel gradient, which
// vanishes anyway when all f_ij are 0. "Degenerate" means
// |det A| <= minRelativeDeterminant * max|A_ab|^3 (scale-free: A is
// dimensionless, ~I for a full kernel support; a particle with 26 lattice
// partners, or only the 7 of a cube corner, is far above the default 1e-2).
// The threshold is not a round-off guard only: a particle at a crack face
// whose intact springs lie almost in a plane has a nearly singular A, and its
// huge B blew the crack-branching plate up (runaway speed at the crack tip
// with 1e-5; stable with 1e-2).
#pragma once
#include "sphCore/mat3.H"
#include <cmath>

namespace sph
{
// eq. (20): one partner's term of A_i; gradW = W_ij,a evaluated at x_ij
SPH_HD SPH_INLINE Mat3 correctionMatrixTerm(real fij, real mj, real rhoj, const Vec3& xij, const Vec3& gradW)
{
    return outer(xij, gradW) * (-fij * mj / rhoj);
}

struct KernelGradientCorrection
{
    real minRelativeDeterminant = real(1e-2);

    SPH_HD bool invertible(const Mat3& A) const
    {
        real scale = 0;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) scale = fmax(scale, fabs(A.a[r][c]));
        return fabs(determinant(A)) > minRelativeDeterminant * scale * scale * scale;
    }

    // B = A^{-1}, or the identity when A is degenerate (see above)
    SPH_HD Mat3 invert(const Mat3& A) const
    {
        if (!invertible(A)) return Mat3::identity();
        const real det = determinant(A);
        const real s = real(1) / det;
        return Mat3((A.a[1][1] * A.a[2][2] - A.a[1][2] * A.a[2][1]) * s,
                    (A.a[0][2] * A.a[2][1] - A.a[0][1] * A.a[2][2]) * s,
                    (A.a[0][1] * A.a[1][2] - A.a[0][2] * A.a[1][1]) * s,
                    (A.a[1][2] * A.a[2][0] - A.a[1][0] * A.a[2][2]) * s,
                    (A.a[0][0] * A.a[2][2] - A.a[0][2] * A.a[2][0]) * s,
                    (A.a[0][2] * A.a[1][0] - A.a[0][0] * A.a[1][2]) * s,
                    (A.a[1][0] * A.a[2][1] - A.a[1][1] * A.a[2][0]) * s,
                    (A.a[0][1] * A.a[2][0] - A.a[0][0] * A.a[2][1]) * s,
                    (A.a[0][0] * A.a[1][1] - A.a[0][1] * A.a[1][0]) * s);
    }
};

// eq. (20): What_ij,b = B_i^{ba} W_ij,a
SPH_HD SPH_INLINE Vec3 correctedGradient(const Mat3& Bi, const Vec3& gradW) { return Bi * gradW; }
}
