// Wendland C2 kernel: values, gradient, normalisation and gradient consistency.
#include "sphCore/wendlandKernel.H"
#include "sphCore/mat3.H"
#include "fluidTestUtils.H"
#include <gtest/gtest.h>

using namespace sph;
using sph::test::relErr;
using sph::test::roundOff;

TEST(WendlandC2, HandValues)
{
    const real h = real(0.013);
    const WendlandC2 W(h);
    const double alphaD = 21.0 / (16.0 * M_PI * 0.013 * 0.013 * 0.013);
    EXPECT_LT(relErr(W.valueAtZero(), alphaD), roundOff);
    EXPECT_LT(relErr(W.value(0), alphaD), roundOff);
    EXPECT_LT(relErr(W.value(h), alphaD * 3.0 / 16.0), roundOff);             // (1/2)^4 * 3
    EXPECT_LT(relErr(W.value(real(1.5) * h), alphaD * 4.0 / 256.0), roundOff); // (1/4)^4 * 4
    EXPECT_EQ(W.value(2 * h), real(0));
    EXPECT_EQ(W.value(3 * h), real(0));
    EXPECT_LT(relErr(W.supportRadius(), 2 * 0.013), roundOff);
    // (dW/dr)/r = -5 alphaD (1 - q/2)^3 / h^2
    EXPECT_LT(relErr(W.gradientFactor(0), -5.0 * alphaD / (0.013 * 0.013)), roundOff);
    EXPECT_LT(relErr(W.gradientFactor(h), -5.0 * alphaD / 8.0 / (0.013 * 0.013)), roundOff);
    EXPECT_EQ(W.gradientFactor(2 * h), real(0));
}

TEST(WendlandC2, GradientFactorMatchesFiniteDifference)
{
    const double h = 0.7;
    const WendlandC2T<double> W(h);
    for (double q = 0.1; q < 2.0; q += 0.1)
    {
        const double r = q * h, e = 1e-6 * h;
        const double dWdr = (W.value(r + e) - W.value(r - e)) / (2 * e);
        EXPECT_NEAR(W.gradientFactor(r) * r, dWdr, 1e-8 * std::abs(W.gradientFactor(0) * h)) << "q = " << q;
    }
}

TEST(WendlandC2, GradientPointsFromNeighbourTowardsParticle)
{
    // grad_i W(|x_i - x_j|) = x_ij (dW/dr)/r points from i towards j (W decreases with r)
    const real h = 1;
    const WendlandC2 W(h);
    const Vec3 xij(real(0.3), real(-0.4), real(1.2));  // |x_ij| = 1.3
    const Vec3 g = W.gradient(xij);
    const double dWdr = sph::test::wendlandDWdr(1.3, 1.0);
    EXPECT_LT(dWdr, 0);
    EXPECT_LT(relErr(g.x, dWdr * 0.3 / 1.3), roundOff);
    EXPECT_LT(relErr(g.y, dWdr * -0.4 / 1.3), roundOff);
    EXPECT_LT(relErr(g.z, dWdr * 1.2 / 1.3), roundOff);
}

// 1D radial quadrature (composite Simpson, double): int 4 pi r^2 W dr = 1 and
// the second moment of the gradient, -(4 pi/3) int r^4 (dW/dr)/r dr = 1
TEST(WendlandC2, RadialIntegralsAreOne)
{
    const double h = 0.37;
    const WendlandC2T<double> W(h);
    const int n = 2000;
    const double a = 2 * h, dr = a / n;
    double mass = 0, moment = 0;
    for (int k = 0; k <= n; ++k)
    {
        const double r = k * dr;
        const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
        mass += w * 4 * M_PI * r * r * W.value(r);
        moment += w * (-4.0 * M_PI / 3.0) * r * r * r * r * W.gradientFactor(r);
    }
    EXPECT_NEAR(mass * dr / 3, 1.0, 1e-6);
    EXPECT_NEAR(moment * dr / 3, 1.0, 1e-6);
}

// sum_j V_j W_ij on a full lattice, h = 1.3 dp, V_j = dp^3
TEST(WendlandC2, LatticeNormalisation)
{
    const real dp = real(0.01), h = real(1.3) * dp;
    const WendlandC2 W(h);
    double sum = 0;
    for (const Vec3& x : sph::test::cubicLattice<real>(dp, 3)) sum += double(dp * dp * dp) * W.value(norm(x));
    EXPECT_NEAR(sum, 1.0, 0.01);
}

// sum_j V_j x_ji (x) gradW_ij = identity on a full lattice
TEST(WendlandC2, LatticeGradientConsistency)
{
    const real dp = real(0.01), h = real(1.3) * dp;
    const WendlandC2 W(h);
    Mat3T<double> m;
    // particle i at the origin, x_ij = -x_j, x_ji = x_j
    for (const Vec3& xj : sph::test::cubicLattice<real>(dp, 3))
    {
        const Vec3 g = W.gradient(-xj);
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) m(a, b) += double(dp * dp * dp) * double(xj[a]) * double(g[b]);
    }
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) EXPECT_NEAR(m(a, b), a == b ? 1.0 : 0.0, 0.03) << a << b;
}
