// Stability limits of the explicit time step of the weakly compressible fluid
// (the paper's CFL condition, section 4), in the conventions of Adami et al. 2012, eq. (31):
//   acoustic (Monaghan 1992):   dt <= C_a h / (c0 + |v|max),  C_a = 0.25
//   viscous (Morris et al. 1997): dt <= C_v rho0 h^2 / mu,    C_v = 0.125
//   body force (Monaghan 1992): dt <= C_f sqrt(h / |g|),      C_f = 0.25
// A limit whose cause is absent (mu = 0 or g = 0) is +infinity.
#pragma once
#include "sphCore/hostDevice.H"
#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{
template <class T>
struct TimeStepLimitsT
{
    static constexpr T acousticCoefficient = T(0.25);
    static constexpr T viscousCoefficient = T(0.125);
    static constexpr T bodyForceCoefficient = T(0.25);

    T acoustic;
    T viscous;
    T bodyForce;

    T minimum() const { return std::min(acoustic, std::min(viscous, bodyForce)); }

    // h: smoothing length, c0: reference sound speed, maxSpeed: largest particle
    // speed |v|, mu: dynamic viscosity, rho0: reference density, gravityMagnitude: |g|
    static TimeStepLimitsT compute(T h, T c0, T maxSpeed, T mu, T rho0, T gravityMagnitude)
    {
        const T inf = std::numeric_limits<T>::infinity();
        TimeStepLimitsT l;
        l.acoustic = acousticCoefficient * h / (c0 + maxSpeed);
        l.viscous = mu > T(0) ? viscousCoefficient * rho0 * h * h / mu : inf;
        l.bodyForce = gravityMagnitude > T(0) ? bodyForceCoefficient * std::sqrt(h / gravityMagnitude) : inf;
        return l;
    }
};

using TimeStepLimits = TimeStepLimitsT<real>;
}
