// The weakly compressible fluid at rest (tutorials/hydrostaticTank, coarse):
// the generalized wall's pressure under the column after one step, and the tank
// after 0.5 s: bottom pressure, residual speed, no lost particle, flat surface.
#include "regressionCase.H"
#include "stateMetrics.H"
#include "caseIO/stateFile.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleKind.H"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>

using namespace sph;
using namespace sph::regression;

namespace
{
// tutorials/hydrostaticTank at the coarse spacing
constexpr double dp = 0.01, H = 0.1, L = 0.2, W = 4 * dp, rho0 = 1000, g = 9.81;

std::string preparedTank(const std::string& tag, const std::string& endTime)
{
    const std::string c = copyTutorial("hydrostaticTank", tag);
    setEntry(c + "/system/blockParticlesDict", "dp", std::to_string(dp));
    setEntry(c + "/system/controlDict", "endTime", endTime);
    setEntry(c + "/system/controlDict", "deltaT", "2e-4");
    const RunResult b = runOnCase(SPH_BLOCKPARTICLES_EXE, c);
    EXPECT_EQ(b.exitCode, 0) << b.output;
    return c;
}
}

// Adami wall, eq. (9): the wall layers under the resting column carry the
// hydrostatic pressure of their depth, rho0 g (H - z_w), after one evaluation
// (one step of 2e-4 s: the fluid has not moved measurably). The extrapolation
// is exact for a linear pressure field, up to the fluid's density rho_f =
// rho0 (1 + O(rho0 g H / (rho0 c0^2))) in its gravity term: 0.2 % tolerance.
TEST(HydrostaticTank, WallPressureUnderTheColumn)
{
    const std::string c = preparedTank("wallPressure", "2e-4");
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const ParticleFields s = readState(latestStatePath(c));
    const std::size_t n = s.count();
    const real* x = s.get<real>(fieldName::position);
    const real* p = s.get<real>(fieldName::pressure);
    const std::int8_t* kind = s.get<std::int8_t>(fieldName::kind);
    int checked[2] = {0, 0};
    for (std::size_t i = 0; i < n; ++i)
    {
        const double xi = x[i], yi = x[n + i], zi = x[2 * n + i];
        if (kind[i] != std::int8_t(ParticleKind::wall) || !(xi > 0 && xi < L && yi > 0 && yi < W)) continue;
        for (int layer = 0; layer < 2; ++layer)
        {
            const double zw = -(layer + 0.5) * dp;
            if (std::abs(zi - zw) > 1e-3 * dp) continue;
            const double expected = rho0 * g * (H - zw);
            EXPECT_NEAR(p[i], expected, 2e-3 * expected) << "wall particle at " << xi << " " << yi << " " << zi;
            ++checked[layer];
        }
    }
    EXPECT_EQ(checked[0], int(std::lround(L / dp * W / dp)));
    EXPECT_EQ(checked[1], checked[0]);
    std::filesystem::remove_all(c);
}

// 0.5 s of the tank at rest (2500 steps), tutorials/hydrostaticTank/README.md
// gives the 2 s run. Measured at 0.5 s (single precision, h/dp = 1.5): bottom
// pressure +0.98 % of rho0 g H, largest speed 0.11 % of sqrt(g H), surface
// heights within 0.08 dp. The bounds leave room for round-off and the slow
// settling that is still going on at 0.5 s: the pressure is held to 1.5 % (the
// tutorial's 1 % target is for the settled state at 2 s), the speed to 0.5 %,
// the surface to dp/4.
TEST(HydrostaticTank, StaysAtRest)
{
    constexpr double pressureTolerance = 0.015, speedTolerance = 0.005, surfaceTolerance = 0.25;
    const std::string c = preparedTank("atRest", "0.5");
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const TankGeometry tank{L, W, H, dp, rho0, g};
    const TankMetrics start = measureTank(readState(c + "/0/particles.h5"), tank);
    const TankMetrics end = measureTank(readState(latestStatePath(c)), tank);
    EXPECT_EQ(end.fluidParticles, start.fluidParticles);
    EXPECT_EQ(end.fluidOutsideTank, 0u);
    EXPECT_NEAR(end.bottomPressure, rho0 * g * H, pressureTolerance * rho0 * g * H);
    EXPECT_LT(end.maxSpeed, speedTolerance * std::sqrt(g * H));
    EXPECT_LT(end.surfaceMax - end.surfaceMin, surfaceTolerance * dp);
    std::filesystem::remove_all(c);
}
