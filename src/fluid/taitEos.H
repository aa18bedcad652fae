// Tait equation of state of the weakly compressible fluid, paper eq. (4):
//   p = p0 [ (rho/rho0)^gamma - 1 ],   p0 = c0^2 rho0 / gamma,   gamma = 7
// Its inverse is the wall density of eq. (10): rho = rho0 (p/p0 + 1)^(1/gamma),
// defined for p > -p0.
// Sound speed: the local value c(rho) = sqrt(dp/drho) = c0 (rho/rho0)^((gamma-1)/2);
// the reference value c0 is what the delta-SPH term of eq. (5) uses and is the
// default for the mean sound speed c_bar_ij of the artificial viscosity (eq. (7)),
// the common weakly compressible choice (Monaghan 1994); see SoundSpeedModel.
#pragma once
#include "sphCore/hostDevice.H"
#include <cmath>

namespace sph
{
template <class T>
struct TaitEosT
{
    T rho0;   // reference density
    T c0;     // reference (numerical) sound speed
    T gamma;  // polytropic exponent, 7 for water
    T p0;     // c0^2 rho0 / gamma

    SPH_HD TaitEosT(T referenceDensity, T soundSpeed, T exponent = T(7))
        : rho0(referenceDensity), c0(soundSpeed), gamma(exponent),
          p0(soundSpeed * soundSpeed * referenceDensity / exponent)
    {}

    // eq. (4)
    SPH_HD T pressure(T rho) const { return p0 * (std::pow(rho / rho0, gamma) - T(1)); }

    // inverse of eq. (4), eq. (10); requires p > -p0
    SPH_HD T density(T p) const { return rho0 * std::pow(p / p0 + T(1), T(1) / gamma); }

    // local sound speed sqrt(dp/drho)
    SPH_HD T soundSpeed(T rho) const { return c0 * std::pow(rho / rho0, T(0.5) * (gamma - T(1))); }
};

using TaitEos = TaitEosT<real>;
}
