// Tait equation of state, paper eq. (4), its inverse (eq. (10)) and sound speed.
#include "fluid/taitEos.H"
#include "fluidTestUtils.H"
#include <gtest/gtest.h>

using namespace sph;
using sph::test::relErr;
using sph::test::roundOff;

TEST(TaitEos, HandValues)
{
    const TaitEos eos(1000, 20);
    const double p0 = 20.0 * 20.0 * 1000.0 / 7.0;
    EXPECT_LT(relErr(eos.p0, p0), roundOff);
    EXPECT_EQ(eos.gamma, real(7));
    EXPECT_EQ(eos.pressure(1000), real(0));
    // 1.01^7 - 1 = 0.0721353521...
    EXPECT_LT(relErr(eos.pressure(1010), p0 * 0.07213535210701), 5e-5);
    // 0.99^7 - 1 = -0.0679347...
    EXPECT_LT(relErr(eos.pressure(990), p0 * -0.06793465209301), 5e-5);
}

TEST(TaitEos, InverseIsWallDensity)
{
    const TaitEos eos(1000, 30);
    for (real rho : {real(970), real(999.5), real(1000), real(1003), real(1040)})
        EXPECT_LT(relErr(eos.density(eos.pressure(rho)), rho), roundOff) << rho;
    // eq. (10) by hand: p = 0.1 p0 -> rho = rho0 1.1^(1/7)
    EXPECT_LT(relErr(eos.density(real(0.1) * eos.p0), 1000.0 * std::pow(1.1, 1.0 / 7.0)), roundOff);
}

TEST(TaitEos, SoundSpeedIsSqrtDpDrho)
{
    const TaitEosT<double> eos(1000, 30);
    EXPECT_DOUBLE_EQ(eos.soundSpeed(1000), 30);
    for (double rho : {980.0, 1000.0, 1025.0})
    {
        const double e = 1e-4;
        const double dpdrho = (eos.pressure(rho + e) - eos.pressure(rho - e)) / (2 * e);
        EXPECT_NEAR(eos.soundSpeed(rho), std::sqrt(dpdrho), 1e-6) << rho;
    }
    // c0 (rho/rho0)^3 for gamma = 7
    EXPECT_NEAR(eos.soundSpeed(1020), 30 * std::pow(1.02, 3), 1e-12);
}
