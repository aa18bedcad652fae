// Monaghan artificial viscosity, paper eqs. (7)-(8):
//   pi_ij = (-beta1 c_bar_ij mu_ij + beta2 mu_ij^2) / rho_bar_ij   if v_ij . x_ij <= 0, else 0
//   mu_ij = h v_ij . x_ij / (|x_ij|^2 + 0.01 h^2),   rho_bar_ij = (rho_i + rho_j)/2
// Approaching particles have mu_ij <= 0, so pi_ij >= 0: it enters the momentum
// equation like an extra pressure, -m_j pi_ij gradW_ij (eq. (6)), and is repulsive.
// c_bar_ij: by default the reference sound speed c0 (the usual weakly compressible
// choice); SoundSpeedModel::local averages the local Tait sound speeds of i and j.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include "fluid/taitEos.H"

namespace sph
{
enum class SoundSpeedModel
{
    reference,  // c_bar_ij = c0 (default)
    local       // c_bar_ij = (c(rho_i) + c(rho_j))/2, c(rho) = c0 (rho/rho0)^((gamma-1)/2)
};

template <class T>
struct ArtificialViscosityT
{
    TaitEosT<T> eos;
    T h;
    T beta1;  // linear (bulk) coefficient
    T beta2;  // quadratic (von Neumann-Richtmyer) coefficient
    SoundSpeedModel soundSpeedModel = SoundSpeedModel::reference;

    SPH_HD ArtificialViscosityT(const TaitEosT<T>& e, T smoothingLength, T linearCoefficient,
                                T quadraticCoefficient,
                                SoundSpeedModel model = SoundSpeedModel::reference)
        : eos(e), h(smoothingLength), beta1(linearCoefficient), beta2(quadraticCoefficient),
          soundSpeedModel(model)
    {}

    SPH_HD T meanSoundSpeed(T rhoi, T rhoj) const
    {
        if (soundSpeedModel == SoundSpeedModel::local)
            return T(0.5) * (eos.soundSpeed(rhoi) + eos.soundSpeed(rhoj));
        return eos.c0;
    }

    // eq. (7): pi_ij for x_ij = x_i - x_j, v_ij = v_i - v_j
    SPH_HD T operator()(const Vec3T<T>& xij, const Vec3T<T>& vij, T rhoi, T rhoj) const
    {
        const T vx = dot(vij, xij);
        if (vx > T(0)) return T(0);
        const T mu = h * vx / (norm2(xij) + T(0.01) * h * h);  // eq. (8)
        return (-beta1 * meanSoundSpeed(rhoi, rhoj) * mu + beta2 * mu * mu) / (T(0.5) * (rhoi + rhoj));
    }
};

using ArtificialViscosity = ArtificialViscosityT<real>;
}
