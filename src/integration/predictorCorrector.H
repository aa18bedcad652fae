// Predictor-corrector time integration of the paper's Algorithm 1, per
// particle and per quantity (position, velocity, density; the solid issue adds
// strain and deviatoric stress with the same two functions).
//
//   predictor:  q^{n+1/2} = q^n + dt/2 * qdot^n
//   corrector:  q^{n+1/2} = q^n + dt/2 * qdot^{n+1/2}
//   final:      q^{n+1}   = 2 q^{n+1/2} - q^n      = q^n + dt * qdot^{n+1/2}
//
// Positions use the velocity as their rate: the predictor with v^n, the
// corrector with the corrected v^{n+1/2}. Algorithm 1 prints the corrected
// density as rho^n + dt*rhodot^{n+1/2}; with the final extrapolation that would
// advance the density by 2*dt per step, so the half step dt/2 is used for every
// quantity alike (the evident intent, and what makes the scheme consistent).
#pragma once
#include "sphCore/hostDevice.H"

namespace sph
{
struct HalfStep
{
    real halfDt;
    // predictor and corrector: q^n + dt/2 * rate
    SPH_HD real operator()(real qn, real rate) const { return qn + halfDt * rate; }
    // final extrapolation from the corrected half-step value
    SPH_HD static real extrapolate(real qHalf, real qn) { return real(2) * qHalf - qn; }
};
}
