#include "freeFallCheck.H"
#include <gtest/gtest.h>

TEST(FreeFall, CpuMatchesAnalyticTrajectory)
{
    const auto r = sph::test::runFreeFall(sph::makeHostEngine);
    // single precision: 200 steps of round-off on O(1) coordinates
    const double tol = sizeof(sph::real) == 4 ? 2e-4 : 1e-10;
    EXPECT_LT(r.maxPositionError, tol);
    EXPECT_LT(r.maxVelocityError, tol);
    EXPECT_EQ(r.maxWallMotion, 0.0);
}

TEST(FreeFall, PeriodicAxisBringsTheWaterBackThroughTheOppositeFace)
{
    const auto r = sph::test::runFreeFall(sph::makeHostEngine, true);
    const double tol = sizeof(sph::real) == 4 ? 2e-4 : 1e-10;
    EXPECT_GT(r.wrapped, 10u);  // some crossed x = 0.9 (0.06 m of drift)
    EXPECT_LT(r.maxPositionError, tol);
    EXPECT_LT(r.maxVelocityError, tol);
    EXPECT_EQ(r.maxWallMotion, 0.0);
}
