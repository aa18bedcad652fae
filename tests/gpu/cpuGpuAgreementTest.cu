// CPU versus GPU on the same case: both backends advance the same initial
// state by the same steps; the states are compared particle by particle
// (matched by id). The cases are prepared by bin/gpuCheck (blockParticles on
// tutorials/damBreak3D and on tutorials/crackBranching3D at dp = 1 mm) and
// named by SPH_AGREEMENT_CASE and SPH_SOLID_AGREEMENT_CASE; the coupled scene
// is built in the test (tests/unit/solver/couplingScene.H).
#include "../unit/solver/couplingScene.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "solver/particleEngine.H"
#include "solver/timeControl.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

using namespace sph;

namespace
{
struct Difference
{
    double position = 0, velocity = 0, density = 0;  // max abs differences
    double stress = 0, maxStress = 0;                // deviatoric stress (solids), and its largest |S| on the CPU
    long brokenA = 0, brokenB = 0;                   // broken spring ends (fracture)
};

int bits(std::int32_t m) { return __builtin_popcount(std::uint32_t(m)); }

Difference compare(const ParticleFields& a, const ParticleFields& b)
{
    const std::size_t n = a.count();
    std::unordered_map<std::int64_t, std::size_t> where;
    const std::int64_t* idb = b.get<std::int64_t>(fieldName::id);
    for (std::size_t k = 0; k < n; ++k) where[idb[k]] = k;
    const std::int64_t* ida = a.get<std::int64_t>(fieldName::id);
    const real *pa = a.get<real>(fieldName::position), *pb = b.get<real>(fieldName::position);
    const real *va = a.get<real>(fieldName::velocity), *vb = b.get<real>(fieldName::velocity);
    const real *ra = a.get<real>(fieldName::density), *rb = b.get<real>(fieldName::density);
    Difference d;
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t j = where.at(ida[i]);
        for (int c = 0; c < 3; ++c)
        {
            d.position = std::max(d.position, double(std::abs(pa[c * n + i] - pb[c * n + j])));
            d.velocity = std::max(d.velocity, double(std::abs(va[c * n + i] - vb[c * n + j])));
        }
        d.density = std::max(d.density, double(std::abs(ra[i] - rb[j])));
    }
    if (a.has(fieldName::deviatoricStress))
    {
        const real *sa = a.get<real>(fieldName::deviatoricStress), *sb = b.get<real>(fieldName::deviatoricStress);
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 6; ++c)
            {
                d.stress = std::max(d.stress, double(std::abs(sa[c * n + i] - sb[c * n + where.at(ida[i])])));
                d.maxStress = std::max(d.maxStress, double(std::abs(sa[c * n + i])));
            }
    }
    if (a.has(fieldName::brokenSpringMask))
    {
        const std::int32_t *ma = a.get<std::int32_t>(fieldName::brokenSpringMask),
                           *mb = b.get<std::int32_t>(fieldName::brokenSpringMask);
        for (std::size_t i = 0; i < n; ++i)
        {
            d.brokenA += bits(ma[i]);
            d.brokenB += bits(mb[i]);
        }
    }
    return d;
}

struct Agreement
{
    Difference d;
    double vmax, dp, rho0;
    std::size_t particles;
};

// both backends from the same initial state, `steps` steps of deltaT
Agreement advanceBoth(const SolverSettings& settings, const ParticleFields& initial, int steps, double deltaT,
                      int solidSubSteps = 1)
{
    TimeControl tc;
    tc.deltaT = deltaT;
    auto cpu = makeHostEngine(settings, initial);
    auto gpu = makeCudaEngine(settings, initial);
    cpu->setSolidSubSteps(solidSubSteps);
    gpu->setSolidSubSteps(solidSubSteps);
    for (int k = 0; k < steps; ++k)
    {
        cpu->setTime(k * tc.deltaT);
        gpu->setTime(k * tc.deltaT);
        cpu->step(tc.deltaT);
        gpu->step(tc.deltaT);
    }
    ParticleFields a, b;
    cpu->download(a);
    gpu->download(b);
    EXPECT_EQ(a.count(), b.count());
    const double rho0 = settings.fluidMaterial >= 0 ? settings.fluid().rho0 : settings.materials.front().rho0;
    std::printf("CPU vs GPU after %d steps of %g s, %zu particles\n", steps, tc.deltaT, a.count());
    return {compare(a, b), std::max(cpu->maxSpeed(), 1e-12), settings.dp, rho0, a.count()};
}

// the same from a case's time 0, `steps` steps of deltaT (0: the case's)
Agreement advanceBoth(const std::string& caseDir, int steps, double deltaT = 0)
{
    const double dt = deltaT > 0 ? deltaT : TimeControl::read(caseDir).deltaT;
    return advanceBoth(readSolverSettings(caseDir), readState(stateFilePath(caseDir, "0")), steps, dt);
}

// prints and checks the motion: positions to dpTolerance dp, velocities to
// speedTolerance of the largest speed
void expectSameMotion(const Agreement& r, double dpTolerance, double speedTolerance)
{
    const Difference& d = r.d;
    std::printf("  max |dx| = %.3e m (%.3e dp), max |dv| = %.3e m/s (%.3e of max speed %.3f)\n", d.position,
                d.position / r.dp, d.velocity, d.velocity / r.vmax, r.vmax);
    EXPECT_LT(d.position / r.dp, dpTolerance);
    EXPECT_LT(d.velocity / r.vmax, speedTolerance);
}
}

TEST(Gpu, WeaklyCompressibleCpuAndGpuAgree)
{
    const char* dir = std::getenv("SPH_AGREEMENT_CASE");
    if (!dir) GTEST_SKIP() << "SPH_AGREEMENT_CASE not set (bin/gpuCheck sets it)";
    const Agreement r = advanceBoth(dir, 250);
    // single precision, different summation order of the same pair terms:
    // differences stay at round-off level over this smooth start of the flow
    expectSameMotion(r, 1e-3, 1e-2);
    std::printf("  max |drho| = %.3e kg/m3 (%.3e of rho0)\n", r.d.density, r.d.density / r.rho0);
    EXPECT_LT(r.d.density / r.rho0, 1e-4);
}

// The pseudo-spring solid with fracture: the crack-branching plate through
// crack initiation (14-20 us at dp = 1 mm), 300 steps of 9e-8 s (the
// stability limit there is 9.8e-8 s)
TEST(Gpu, FracturingSolidCpuAndGpuAgree)
{
    const char* dir = std::getenv("SPH_SOLID_AGREEMENT_CASE");
    if (!dir) GTEST_SKIP() << "SPH_SOLID_AGREEMENT_CASE not set (bin/gpuCheck sets it)";
    const Agreement r = advanceBoth(dir, 300, 9e-8);
    const Difference& d = r.d;
    expectSameMotion(r, 1e-3, 2e-2);
    std::printf("  max |dS| = %.3e Pa (%.3e of max |S| %.3e), broken spring ends %ld (CPU) %ld (GPU)\n", d.stress,
                d.stress / d.maxStress, d.maxStress, d.brokenA, d.brokenB);
    EXPECT_LT(d.stress / d.maxStress, 2e-2);
    EXPECT_GT(d.brokenA, 0);  // the crack has started
    EXPECT_LE(std::abs(d.brokenA - d.brokenB), std::max<long>(4, d.brokenA / 50));
}

// Water and structure (section 4): the water block thrown at a structure
// block with its own stiffness (E = 1e5 Pa, the default solid scheme), 100
// steps through the impact
TEST(Gpu, CoupledWaterAndStructureCpuAndGpuAgree)
{
    using namespace sph::test::coupling;
    SolverSettings s = coupledSettings();
    s.materials[1].E = 1e5;
    s.solid = SolidScheme{};
    const double dt = 0.25 * s.h() / std::max(c0, s.maxSolidWaveSpeed());
    const Agreement r = advanceBoth(s, waterAndStructure(), 100, dt);
    expectSameMotion(r, 1e-3, 1e-2);
    EXPECT_LT(r.d.density / r.rho0, 1e-4);
}

// The same with solid sub-cycling (SphEngine::subCycleSolid): a structure 10
// times faster than the water's sound (c_L = 200 m/s), the water's step and 5
// solid sub-steps per half step, 60 steps through the impact
TEST(Gpu, SubCycledStructureCpuAndGpuAgree)
{
    using namespace sph::test::coupling;
    SolverSettings s = coupledSettings();
    s.materials[1] = sph::test::solidMaterial(200.0 * 200.0 * rhoStructure, 0.0, rhoStructure);
    s.solid = SolidScheme{};
    s.solid.momentum = SolidMomentumForm::conservative;
    s.solid.subCycling = true;
    const double dt = 0.25 * s.h() / (c0 + approach);
    const Agreement r = advanceBoth(s, waterAndStructure(), 60, dt, 5);
    expectSameMotion(r, 1e-3, 1e-2);
    EXPECT_LT(r.d.density / r.rho0, 1e-4);
}
