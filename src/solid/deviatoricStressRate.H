// Jaumann rate of the deviatoric stress, paper eq. (16), as printed:
//   Sdot^{ab} = 2 mu (epsdot^{ab} - delta^{ab} epsdot^{gg}/3)
//             + S^{ag} omega^{bg} + S^{gb} omega^{ag}
// In matrix form the rotation terms are S omega^T + omega S = omega S - S omega
// (omega is skew), with l^{ab} = dv^a/dx^b (eq. 19): under a rigid rotation
// omega = dR/dt R^T and S follows R S0 R^T (objective). The rate of a
// symmetric S is symmetric, so it is returned as a SymMat3.
#pragma once
#include "sphCore/mat3.H"

namespace sph
{
struct DeviatoricStressRate
{
    real mu;  // shear modulus [Pa]

    SPH_HD SymMat3 operator()(const SymMat3& strainRate, const SymMat3& S, const Mat3& omega) const
    {
        SymMat3 rate = deviatoric(strainRate) * (real(2) * mu);
        // R^{ab} = S^{ag} omega^{bg} + S^{gb} omega^{ag}; upper triangle only
        auto rot = [&](int a, int b) {
            real sum = 0;
            for (int g = 0; g < 3; ++g) sum += S(a, g) * omega(b, g) + S(g, b) * omega(a, g);
            return sum;
        };
        rate += SymMat3(rot(0, 0), rot(1, 1), rot(2, 2), rot(0, 1), rot(1, 2), rot(0, 2));
        return rate;
    }
};
}
