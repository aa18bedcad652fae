// CPU versus GPU on the same weakly compressible case: both backends advance
// the same initial state by the same steps; the states are compared particle
// by particle (matched by id). The case is prepared by bin/gpuCheck
// (blockParticles on tutorials/damBreak3D) and named by SPH_AGREEMENT_CASE.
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
};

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
    return d;
}
}

TEST(Gpu, WeaklyCompressibleCpuAndGpuAgree)
{
    const char* dir = std::getenv("SPH_AGREEMENT_CASE");
    if (!dir) GTEST_SKIP() << "SPH_AGREEMENT_CASE not set (bin/gpuCheck sets it)";
    const std::string caseDir = dir;
    const SolverSettings settings = readSolverSettings(caseDir);
    const TimeControl tc = TimeControl::read(caseDir);
    const ParticleFields initial = readState(stateFilePath(caseDir, "0"));
    auto cpu = makeHostEngine(settings, initial);
    auto gpu = makeCudaEngine(settings, initial);
    const int steps = 250;
    for (int k = 0; k < steps; ++k)
    {
        cpu->step(tc.deltaT);
        gpu->step(tc.deltaT);
    }
    ParticleFields a, b;
    cpu->download(a);
    gpu->download(b);
    ASSERT_EQ(a.count(), b.count());
    const Difference d = compare(a, b);
    const double vmax = std::max(cpu->maxSpeed(), 1e-12);
    const double rho0 = settings.fluid().rho0;
    std::printf("CPU vs GPU after %d steps of %g s, %zu particles: max |dx| = %.3e m (%.3e dp), "
                "max |dv| = %.3e m/s (%.3e of max speed %.3f), max |drho| = %.3e kg/m3 (%.3e of rho0)\n",
                steps, tc.deltaT, a.count(), d.position, d.position / settings.dp, d.velocity, d.velocity / vmax,
                vmax, d.density, d.density / rho0);
    // single precision, different summation order of the same pair terms:
    // differences stay at round-off level over this smooth start of the flow
    EXPECT_LT(d.position / settings.dp, 1e-3);
    EXPECT_LT(d.velocity / vmax, 1e-2);
    EXPECT_LT(d.density / rho0, 1e-4);
}
