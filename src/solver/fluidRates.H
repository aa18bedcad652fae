// Neighbour-loop functors of the weakly compressible fluid (paper section 2):
// they call the pair terms of src/fluid and src/boundary for every neighbour
// and write per-particle results. Switched-off terms are template parameters,
// so a scheme without them compiles to loops that do not contain them.
//
// Once per step, after the sort by cell (the water first, then the rest;
// the cells with water, NeighbourGrid::markLeadingCells, spread over the
// grid's reach; FlagFluid and FlagNearBoundary, each followed by
// flaggedIndices of particleLists.H):
//   the list of fluid particles and the list of boundary particles (walls and,
//   in a coupled scene, structure particles) that have a fluid particle in one
//   of the cells within the grid's reach around them (a superset of the
//   boundary particles that any fluid particle sees: the reach covers 2h). Walls beyond get p = 0, rho = rho0,
//   v_w = v (ResetNonFluid), the values of a wall without fluid neighbours, and
//   no pass visits them. The passes run over these lists (OverList), so the
//   threads share equal work and the far walls cost nothing.
// One evaluation of the rates (Algorithm 1, steps 3-4) is:
//   FluidEos            p_i from rho_i for fluid particles, eq. (4)
//   WallExtrapolation   p_w, rho_w, no-slip v_w of the near walls, eqs. (9)-(10);
//                       p_a, rho_a, m~_a of the near structure particles (section 4)
//   VelocityGradient    tau_i = mu (l + l^T) of fluid and near walls, eq. (3)  [viscosity on]
//   FluidRates          dv_i/dt (eqs. (6), (23)) and drho_i/dt (eq. (5)) of fluid particles
// and, in a coupled scene, StructureLoads (couplingPasses.H) adds eq. (24) to
// the structure particles' rates.
#pragma once
#include "boundary/generalizedWall.H"
#include "coupling/structureBoundary.H"
#include "fluid/continuity.H"
#include "fluid/momentum.H"
#include "fluid/taitEos.H"
#include "fluid/velocityGradient.H"
#include "sphCore/neighbourGrid.H"
#include "sphCore/particleKind.H"
#include "sphCore/wendlandKernel.H"

namespace sph::fluidPasses
{
// The boundary state of structure particles seen by the water (section 4,
// coupling/structureBoundary.H), particle-indexed; all nullptr in a scene
// without structure particles.
struct StructureBoundaryView
{
    real *p, *rho, *mass;       // p_a (eq. 9), rho_a (eq. 10), m~_a = rho_a V_a
    const real* acceleration;   // 3 n: a_a of the last evaluation (eq. 9)
    std::size_t n;
    SPH_HD Vec3 accelerationOf(std::size_t i) const
    {
        return Vec3(acceleration[i], acceleration[n + i], acceleration[2 * n + i]);
    }
};

// Read-only view of the particle state that every pass needs.
struct StateView
{
    GridView grid;
    const real *x, *y, *z, *vx, *vy, *vz, *mass;
    real *rho, *p;
    const std::int8_t* kind;
    StructureBoundaryView structure{};
    SPH_HD bool isFluid(std::size_t i) const { return kind[i] == std::int8_t(ParticleKind::fluid); }
    SPH_HD bool isWall(std::size_t i) const { return kind[i] == std::int8_t(ParticleKind::wall); }
    SPH_HD bool isSolid(std::size_t i) const { return kind[i] == std::int8_t(ParticleKind::solid); }
    SPH_HD Vec3 position(std::size_t i) const { return Vec3(x[i], y[i], z[i]); }
    SPH_HD Vec3 velocity(std::size_t i) const { return Vec3(vx[i], vy[i], vz[i]); }
};

// Symmetric viscous stress divided by rho^2 (the form eq. (6) uses), 6
// components per particle (xx yy zz xy xz yz), component-major; and the no-slip
// wall velocity, 3 components.
struct ViscousView
{
    real* tau;        // 6 n: tau_i / rho_i^2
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

// f(list[k]) for k in [0, count): a pass over the particles of one list
template <class Pass>
struct OverList
{
    const CellIndex* list;
    Pass pass;
    SPH_HD void operator()(std::size_t k) const { pass(std::size_t(list[k])); }
};

// flag[i] = 1 for a fluid particle
struct FlagFluid
{
    const std::int8_t* kind;
    CellIndex* flag;
    SPH_HD void operator()(std::size_t i) const { flag[i] = kind[i] == std::int8_t(ParticleKind::fluid); }
};

// nearBoundary[i] = flag[i] = 1 for a wall or structure particle with fluid
// in one of the cells within the grid's reach around it: cellNearFluid is
// the cells with water spread over the reach (NeighbourGrid::spreadCellMarks)
struct FlagNearBoundary
{
    GridView grid;
    const real *x, *y, *z;
    const std::int8_t* kind;
    const std::uint8_t* cellNearFluid;
    std::uint8_t* nearBoundary;
    CellIndex* flag;
    SPH_HD void operator()(std::size_t i) const
    {
        const bool near = (kind[i] == std::int8_t(ParticleKind::wall) || kind[i] == std::int8_t(ParticleKind::solid)) &&
                          cellNearFluid[grid.cellOf(x[i], y[i], z[i])] != 0;
        nearBoundary[i] = near;
        flag[i] = near;
    }
};

// Once per step, for the particles that no pass visits: zero rates for every
// non-fluid particle (walls do not move; solids have no fluid model), and for a
// wall particle with no fluid around it the state GeneralizedWall gives without
// fluid neighbours (p = 0, rho = rho0, v_w = v).
struct ResetNonFluid
{
    StateView s;
    const std::uint8_t* nearBoundary;
    real rho0;
    real* noSlip;  // 3 n, or nullptr
    std::size_t n;
    real *ax, *ay, *az, *drho;
    SPH_HD void operator()(std::size_t i) const
    {
        if (s.isFluid(i)) return;
        ax[i] = ay[i] = az[i] = drho[i] = 0;
        if (!s.isWall(i) || nearBoundary[i]) return;
        s.p[i] = 0;
        s.rho[i] = rho0;
        if (noSlip)
        {
            noSlip[i] = s.vx[i];
            noSlip[n + i] = s.vy[i];
            noSlip[2 * n + i] = s.vz[i];
        }
    }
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

// Generalized wall (Adami et al. 2012), eqs. (9)-(10): fixed walls (a_w = 0)
// get p_w, rho_w and the no-slip velocity; structure particles (section 4)
// get p_a, rho_a with their own acceleration, and m~_a, in s.structure.
// The sums run over the water only (forEachLeadingNeighbour: the grid sorts
// the water apart from the rest).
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
            sums.add(Vec3(dx, dy, dz), kernel.value(sqrt(r2)), s.p[j], s.rho[j], s.velocity(j));
        }
    };
    SPH_HD void operator()(std::size_t i) const
    {
        const bool structure = s.isSolid(i);
        if (!s.isWall(i) && !structure) return;
        Sum sum{s, kernel, WallExtrapolationSums()};
        forEachLeadingNeighbour(s.grid, s.x, s.y, s.z, i, kernel.supportRadius(), sum);
        if (structure)
        {
            const WallState w = wall.finish(sum.sums, s.structure.accelerationOf(i), s.velocity(i));
            s.structure.p[i] = w.pressure;
            s.structure.rho[i] = w.density;
            s.structure.mass[i] = StructureBoundaryMass()(s.mass[i], s.rho[i], w.density);
            return;
        }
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

// Velocity gradient and viscous stress, eq. (3), stored as tau/rho^2; wall
// particles take part with their no-slip velocity.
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
        SymMat3 d;  // symmetric part of l_i
        SPH_HD void operator()(std::size_t j, real dx, real dy, real dz, real r2)
        {
            const StateView& s = pass.s;
            if (!s.isFluid(j) && !s.isWall(j)) return;
            const Vec3 gradW = Vec3(dx, dy, dz) * pass.kernel.gradientFactor(sqrt(r2));
            d += VelocityGradientPair().symmetric(vi - pass.viscousVelocity(j), s.rho[j], s.mass[j], gradW);
        }
    };
    SPH_HD void operator()(std::size_t i) const
    {
        if (!s.isFluid(i) && !s.isWall(i)) return;
        Sum sum{*this, viscousVelocity(i), SymMat3()};
        forEachNeighbour(s.grid, s.x, s.y, s.z, i, kernel.supportRadius(), sum);
        const real rhoi = s.rho[i];
        visc.storeTau(i, viscousStressOfStrainRate(sum.d, mu) * (real(1) / (rhoi * rhoi)));
    }
};

// Momentum (eqs. (6), (23)) and continuity with delta-SPH (eq. (5)) of a fluid
// particle (launched over the fluid list). A structure neighbour a enters with
// its boundary state (p_a, rho_a, m~_a) and only the pressure and
// artificial-viscosity terms of eq. (23), as a wall without the viscous stress.
template <DensityDiffusion Diffusion, bool Viscous, bool ArtificialVisc>
struct FluidRates
{
    using StructurePair = FluidMomentumPairT<real, ArtificialVisc, false>;  // eq. (23)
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
        Vec3 vi;
        real rhoi;
        FluidMomentumSumT<real> acc;
        FluidMomentumSumT<real> structureAcc;  // eq. (23): the structure neighbours
        real densityRate;
        SPH_HD void operator()(std::size_t j, real dx, real dy, real dz, real r2)
        {
            const StateView& s = pass.s;
            const bool fluid = s.isFluid(j);
            const Vec3 xij(dx, dy, dz);
            if (s.isSolid(j))
            {
                const Vec3 gradW = xij * pass.kernel.gradientFactor(sqrt(r2));
                const Vec3 vij = vi - s.velocity(j);
                const real rhoa = s.structure.rho[j], ma = s.structure.mass[j];
                densityRate += ma * dot(vij, gradW);
                StructurePair{pass.momentum.artificialViscosity}.add(structureAcc, xij, vij, rhoi, rhoa,
                                                                      s.structure.p[j] / (rhoa * rhoa), ma,
                                                                      SymMat3(), gradW);
                return;
            }
            if (!fluid && !s.isWall(j)) return;
            const Vec3 gradW = xij * pass.kernel.gradientFactor(sqrt(r2));
            const Vec3 vij = vi - s.velocity(j);
            const real rhoj = s.rho[j], pj = s.p[j], mj = s.mass[j];
            // delta-SPH diffusion between fluid particles only
            densityRate += fluid ? pass.continuity(xij, vij, rhoi, rhoj, pj, mj, gradW) : mj * dot(vij, gradW);
            const SymMat3 tauj = Viscous ? pass.visc.loadTau(j) : SymMat3();
            pass.momentum.add(acc, xij, vij, rhoi, rhoj, pj / (rhoj * rhoj), mj, tauj, gradW);
        }
    };
    SPH_HD void operator()(std::size_t i) const
    {
        const real rhoi = s.rho[i];
        Sum sum{*this, s.velocity(i), rhoi, FluidMomentumSumT<real>(), FluidMomentumSumT<real>(), real(0)};
        forEachNeighbour(s.grid, s.x, s.y, s.z, i, kernel.supportRadius(), sum);
        const real Pi = s.p[i] / (rhoi * rhoi);
        const Vec3 a = momentum.total(sum.acc, Pi, Viscous ? visc.loadTau(i) : SymMat3()) +
                       StructurePair{momentum.artificialViscosity}.total(sum.structureAcc, Pi, SymMat3());
        ax[i] = a.x + gravity.x;
        ay[i] = a.y + gravity.y;
        az[i] = a.z + gravity.z;
        drho[i] = sum.densityRate;
    }
};
}
