// Periodic boundaries (domain { periodic (x y); } of blockParticlesDict,
// sphCore/neighbourGrid.H) on tests/regression/cases/periodicLayer: a water
// layer 10 dp deep at rest on a floor, its domain 10 dp x 10 dp periodic in
// x and y, so that it has no side faces and no side walls.
//   - Periodic: after 0.25 s (about 830 steps) nothing has moved: measured
//     (2026-12-21, FP32, h/dp = 1.5) a largest speed of about 1e-4 m/s
//     (0.02 % of sqrt(g H)) throughout. The same layer in a walled 10 dp x
//     10 dp tank reaches 6e-3 m/s (1 %) within 0.05 s from its side walls.
//     The bottom pressure of every floor-layer particle, those next to the
//     periodic faces included, is rho0 g H: a particle that missed its
//     images across a face would lack half its neighbourhood there.
//   - Without 'periodic' (the same domain, so the side walls are still not
//     made) the layer's sides are free: it spreads, and water leaves the
//     domain within 0.1 s.
#include "regressionCase.H"
#include "stateMetrics.H"
#include "caseIO/stateFile.H"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>

using namespace sph;
using namespace sph::regression;

namespace
{
constexpr double dp = 0.004, H = 0.04, L = 0.04, rho0 = 1000, g = 9.81;
}

TEST(PeriodicLayer, StaysAtRestWithoutSideFaces)
{
    const std::string c = solvedTestCase("periodicLayer", "periodicLayer", {});
    const TankGeometry tank{L, L, H, dp, rho0, g};
    const TankMetrics start = measureTank(readState(c + "/0/particles.h5"), tank);
    const TankMetrics end = measureTank(readState(latestStatePath(c)), tank);
    std::printf("at 0.25 s: %zu water particles, bottom pressure %.2f Pa (rho0 g H %.2f), spread %.2f Pa, "
                "largest speed %.3g m/s, surface %.5f-%.5f m\n",
                end.fluidParticles, end.bottomPressure, rho0 * g * H, end.bottomPressureSpread, end.maxSpeed,
                end.surfaceMin, end.surfaceMax);
    EXPECT_EQ(end.fluidParticles, start.fluidParticles);
    EXPECT_EQ(end.fluidOutsideTank, 0u);
    EXPECT_NEAR(end.bottomPressure, rho0 * g * H, 0.01 * rho0 * g * H);
    EXPECT_LT(end.bottomPressureSpread, 0.01 * rho0 * g * H);
    EXPECT_LT(end.maxSpeed, 0.002 * std::sqrt(g * H));
    EXPECT_LT(end.surfaceMax - end.surfaceMin, 0.1 * dp);
    std::filesystem::remove_all(c);
}

TEST(PeriodicLayer, WithoutThePeriodTheLayerSpreads)
{
    const std::string c = copyTestCase("periodicLayer", "periodicLayer-bounded");
    setEntry(c + "/system/blockParticlesDict", "domain/periodic", "()");  // no periodic axis
    setEntry(c + "/system/controlDict", "endTime", "0.1");
    ASSERT_EQ(runOnCase(SPH_BLOCKPARTICLES_EXE, c).exitCode, 0);
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("left the domain"), std::string::npos) << r.output;
    std::filesystem::remove_all(c);
}
