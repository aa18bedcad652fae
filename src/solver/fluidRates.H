// Neighbour-loop functors of the weakly compressible fluid (paper section 2):
// they call the pair terms of src/fluid and src/boundary for every neighbour
// and write per-particle results. Switched-off terms are template parameters,
// so a scheme without them compiles to loops that do not contain them.
//
// One evaluation of the rates (Algorithm 1, steps 3-4) is:
//   FluidEos            p_i from rho_i for fluid particles, eq. (4)
//   WallExtrapolation   p_w, rho_w, no-slip v_w of wall particles, eqs. (9)-(10)
//   VelocityGradient    tau_i = mu (l + l^T) of fluid and wall particles, eq. (3)  [viscosity on]
//   FluidRates          dv_i/dt (eq. (6)) and drho_i/dt (eq. (5)) of fluid particles
#pragma once
#include "boundary/generalizedWall.H"
#include "fluid/continuity.H"
#include "fluid/momentum.H"
#include "fluid/taitEos.H"
#include "fluid/velocityGradient.H"
#include "sphCore/neighbourGrid.H"
#include "sphCore/particleKind.H"
#include "sphCore/wendlandKernel.H"

namespace sph::fluidPasses
{
// Read-only view of the particle state that every pass needs.
struct StateView
{
    GridView grid;
    const real *x, *y, *z, *vx, *vy, *vz, *mass;
    real *rho, *p;
    const std::int8_t* kind;
    SPH_HD bool isFluid(std::size_t i) const { return kind[i] == std::int8_t(ParticleKind::fluid); }
    SPH_HD bool isWall(std::size_t i) const { return kind[i] == std::int8_t(ParticleKind::wall); }
    SPH_HD Vec3 position(std::size_t i) const { return Vec3(x[i], y[i], z[i]); }
    SPH_HD Vec3 velocity(std::size_t i) const { return Vec3(vx[i], vy[i], vz[i]); }
};

// Symmetric viscous stress, 6 components per particle (xx yy zz xy xz yz),
// component-major; and the no-slip wall velocity, 3 components.
struct ViscousView
{
    real* tau;        // 6 n
    real* noSlip;     // 3 n (wall particles only are meaningful)
    std::size_t n;
    SPH_HD void storeTau(std::size_t i, const SymMat3& t) const
    {
        tau[i] = t.xx; tau[n + i] = t.yy; tau[2 * n + i] = t.zz;
        tau[3 * n + i] = t.xy; tau[4 * n + i] = t.xz; tau[5 * n + i] = t.yz;
    }
    SPH_HD SymMat3 loadTau(std::size_t i) const
    {
        return SymMat3(tau[i], tau[n + i], tau[2 * n + i], tau[3 * n + i], tau[5 * n + i], tau[4 * n + i]);
    }
    SPH_HD Vec3 wallVelocity(std::size_t i) const { return Vec3(noSlip[i], noSlip[n + i], noSlip[2 * n + i]); }
};

struct FluidEos
{
    StateView s;
    TaitEos eos;
    SPH_HD void operator()(std::size_t i) const
    {
        if (s.isFluid(i)) s.p[i] = eos.pressure(s.rho[i]);
    }
};

// Generalized wall (Adami et al. 2012), eqs. (9)-(10); fixed walls (a_w = 0).
struct WallExtrapolation
{
    StateView s;
    WendlandC2 kernel;
    GeneralizedWall wall;
    real* noSlip;  // 3 n, or nullptr when no viscous term needs it
    std::size_t n;

    struct Sum
    {
        const StateView& s;
        const WendlandC2& kernel;
        WallExtrapolationSums sums;
        SPH_HD void operator()(std::size_t j, real dx, real dy, real dz, real r2)
        {
            if (!s.isFluid(j)) return;
            sums.add(Vec3(dx, dy, dz), kernel.value(sqrt(r2)), s.p[j], s.rho[j], s.velocity(j));
        }
    };
    SPH_HD void operator()(std::size_t i) const
    {
        if (!s.isWall(i)) return;
        Sum sum{s, kernel, WallExtrapolationSums()};
        forEachNeighbour(s.grid, s.x, s.y, s.z, i, kernel.supportRadius(), sum);
        const WallState w = wall.finish(sum.sums, Vec3(), s.velocity(i));
        s.p[i] = w.pressure;
        s.rho[i] = w.density;
        if (noSlip)
        {
            noSlip[i] = w.velocity.x;
            noSlip[n + i] = w.velocity.y;
            noSlip[2 * n + i] = w.velocity.z;
        }
    }
};

// Velocity gradient and viscous stress, eq. (3); wall particles take part
// with their no-slip velocity.
struct VelocityGradient
{
    StateView s;
    ViscousView visc;
    WendlandC2 kernel;
    real mu;

    SPH_HD Vec3 viscousVelocity(std::size_t j) const { return s.isWall(j) ? visc.wallVelocity(j) : s.velocity(j); }

    struct Sum
    {
        const VelocityGradient& pass;
        Vec3 vi;
        Mat3 l;
        SPH_HD void operator()(std::size_t j, real dx, real dy, real dz, real r2)
        {
            const StateView& s = pass.s;
            if (!s.isFluid(j) && !s.isWall(j)) return;
            const Vec3 xij(dx, dy, dz);
            const Vec3 gradW = xij * pass.kernel.gradientFactor(sqrt(r2));
            l += VelocityGradientPair()(vi - pass.viscousVelocity(j), s.rho[j], s.mass[j], gradW);
        }
    };
    SPH_HD void operator()(std::size_t i) const
    {
        if (!s.isFluid(i) && !s.isWall(i)) return;
        Sum sum{*this, viscousVelocity(i), Mat3()};
        forEachNeighbour(s.grid, s.x, s.y, s.z, i, kernel.supportRadius(), sum);
        visc.storeTau(i, viscousStress(sum.l, mu));
    }
};

// Momentum (eq. (6)) and continuity with delta-SPH (eq. (5)) of fluid particles.
template <DensityDiffusion Diffusion, bool Viscous, bool ArtificialVisc>
struct FluidRates
{
    StateView s;
    ViscousView visc;
    WendlandC2 kernel;
    ContinuityPair<Diffusion> continuity;
    FluidMomentumPairT<real, ArtificialVisc, Viscous> momentum;
    Vec3 gravity;
    real *ax, *ay, *az, *drho;

    struct Sum
    {
        const FluidRates& pass;
        std::size_t i;
        Vec3 xi, vi;
        real rhoi, pi;
        SymMat3 taui;
        Vec3 acc;
        real densityRate;
        SPH_HD void operator()(std::size_t j, real dx, real dy, real dz, real r2)
        {
            const StateView& s = pass.s;
            const bool fluid = s.isFluid(j);
            if (!fluid && !s.isWall(j)) return;
            const Vec3 xij(dx, dy, dz);
            const Vec3 gradW = xij * pass.kernel.gradientFactor(sqrt(r2));
            const Vec3 vij = vi - s.velocity(j);
            const real rhoj = s.rho[j], mj = s.mass[j];
            // delta-SPH diffusion between fluid particles only
            densityRate += fluid ? pass.continuity(xij, vij, rhoi, rhoj, mj, gradW) : mj * dot(vij, gradW);
            const SymMat3 tauj = Viscous ? pass.visc.loadTau(j) : SymMat3();
            acc += pass.momentum(xij, vij, rhoi, rhoj, pi, s.p[j], mj, taui, tauj, gradW);
        }
    };
    SPH_HD void operator()(std::size_t i) const
    {
        if (!s.isFluid(i))
        {
            ax[i] = ay[i] = az[i] = drho[i] = 0;
            return;
        }
        Sum sum{*this, i, s.position(i), s.velocity(i), s.rho[i], s.p[i],
                Viscous ? visc.loadTau(i) : SymMat3(), Vec3(), real(0)};
        forEachNeighbour(s.grid, s.x, s.y, s.z, i, kernel.supportRadius(), sum);
        ax[i] = sum.acc.x + gravity.x;
        ay[i] = sum.acc.y + gravity.y;
        az[i] = sum.acc.z + gravity.z;
        drho[i] = sum.densityRate;
    }
};
}
