// Predictor-corrector time integration of Algorithm 1 (Monaghan 1989), per
// particle, for any state y (position, velocity, density, and the solid's strain
// and stress) with rate dy/dt:
//   predictor:  y^{n+1/2} = y^n + dt/2 (dy/dt)^n
//   corrector:  y^{n+1/2} = y^n + dt/2 (dy/dt)^{n+1/2}
//   final:      y^{n+1}   = 2 y^{n+1/2} - y^n
// Both half steps use dt/2 for every state. Algorithm 1 prints "rho^n + dt rho_dot"
// in the density corrector; with the final extrapolation that would advance the
// density by 2 dt rho_dot per step, so it is read as dt/2 like the other states.
// For the position, the corrector's rate is the corrected mid-step velocity
// v^{n+1/2}, so x^{n+1} = x^n + dt v^{n+1/2}. After each density update the
// pressure follows from the equation of state (TaitEos::pressure).
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"

namespace sph
{
template <class T>
struct HalfStepT
{
    T dt;  // full time step

    // predictor (rate at n) or corrector (rate at n+1/2)
    SPH_HD T operator()(T yn, T rate) const { return yn + T(0.5) * dt * rate; }
    template <class S> SPH_HD S operator()(const S& yn, const S& rate) const { return yn + rate * (T(0.5) * dt); }
};

struct FinalExtrapolation
{
    template <class S> SPH_HD S operator()(const S& yHalf, const S& yn) const { return yHalf + (yHalf - yn); }
};

// Position, velocity and density of one fluid particle
template <class T>
struct FluidStateT
{
    Vec3T<T> position;
    Vec3T<T> velocity;
    T density;
};

template <class T>
struct FluidPredictorCorrectorT
{
    T dt;

    // predictor of Algorithm 1: rates at n (acceleration, density rate) and v^n
    SPH_HD FluidStateT<T> predict(const FluidStateT<T>& sn, const Vec3T<T>& acceleration, T densityRate) const
    {
        const HalfStepT<T> half{dt};
        return {half(sn.position, sn.velocity), half(sn.velocity, acceleration), half(sn.density, densityRate)};
    }

    // corrector of Algorithm 1: rates at n+1/2; the position uses the corrected velocity
    SPH_HD FluidStateT<T> correct(const FluidStateT<T>& sn, const Vec3T<T>& acceleration, T densityRate) const
    {
        const HalfStepT<T> half{dt};
        const Vec3T<T> vHalf = half(sn.velocity, acceleration);
        return {half(sn.position, vHalf), vHalf, half(sn.density, densityRate)};
    }

    // final update of Algorithm 1
    SPH_HD FluidStateT<T> finish(const FluidStateT<T>& sHalf, const FluidStateT<T>& sn) const
    {
        const FinalExtrapolation ext;
        return {ext(sHalf.position, sn.position), ext(sHalf.velocity, sn.velocity), ext(sHalf.density, sn.density)};
    }
};

using HalfStep = HalfStepT<real>;
using FluidState = FluidStateT<real>;
using FluidPredictorCorrector = FluidPredictorCorrectorT<real>;
}
