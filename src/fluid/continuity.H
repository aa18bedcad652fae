// Continuity equation with delta-SPH density diffusion, paper eq. (5). Pair
// contribution of neighbour j to d(rho_i)/dt, with x_ij = x_i - x_j,
// v_ij = v_i - v_j, gradW_ij = grad_i W(|x_ij|):
//
//   m_j v_ij . gradW_ij
//   + delta h c0 2 (m_j/rho_j) (rho_j - rho_i + rho^H_ij) (x_ji . gradW_ij) / (|x_ij|^2 + 0.01 h^2)
//
// Sign: eq. (5) prints x_ij . gradW_ij in the diffusion term. Since
// x_ij . gradW_ij = |x_ij|^2 (dW/dr)/r < 0 that would make the term anti-diffusive
// (a particle denser than its neighbours would get denser). The diffusive form of
// Molteni & Colagrossi (2009) and Fourtakas et al. (2019) is psi_ij . gradW_ij with
// psi_ij = 2 (rho_j - rho_i) x_ji / |x_ji|^2, i.e. x_ji = x_j - x_i, used here.
//
// Hydrostatic correction (Fourtakas et al. 2019), kept with the paper's "+" sign:
//   rho^H_ij = rho0 [ (1 + rho0 g . x_ij / p0)^(1/gamma) - 1 ]
// It is the density difference rho_i - rho_j that the Tait EOS (eq. (4)) gives for
// the hydrostatic pressure difference p_i - p_j = rho0 g . x_ij, taken about p = 0.
// So in a hydrostatic state rho_j - rho_i + rho^H_ij vanishes pair by pair (up to a
// relative error (1 - 1/gamma) p_i/p0 from linearising about p = 0 instead of p_i),
// and the term no longer drives particles near the free surface, where the
// neighbourhood is truncated, away from hydrostatic equilibrium.
// (Check of the sign: with g = (0,0,-|g|) and i above j, g . x_ij < 0 so
// rho^H_ij < 0, as hydrostatic rho_i - rho_j.)
//
// The variant is a template parameter so that "none" compiles to the bare
// velocity-divergence term.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include "fluid/taitEos.H"
#include <cmath>

namespace sph
{
enum class DensityDiffusion
{
    none,               // delta = 0: velocity divergence only
    molteniColagrossi,  // delta-SPH without hydrostatic correction (rho^H = 0)
    fourtakas           // delta-SPH with the hydrostatic correction rho^H_ij (paper)
};

template <DensityDiffusion Diffusion, class T>
struct ContinuityPairT
{
    TaitEosT<T> eos;
    T h;             // smoothing length
    T delta;         // delta-SPH coefficient (paper: 0.1)
    Vec3T<T> gravity;

    SPH_HD ContinuityPairT(const TaitEosT<T>& e, T smoothingLength, T deltaCoefficient, const Vec3T<T>& g)
        : eos(e), h(smoothingLength), delta(deltaCoefficient), gravity(g)
    {}

    // rho^H_ij: hydrostatic rho_i - rho_j for the pair separation x_ij
    SPH_HD T hydrostaticDensityDifference(const Vec3T<T>& xij) const
    {
        return eos.rho0 * (std::pow(T(1) + eos.rho0 * dot(gravity, xij) / eos.p0, T(1) / eos.gamma) - T(1));
    }

    // eq. (5), delta-SPH term alone (zero for DensityDiffusion::none)
    SPH_HD T densityDiffusion(const Vec3T<T>& xij, T rhoi, T rhoj, T mj, const Vec3T<T>& gradWij) const
    {
        if constexpr (Diffusion == DensityDiffusion::none)
        {
            return T(0);
        }
        else
        {
            T drho = rhoj - rhoi;
            if constexpr (Diffusion == DensityDiffusion::fourtakas) drho += hydrostaticDensityDifference(xij);
            const T xjiDotGradW = -dot(xij, gradWij);
            return delta * h * eos.c0 * T(2) * (mj / rhoj) * drho * xjiDotGradW /
                   (norm2(xij) + T(0.01) * h * h);
        }
    }

    // eq. (5), full pair contribution to d(rho_i)/dt
    SPH_HD T operator()(const Vec3T<T>& xij, const Vec3T<T>& vij, T rhoi, T rhoj, T mj,
                        const Vec3T<T>& gradWij) const
    {
        return mj * dot(vij, gradWij) + densityDiffusion(xij, rhoi, rhoj, mj, gradWij);
    }
};

template <DensityDiffusion Diffusion>
using ContinuityPair = ContinuityPairT<Diffusion, real>;
}
