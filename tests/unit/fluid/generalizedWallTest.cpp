// Generalized wall (Adami et al. 2012): pressure extrapolation eq. (9), wall
// density eq. (10), no-slip wall velocity.
#include "boundary/generalizedWall.H"
#include "sphCore/wendlandKernel.H"
#include "fluidTestUtils.H"
#include <gtest/gtest.h>

using namespace sph;
using sph::test::relErr;
using sph::test::roundOff;

namespace
{
const real dp = real(0.01), height = real(0.1), rho0 = 1000, g = real(9.81);
const TaitEos eos(rho0, 20);

// Fluid fills 0 < z < height above a wall (z < 0), particles at cell centres,
// hydrostatic p = rho0 g (height - z), rho from the inverse EOS (or rho0 when
// incompressible), velocity vf. Returns the sums of the wall particle at (0, 0, zw).
WallExtrapolationSums hydrostaticSums(real zw, const Vec3& vf, bool incompressible = false)
{
    const WendlandC2 W(real(1.3) * dp);
    WallExtrapolationSums s;
    const Vec3 xw(0, 0, zw);
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j)
            for (int k = 0; k < 10; ++k)
            {
                const Vec3 xf(real(i) * dp, real(j) * dp, (real(k) + real(0.5)) * dp);
                const Vec3 xwf = xw - xf;
                const real Wwf = W.value(norm(xwf));
                if (Wwf == 0) continue;
                const real pf = rho0 * g * (height - xf.z);
                s.add(xwf, Wwf, pf, incompressible ? rho0 : eos.density(pf), vf);
            }
    return s;
}
}

// a wall particle below the column gets the hydrostatic rho0 g depth
TEST(GeneralizedWall, HydrostaticColumnPressure)
{
    const GeneralizedWall wall{eos, Vec3(0, 0, -g)};
    for (real zw : {real(-0.5) * dp, real(-1.5) * dp})  // the wall layers within 2h of the fluid
    {
        const WallExtrapolationSums s = hydrostaticSums(zw, Vec3());
        ASSERT_GT(s.weight, 0);
        const WallState w = wall.finish(s, Vec3(), Vec3());
        const double expected = 1000 * 9.81 * (0.1 - double(zw));
        // higher than the nearest fluid layer (z = dp/2)
        EXPECT_GT(w.pressure, rho0 * g * (height - real(0.5) * dp));
        // rho_f instead of rho0 in eq. (9) adds (rho_f/rho0 - 1) ~ 2.5e-3 times the
        // hydrostatic difference across <= 2h, relative ~ 2.5e-3 * 2h/(height - zw) < 6e-4
        EXPECT_LT(relErr(w.pressure, expected), 6e-4) << "zw = " << zw;
        // eq. (9) is exact for an incompressible column
        const WallState wi = wall.finish(hydrostaticSums(zw, Vec3(), true), Vec3(), Vec3());
        EXPECT_LT(relErr(wi.pressure, expected), 10 * roundOff) << "zw = " << zw;
        EXPECT_LT(relErr(w.density, eos.density(w.pressure)), roundOff);
        EXPECT_GT(w.density, rho0);
    }
}

// (g - a_w) enters: a wall accelerating upwards without gravity equals a wall at rest under gravity
TEST(GeneralizedWall, AccelerationActsAsMinusGravity)
{
    const WallExtrapolationSums s = hydrostaticSums(real(-0.5) * dp, Vec3());
    const WallState atRest = GeneralizedWall{eos, Vec3(0, 0, -g)}.finish(s, Vec3(), Vec3());
    const WallState accelerating = GeneralizedWall{eos, Vec3()}.finish(s, Vec3(0, 0, g), Vec3());
    EXPECT_LT(relErr(accelerating.pressure, atRest.pressure), roundOff);
    // without (g - a_w) the wall would just average the fluid pressure: lower
    const WallState noBodyForce = GeneralizedWall{eos, Vec3()}.finish(s, Vec3(), Vec3());
    EXPECT_LT(noBodyForce.pressure, atRest.pressure - rho0 * g * real(0.5) * dp);
}

// v_w = 2 v_prescribed - sum v_f W / sum W
TEST(GeneralizedWall, NoSlipVelocity)
{
    const Vec3 vf(real(0.4), real(-0.3), real(0.1)), vWall(real(0.2), 0, real(-0.05));
    const WallExtrapolationSums s = hydrostaticSums(real(-0.5) * dp, vf);
    const WallState w = GeneralizedWall{eos, Vec3(0, 0, -g)}.finish(s, Vec3(), vWall);
    EXPECT_NEAR(w.velocity.x, 2 * 0.2 - 0.4, 10 * roundOff);
    EXPECT_NEAR(w.velocity.y, 0.3, 10 * roundOff);
    EXPECT_NEAR(w.velocity.z, 2 * -0.05 - 0.1, 10 * roundOff);
}

// three fluid neighbours by hand
TEST(GeneralizedWall, HandCalculation)
{
    const Vec3 gv(0, 0, -g), aw(real(1), 0, real(2));
    WallExtrapolationSums s;
    const double W[3] = {2.0, 1.0, 0.5}, p[3] = {100, 200, 50}, rho[3] = {1001, 1002, 1000.5};
    const Vec3 x[3] = {Vec3(real(-0.01), 0, real(-0.005)), Vec3(0, real(0.01), real(-0.012)), Vec3(real(0.004), 0, 0)};
    const Vec3 v[3] = {Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 4)};
    for (int f = 0; f < 3; ++f) s.add(x[f], real(W[f]), real(p[f]), real(rho[f]), v[f]);
    const WallState w = GeneralizedWall{eos, gv}.finish(s, aw, Vec3());
    double num = 0, den = 0;
    for (int f = 0; f < 3; ++f)
    {
        num += p[f] * W[f] + ((0 - 1.0) * x[f].x + (-9.81 - 2.0) * x[f].z) * rho[f] * W[f];
        den += W[f];
    }
    EXPECT_LT(relErr(w.pressure, num / den), 10 * roundOff);
    EXPECT_NEAR(w.velocity.x, -1.0 * 2.0 / 3.5, 10 * roundOff);
    EXPECT_NEAR(w.velocity.y, -2.0 * 1.0 / 3.5, 10 * roundOff);
    EXPECT_NEAR(w.velocity.z, -4.0 * 0.5 / 3.5, 10 * roundOff);
}

TEST(GeneralizedWall, NoFluidNeighbours)
{
    const WallState w = GeneralizedWall{eos, Vec3(0, 0, -g)}.finish(WallExtrapolationSums{}, Vec3(), Vec3(1, 2, 3));
    EXPECT_EQ(w.pressure, real(0));
    EXPECT_EQ(w.density, rho0);
    EXPECT_EQ(w.velocity.y, real(2));
}

// A boundary particle accelerating away from the water so fast that eq. (9)
// gives p_w < -p0 (where eq. (10) has no real density): p_w is held at the
// pressure of 0.5 rho0, and rho_w = 0.5 rho0, finite
TEST(GeneralizedWall, PressureHeldAboveTheLowestAdmissible)
{
    const WallExtrapolationSums s = hydrostaticSums(real(-0.5) * dp, Vec3());
    // the fluid lies above (+z): an acceleration of the wall downwards
    // (away from it) of 1e6 m/s^2 lowers p_w by about rho0 a dp/2 = 5e6 Pa > p0 = 5.7e4 Pa
    const WallState w = GeneralizedWall{eos, Vec3(0, 0, -g)}.finish(s, Vec3(0, 0, real(-1e6)), Vec3());
    EXPECT_NEAR(w.pressure, eos.pressure(real(0.5) * rho0), 1e-3 * eos.p0);
    EXPECT_NEAR(w.density, real(0.5) * rho0, 1e-3 * rho0);
}
