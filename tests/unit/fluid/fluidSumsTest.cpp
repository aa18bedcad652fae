// The summed forms the neighbour loops use (fluidRates.H) against the pair
// formulas: the momentum sum with the factors of i taken out of the sum, and the
// symmetric part of the velocity gradient. And the lattice property behind the
// hydrostatic tank's pressure offset at h/dp = 1.3.
#include "fluid/momentum.H"
#include "fluid/velocityGradient.H"
#include "sphCore/wendlandKernel.H"
#include "fluidTestUtils.H"
#include <gtest/gtest.h>
#include <random>

using namespace sph;
using sph::test::relErr;
using sph::test::roundOff;

namespace
{
const real h = real(0.013);
const TaitEos eos(1000, 20);

SymMat3 randomSym(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(-1, 1);
    return SymMat3(real(u(rng)), real(u(rng)), real(u(rng)), real(u(rng)), real(u(rng)), real(u(rng)));
}
}

// (T_i - P_i I) G_i + sum_j m_j (T_j - (P_j + pi_ij) I) gradW_ij equals the sum of the pair terms
TEST(FluidSums, MomentumSumEqualsSumOfPairs)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const WendlandC2 W(h);
    const FluidMomentumPair full{ArtificialViscosity(eos, h, real(0.5), real(0.8))};
    for (int trial = 0; trial < 20; ++trial)
    {
        const real rhoi = real(1000 + 10 * u(rng)), pi = eos.pressure(rhoi);
        const SymMat3 taui = randomSym(rng);
        const Vec3 vi(real(u(rng)), real(u(rng)), real(u(rng)));
        Vec3 pairSum;
        double scale = 0;
        FluidMomentumSumT<real> sum;
        for (int j = 0; j < 30; ++j)
        {
            const Vec3 xij = Vec3(real(u(rng)), real(u(rng)), real(u(rng))) * real(0.014);
            const Vec3 vij = vi - Vec3(real(u(rng)), real(u(rng)), real(u(rng)));
            const real rhoj = real(1000 + 10 * u(rng)), pj = eos.pressure(rhoj), mj = real(0.002 * (1 + 0.2 * u(rng)));
            const SymMat3 tauj = randomSym(rng);
            const Vec3 gradW = W.gradient(xij);
            const Vec3 a = full(xij, vij, rhoi, rhoj, pi, pj, mj, taui, tauj, gradW);
            pairSum += a;
            scale += norm(a);
            full.add(sum, xij, vij, rhoi, rhoj, pj / (rhoj * rhoj), mj, tauj * (real(1) / (rhoj * rhoj)), gradW);
        }
        const Vec3 summed = full.total(sum, pi / (rhoi * rhoi), taui * (real(1) / (rhoi * rhoi)));
        EXPECT_GT(scale, 0);
        EXPECT_LT(norm(summed - pairSum), 20 * roundOff * scale) << "trial " << trial;
    }
}

// symmetric() is the symmetric part of the pair's velocity gradient, and
// viscousStressOfStrainRate of it the stress of eq. (3)
TEST(FluidSums, SymmetricVelocityGradientPair)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const WendlandC2 W(h);
    for (int trial = 0; trial < 20; ++trial)
    {
        const Vec3 xij = Vec3(real(u(rng)), real(u(rng)), real(u(rng))) * real(0.014);
        const Vec3 vij(real(u(rng)), real(u(rng)), real(u(rng)));
        const real rhoj = real(1000 + 10 * u(rng)), mj = real(0.002);
        const Mat3 l = VelocityGradientPair()(vij, rhoj, mj, W.gradient(xij));
        const SymMat3 d = VelocityGradientPair().symmetric(vij, rhoj, mj, W.gradient(xij));
        const SymMat3 tau = viscousStress(l, real(0.05)), tauD = viscousStressOfStrainRate(d, real(0.05));
        double big = 0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) big = std::max(big, double(std::abs(tau(a, b))));
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
            {
                EXPECT_NEAR(d(a, b), real(0.5) * (l(a, b) + l(b, a)), 4 * roundOff * big / 0.1) << a << b;
                EXPECT_NEAR(tauD(a, b), tau(a, b), 4 * roundOff * big) << a << b;
            }
    }
}

// A linear pressure field p = -rho0 g z on a full cubic lattice: the SPH pressure
// gradient sum_j V (p_j - p_i) gradW_ij recovers dp/dz only to the lattice's
// gradient moment sum_j V z_ij^2 |dW/dr|/r, which is 0.9789 at h/dp = 1.3
// (2.1 % short: in SPH equilibrium the pressure stands about 2 % above rho0 g depth)
// and 1.0006 at h/dp = 1.5 (tutorials/hydrostaticTank/README.md).
TEST(FluidSums, LatticeGradientMoment)
{
    for (const auto& [hOverDp, expected] : {std::pair<double, double>{1.3, 0.978896}, {1.5, 1.000619}})
    {
        const real dp = real(0.01);
        const WendlandC2 W(real(hOverDp) * dp);
        double moment = 0;
        for (const Vec3& xj : sph::test::cubicLattice<real>(dp, 4))
        {
            if (norm2(xj) == 0) continue;
            const Vec3 xij = -xj;  // i at the origin
            moment += -double(dp * dp * dp) * double(xij.z) * double(W.gradient(xij).z);
        }
        EXPECT_LT(relErr(moment, expected), 1e-5) << "h/dp = " << hOverDp;
    }
}
