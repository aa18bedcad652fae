// Continuity equation with delta-SPH, paper eq. (5).
#include "fluid/continuity.H"
#include "sphCore/wendlandKernel.H"
#include "fluidTestUtils.H"
#include <gtest/gtest.h>

using namespace sph;
using sph::test::relErr;
using sph::test::roundOff;

namespace
{
const real rho0 = 1000, c0 = 20, h = real(0.013), delta = real(0.1);
const Vec3 gravity(0, 0, real(-9.81));
const TaitEos eos(rho0, c0);
// pow(1 + x, 1/gamma) - 1 for |x| ~ 1e-3 keeps about gamma ulp(1) / |x| of relative precision
const double hydrostaticRoundOff = std::is_same<real, float>::value ? 5e-4 : 1e-9;

template <DensityDiffusion D>
ContinuityPair<D> continuity()
{
    return ContinuityPair<D>(eos, h, delta, gravity);
}
}

// two particles: i at (r,0,0) moving towards j at the origin
TEST(Continuity, VelocityDivergenceHandCalculation)
{
    const double r = 0.011, m = 0.002, vx = -1.5;
    const WendlandC2 W(h);
    const Vec3 xij(real(r), 0, 0), vij(real(vx), 0, 0);
    const real drho = continuity<DensityDiffusion::none>()(xij, vij, 1000, 1000, 0, real(m), W.gradient(xij));
    // m_j v_ij . gradW_ij = m vx dW/dr (x_ij/r = e_x)
    const double expected = m * vx * sph::test::wendlandDWdr(r, 0.013);
    EXPECT_GT(expected, 0);  // approaching particles compress
    EXPECT_LT(relErr(drho, expected), 10 * roundOff);
}

TEST(Continuity, NoneHasNoDiffusion)
{
    const WendlandC2 W(h);
    const Vec3 xij(real(0.004), real(0.007), real(-0.002)), vij(real(0.3), real(-0.2), real(0.5));
    const auto c = continuity<DensityDiffusion::none>();
    EXPECT_EQ(c.densityDiffusion(xij, 1000, 1010, 300, real(0.002), W.gradient(xij)), real(0));
    EXPECT_EQ(c(xij, vij, 1000, 1010, 300, real(0.002), W.gradient(xij)),
              real(0.002) * dot(vij, W.gradient(xij)));
}

// delta h c0 2 (m_j/rho_j)(rho_j - rho_i) (x_ji . gradW_ij)/(r^2 + 0.01 h^2): diffusive
TEST(Continuity, DensityDiffusionHandCalculationAndSign)
{
    const double r = 0.009, m = 0.0021, rhoi = 1012, rhoj = 1001;
    const WendlandC2 W(h);
    const Vec3 xij(0, real(r), 0);
    const auto c = continuity<DensityDiffusion::molteniColagrossi>();
    const real d = c.densityDiffusion(xij, real(rhoi), real(rhoj), 300, real(m), W.gradient(xij));
    const double hh = 0.013;
    const double xjiDotGrad = -r * sph::test::wendlandDWdr(r, hh);  // x_ji = -r e_y, gradW = dW/dr e_y
    const double expected = 0.1 * hh * 20 * 2 * (m / rhoj) * (rhoj - rhoi) * xjiDotGrad / (r * r + 0.01 * hh * hh);
    EXPECT_LT(expected, 0);  // the denser particle loses density
    EXPECT_LT(relErr(d, expected), 1e-4);
    // full pair = divergence + diffusion
    const Vec3 vij(real(0.2), real(0.1), 0);
    EXPECT_NEAR(c(xij, vij, real(rhoi), real(rhoj), 300, real(m), W.gradient(xij)),
                real(m) * dot(vij, W.gradient(xij)) + d, 1e-5 * std::abs(expected));
}

// rho^H_ij = rho_j [ (1 + rho_j g . x_ij / (p0 + p_j))^(1/gamma) - 1 ]: i above j
// gives rho^H < 0; at the free surface (p_j = 0, rho_j = rho0) it is the paper's
// rho0 [ (1 + rho0 g . x_ij / p0)^(1/gamma) - 1 ]
TEST(Continuity, HydrostaticDensityDifferenceHandValue)
{
    const auto c = continuity<DensityDiffusion::fourtakas>();
    const double dz = 0.01;  // i above j
    const double p0 = 20.0 * 20.0 * 1000.0 / 7.0;
    const double paper = 1000 * (std::pow(1 - 1000 * 9.81 * dz / p0, 1.0 / 7.0) - 1);
    EXPECT_LT(paper, 0);
    EXPECT_LT(relErr(c.hydrostaticDensityDifference(Vec3(0, 0, real(dz)), 1000, 0), paper), hydrostaticRoundOff);
    const double rhoj = 1004, pj = 2000;
    const double atDepth = rhoj * (std::pow(1 - rhoj * 9.81 * dz / (p0 + pj), 1.0 / 7.0) - 1);
    EXPECT_LT(relErr(c.hydrostaticDensityDifference(Vec3(0, 0, real(dz)), real(rhoj), real(pj)), atDepth),
              hydrostaticRoundOff);
}

// At any depth rho^H_ij is the exact Tait density difference rho(p_i) - rho(p_j)
// for p_i = p_j + rho_j g . x_ij; the paper's form (about p = 0) is off by the
// relative amount (1 - 1/gamma) p_j / p0.
TEST(Continuity, HydrostaticDensityDifferenceIsExactForTheEos)
{
    const auto c = continuity<DensityDiffusion::fourtakas>();
    const TaitEosT<double> e(1000, 20);
    for (double pj : {0.0, 1000.0, 5000.0, 20000.0})
        for (const Vec3& xij : {Vec3(0, 0, real(0.01)), Vec3(real(0.004), real(-0.003), real(-0.012))})
        {
            const double rhoj = e.density(pj);
            const double pi = pj + rhoj * -9.81 * double(xij.z);
            const double exact = e.density(pi) - rhoj;
            const double got = c.hydrostaticDensityDifference(xij, real(rhoj), real(pj));
            EXPECT_LT(relErr(got, exact), hydrostaticRoundOff) << "p_j = " << pj;
            const double paper = 1000 * (std::pow(1 + 1000 * -9.81 * double(xij.z) / e.p0, 1.0 / 7.0) - 1);
            if (pj >= 5000)
            {
                EXPECT_GT(relErr(paper, exact), 0.5 * (1 - 1 / 7.0) * pj / e.p0);
            }
        }
}

// Particle i in the top layer of a hydrostatic column (free surface z = 0, fluid
// z < 0, p = rho0 |g| depth, rho from the inverse EOS): its neighbourhood is
// truncated, so plain delta-SPH diffuses density towards i; with the hydrostatic
// correction every pair term vanishes.
TEST(Continuity, DiffusionVanishesInHydrostaticStateOnlyWithCorrection)
{
    const real dp = real(0.01), hk = real(1.3) * dp;
    const WendlandC2 W(hk);
    const TaitEos e(rho0, c0);
    const ContinuityPair<DensityDiffusion::molteniColagrossi> plain(e, hk, delta, gravity);
    const ContinuityPair<DensityDiffusion::fourtakas> corrected(e, hk, delta, gravity);
    auto densityAt = [&](real z) { return e.density(rho0 * real(9.81) * (-z)); };

    const Vec3 xi(0, 0, real(-0.5) * dp);
    const real rhoi = densityAt(xi.z);
    double sumPlain = 0, sumCorrected = 0, sumAbsPlain = 0;
    int neighbours = 0;
    for (const Vec3& offset : sph::test::cubicLattice<real>(dp, 3))
    {
        const Vec3 xj = xi + offset;
        const Vec3 xij = xi - xj;
        if (xj.z > 0 || norm(xij) >= W.supportRadius() || norm(xij) == 0) continue;
        ++neighbours;
        const real rhoj = densityAt(xj.z);
        const real mj = rho0 * dp * dp * dp;
        const real pj = e.pressure(rhoj);
        const double termPlain = plain.densityDiffusion(xij, rhoi, rhoj, pj, mj, W.gradient(xij));
        sumPlain += termPlain;
        sumAbsPlain += std::abs(termPlain);
        sumCorrected += corrected.densityDiffusion(xij, rhoi, rhoj, pj, mj, W.gradient(xij));
    }
    ASSERT_GT(neighbours, 20);
    EXPECT_GT(sumPlain, 0);  // denser neighbours below feed density into i
    EXPECT_LT(std::abs(sumCorrected), 0.01 * sumPlain);
    EXPECT_LT(std::abs(sumCorrected), 0.01 * sumAbsPlain);
}
