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
// rho^H_ij is the density difference rho_i - rho_j that the Tait EOS (eq. (4))
// gives for the hydrostatic pressure difference p_i - p_j = rho g . x_ij. Then in
// a hydrostatic state rho_j - rho_i + rho^H_ij vanishes pair by pair, and the term
// no longer drives particles near the free surface or the walls (where the fluid
// neighbourhood is truncated) away from hydrostatic equilibrium.
// The paper (after Fourtakas) takes this difference about p = 0:
//   rho^H_ij = rho0 [ (1 + rho0 g . x_ij / p0)^(1/gamma) - 1 ]
// which is exact only at the free surface: at pressure p_j it is too large by the
// relative amount (1 - 1/gamma) p_j / p0 (3 % at the bottom of the 0.1 m tank of
// tutorials/hydrostaticTank with c0 = 15 m/s). The diffusion then drives the
// column to the density of that linearised law, and the bottom pressure ends
// about 1 % above rho0 g H (README of the tutorial). Here the same inverse EOS is
// taken about the neighbour's state (rho_j, p_j), which is exact for eq. (4):
//   rho^H_ij = rho_j [ (1 + rho_j g . x_ij / (p0 + p_j))^(1/gamma) - 1 ]
// since rho0 (1 + (p_j + dp)/p0)^(1/gamma) = rho_j (1 + dp/(p0 + p_j))^(1/gamma).
// It reduces to the paper's form at p_j = 0, rho_j = rho0. (1 + x)^(1/gamma) - 1
// is evaluated by its binomial series where |x| <= 1/16 (sphCore/powerIncrement.H;
// a neighbour pair has |x| of about gamma 2h |g| / c0^2, 1e-3), which keeps the
// digits that "pow(1 + x, 1/gamma) - 1" loses to the rounding of 1 + x and costs
// six multiply-adds instead of a pow call per pair.
// (Check of the sign: with g = (0,0,-|g|) and i above j, g . x_ij < 0 so
// rho^H_ij < 0, as hydrostatic rho_i - rho_j.)
//
// The variant is a template parameter so that "none" compiles to the bare
// velocity-divergence term.
#pragma once
#include "sphCore/hostDevice.H"
#include "sphCore/vec3.H"
#include "sphCore/powerIncrement.H"
#include "fluid/taitEos.H"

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
    PowerIncrementT<T> inverseEosPower;  // (1 + x)^(1/gamma) - 1

    SPH_HD ContinuityPairT(const TaitEosT<T>& e, T smoothingLength, T deltaCoefficient, const Vec3T<T>& g)
        : eos(e), h(smoothingLength), delta(deltaCoefficient), gravity(g), inverseEosPower(T(1) / e.gamma)
    {}

    // rho^H_ij: hydrostatic rho_i - rho_j for the pair separation x_ij, neighbour state (rho_j, p_j)
    SPH_HD T hydrostaticDensityDifference(const Vec3T<T>& xij, T rhoj, T pj) const
    {
        const T x = rhoj * dot(gravity, xij) / (eos.p0 + pj);
        return rhoj * inverseEosPower(x);
    }

    // eq. (5), delta-SPH term alone (zero for DensityDiffusion::none)
    SPH_HD T densityDiffusion(const Vec3T<T>& xij, T rhoi, T rhoj, T pj, T mj, const Vec3T<T>& gradWij) const
    {
        if constexpr (Diffusion == DensityDiffusion::none)
        {
            return T(0);
        }
        else
        {
            T drho = rhoj - rhoi;
            if constexpr (Diffusion == DensityDiffusion::fourtakas) drho += hydrostaticDensityDifference(xij, rhoj, pj);
            const T xjiDotGradW = -dot(xij, gradWij);
            return delta * h * eos.c0 * T(2) * (mj / rhoj) * drho * xjiDotGradW /
                   (norm2(xij) + T(0.01) * h * h);
        }
    }

    // eq. (5), full pair contribution to d(rho_i)/dt
    SPH_HD T operator()(const Vec3T<T>& xij, const Vec3T<T>& vij, T rhoi, T rhoj, T pj, T mj,
                        const Vec3T<T>& gradWij) const
    {
        return mj * dot(vij, gradWij) + densityDiffusion(xij, rhoi, rhoj, pj, mj, gradWij);
    }
};

template <DensityDiffusion Diffusion>
using ContinuityPair = ContinuityPairT<Diffusion, real>;
}
