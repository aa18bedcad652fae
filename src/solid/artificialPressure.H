// Artificial pressure against the tensile instability (Monaghan 2000), paper
// eq. (15):
//   P^a_ij = gamma (|p_i|/rho_i^2 + |p_j|/rho_j^2) [W(d_ij)/W(dp)]^n,
//   n = W(0)/W(dp),
// d_ij the current pair distance, dp the reference particle spacing. It enters
// the momentum equation like a pressure (eq. 14): -m_j P^a_ij What_ij.
// The functor takes the kernel value W(d_ij), so it works with any kernel.
#pragma once
#include "sphCore/hostDevice.H"
#include <cmath>

namespace sph
{
struct ArtificialPressure
{
    real gamma;     // adjustment parameter (paper: 0.25)
    real invWdp;    // 1/W(dp)
    real exponent;  // n = W(0)/W(dp)

    // W0 = W(0), Wdp = W(dp) of the kernel in use
    SPH_HD static ArtificialPressure from(real gamma, real W0, real Wdp)
    {
        return ArtificialPressure{gamma, real(1) / Wdp, W0 / Wdp};
    }

    // eq. (15); Wij = W(d_ij)
    SPH_HD real operator()(real pi, real rhoi, real pj, real rhoj, real Wij) const
    {
        const real strength = gamma * (fabs(pi) / (rhoi * rhoi) + fabs(pj) / (rhoj * rhoj));
        return strength * pow(Wij * invWdp, exponent);
    }
};
}
