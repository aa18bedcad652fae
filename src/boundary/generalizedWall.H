// Generalized wall boundary condition (Adami, Hu & Adams 2012), paper section 2.2.
// Per wall particle w, one pass over its fluid neighbours f accumulates
//   sum_f W_wf,  sum_f p_f W_wf,  sum_f rho_f x_wf W_wf,  sum_f v_f W_wf
// with x_wf = x_w - x_f and W_wf = W(|x_wf|); finish() then gives
//   pressure, eq. (9):  p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f x_wf W_wf) / sum_f W_wf
//   density, eq. (10):  rho_w = rho0 (p_w/p0 + 1)^(1/gamma)   (inverse Tait EOS)
//   no-slip velocity:   v_w = 2 v_prescribed - sum_f v_f W_wf / sum_f W_wf
// Sign: a wall particle below the fluid under g = (0,0,-|g|) has x_wf pointing
// down, g . x_wf > 0, so p_w exceeds the fluid pressure by rho g (depth difference),
// the hydrostatic value. a_w is the wall particle's own acceleration, so moving
// rigid walls and deforming structure particles (FSI, section 4) use the same code.
// The no-slip velocity is for the viscous terms only; the continuity equation and
// the artificial viscosity use the wall particle's prescribed velocity (Adami 2012).
// A wall particle without fluid neighbours gets p_w = 0, rho_w = rho0,
// v_w = v_prescribed. eq. (10) needs p_w > -p0: p_w is held at or above the
// pressure of half the reference density, p0 (2^-gamma - 1) = -0.992 p0, the
// lowest a fluid particle may have before the solver stops (its density
// range 0.5-2 rho0). Without it the acceleration term of eq. (9) of a
// structure particle accelerating away from the water (a breaking obstacle)
// can push p_w below -p0 and make rho_w NaN.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include "fluid/taitEos.H"

namespace sph
{
template <class T>
struct WallExtrapolationSumsT
{
    T weight = T(0);             // sum_f W_wf
    T pressureWeight = T(0);     // sum_f p_f W_wf
    Vec3T<T> densityOffset;      // sum_f rho_f x_wf W_wf
    Vec3T<T> velocityWeight;     // sum_f v_f W_wf

    // fluid neighbour f of the wall particle: x_wf = x_w - x_f, Wwf = W(|x_wf|)
    SPH_HD void add(const Vec3T<T>& xwf, T Wwf, T pf, T rhof, const Vec3T<T>& vf)
    {
        weight += Wwf;
        pressureWeight += pf * Wwf;
        densityOffset += xwf * (rhof * Wwf);
        velocityWeight += vf * Wwf;
    }
};

template <class T>
struct WallStateT
{
    T pressure;
    T density;
    Vec3T<T> velocity;  // no-slip velocity for the viscous terms
};

template <class T>
struct GeneralizedWallT
{
    TaitEosT<T> eos;
    Vec3T<T> gravity;

    // aw: acceleration of the wall particle, vPrescribed: its own velocity
    SPH_HD WallStateT<T> finish(const WallExtrapolationSumsT<T>& s, const Vec3T<T>& aw,
                                const Vec3T<T>& vPrescribed) const
    {
        if (!(s.weight > T(0))) return {T(0), eos.rho0, vPrescribed};
        const T invWeight = T(1) / s.weight;
        const T extrapolated = (s.pressureWeight + dot(gravity - aw, s.densityOffset)) * invWeight;  // eq. (9)
        const T lowest = eos.pressure(T(0.5) * eos.rho0);
        const T p = extrapolated > lowest ? extrapolated : lowest;
        return {p, eos.density(p), vPrescribed * T(2) - s.velocityWeight * invWeight};  // eq. (10)
    }
};

using WallExtrapolationSums = WallExtrapolationSumsT<real>;
using WallState = WallStateT<real>;
using GeneralizedWall = GeneralizedWallT<real>;
}
