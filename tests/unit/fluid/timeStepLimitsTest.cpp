// Time-step limits: acoustic, viscous and body force.
#include "fluid/timeStepLimits.H"
#include "fluidTestUtils.H"
#include <gtest/gtest.h>

using namespace sph;
using sph::test::relErr;
using sph::test::roundOff;

TEST(TimeStepLimits, Coefficients)
{
    EXPECT_EQ(TimeStepLimits::acousticCoefficient, real(0.25));
    EXPECT_EQ(TimeStepLimits::viscousCoefficient, real(0.125));
    EXPECT_EQ(TimeStepLimits::bodyForceCoefficient, real(0.25));
}

TEST(TimeStepLimits, HandValues)
{
    // h = 1.3 mm, c0 = 30 m/s, |v|max = 2 m/s, mu = 0.05 Pa s, rho0 = 1000, |g| = 9.81
    const TimeStepLimits l = TimeStepLimits::compute(real(0.0013), 30, 2, real(0.05), 1000, real(9.81));
    EXPECT_LT(relErr(l.acoustic, 0.25 * 0.0013 / 32), roundOff);          // 1.015625e-5
    EXPECT_LT(relErr(l.viscous, 0.125 * 1000 * 0.0013 * 0.0013 / 0.05), roundOff);  // 4.225e-3
    EXPECT_LT(relErr(l.bodyForce, 0.25 * std::sqrt(0.0013 / 9.81)), roundOff);
    EXPECT_EQ(l.minimum(), l.acoustic);
    // very viscous fluid: the viscous limit governs
    const TimeStepLimits thick = TimeStepLimits::compute(real(0.0013), 30, 2, real(1000), 1000, real(9.81));
    EXPECT_LT(relErr(thick.minimum(), 0.125 * 1000 * 0.0013 * 0.0013 / 1000), roundOff);
    // inviscid, weightless: only the acoustic limit is finite
    const TimeStepLimits free = TimeStepLimits::compute(real(0.0013), 30, 0, 0, 1000, 0);
    EXPECT_TRUE(std::isinf(free.viscous));
    EXPECT_TRUE(std::isinf(free.bodyForce));
    EXPECT_LT(relErr(free.minimum(), 0.25 * 0.0013 / 30), roundOff);
}
