// Solid momentum and continuity pair terms (eqs. 13-14, 21-22), artificial
// pressure (eq. 15) and artificial viscosity (eq. 7) between solid particles.
#include "solid/artificialPressure.H"
#include "solid/elasticMaterial.H"
#include "solid/kernelGradientCorrection.H"
#include "solid/solidArtificialViscosity.H"
#include "solid/solidMomentum.H"
#include "sphCore/wendlandKernel.H"
#include <gtest/gtest.h>
#include <cmath>
#include <limits>

using namespace sph;

namespace
{
const double eps = std::numeric_limits<real>::epsilon();
const double dp = 1e-3, h = 1.3 * dp;
const ElasticMaterial rubber = ElasticMaterial::from(real(12e6), real(0.45), real(1100));

struct Particle
{
    Vec3 x, v;
    real rho, m, p;
    SymMat3 S;
};

const Particle Pi{Vec3(0.1, 0.2, 0.05), Vec3(0.3, -0.1, 0.2), real(1101), real(1.1e-6), real(3e4),
                  SymMat3(1e4, -2e4, 1e4, 5e3, -7e3, 2e3)};
const Particle Pj{Vec3(real(0.1 + 0.9 * dp), real(0.2 + 0.5 * dp), real(0.05 - 0.4 * dp)), Vec3(-0.2, 0.1, 0.0),
                  real(1098), real(1.3e-6), real(-2e4), SymMat3(-3e3, 1e3, 2e3, -4e3, 6e3, 1e4)};

// dv_i/dt contribution of j with B = I and f_ij = 1
Vec3 acceleration(const Particle& a, const Particle& b)
{
    const WendlandC2 W{real(h)};
    const ArtificialViscosity visc = solidArtificialViscosity(rubber, real(h), real(1.5), real(1.5));
    const ArtificialPressure ap = ArtificialPressure::from(real(0.25), W.valueAtZero(), W.value(real(dp)));
    const Vec3 xab = a.x - b.x;
    const Vec3 What = correctedGradient(Mat3::identity(), W.gradient(xab));
    return solidMomentumTerm(b.m, cauchyStress(a.S, a.p), a.rho, cauchyStress(b.S, b.p), b.rho,
                             visc(xab, a.v - b.v, a.rho, b.rho), ap(a.p, a.rho, b.p, b.rho, W.value(norm(xab))),
                             What);
}
}

TEST(SolidMomentum, PairTermMatchesHandCalculation)
{
    // sigma_i/rho_i^2 + sigma_j/rho_j^2 with rho = 1: sigma_i + sigma_j
    const SymMat3 si(1, 2, 3, 0.5, 0, 0), sj(-1, 0, 1, 0, 0, 0.25);
    const Vec3 a = solidMomentumTerm(2, si, 1, sj, 1, real(0.5), real(0.25), Vec3(1, 2, 3));
    // M = diag(0, 2, 4) + xy 0.5 + xz 0.25, minus 0.75 I; a = 2 M (1,2,3)
    EXPECT_NEAR(a.x, 2 * (-0.75 * 1 + 0.5 * 2 + 0.25 * 3), 8 * eps);
    EXPECT_NEAR(a.y, 2 * (0.5 * 1 + 1.25 * 2), 8 * eps);
    EXPECT_NEAR(a.z, 2 * (0.25 * 1 + 3.25 * 3), 40 * eps);
    EXPECT_EQ(solidContinuityTerm(2, Vec3(1, -1, 0.5), Vec3(1, 2, 3)), real(2 * (1 - 2 + 1.5)));
}

TEST(SolidMomentum, CauchyStressIsDeviatoricMinusPressure)
{
    const SymMat3 s = cauchyStress(SymMat3(1, 2, 3, 4, 5, 6), 10);
    EXPECT_EQ(s.xx, -9);
    EXPECT_EQ(s.yy, -8);
    EXPECT_EQ(s.zz, -7);
    EXPECT_EQ(s.xy, 4);
    EXPECT_EQ(s.yz, 5);
    EXPECT_EQ(s.xz, 6);
}

// With B = I every ingredient is symmetric under i <-> j except gradW, which
// changes sign exactly, so the pair forces cancel (Newton's third law).
TEST(SolidMomentum, PairForcesAreAntisymmetricWithUncorrectedGradient)
{
    const Vec3 aij = acceleration(Pi, Pj), aji = acceleration(Pj, Pi);
    ASSERT_GT(norm(aij), real(1));  // approaching pair: viscosity and stress both act
    const Vec3 fij = aij * Pi.m, fji = aji * Pj.m;
    const double scale = norm(fij);
    EXPECT_NEAR(fij.x, -fji.x, 4 * eps * scale);
    EXPECT_NEAR(fij.y, -fji.y, 4 * eps * scale);
    EXPECT_NEAR(fij.z, -fji.z, 4 * eps * scale);

    // equal masses: bit-exact
    Particle q = Pj;
    q.m = Pi.m;
    const Vec3 bij = acceleration(Pi, q), bji = acceleration(q, Pi);
    EXPECT_EQ(bij.x, -bji.x);
    EXPECT_EQ(bij.y, -bji.y);
    EXPECT_EQ(bij.z, -bji.z);
}

TEST(ArtificialPressure, FollowsEquation15)
{
    const WendlandC2 W{real(h)};
    const real W0 = W.valueAtZero(), Wdp = W.value(real(dp));
    const ArtificialPressure ap = ArtificialPressure::from(real(0.25), W0, Wdp);
    const double n = double(W0) / double(Wdp);
    EXPECT_NEAR(ap.exponent, n, 4 * eps * n);
    const double strength = 0.25 * (3e4 / (1101.0 * 1101.0) + 2e4 / (1098.0 * 1098.0));  // |p| of both
    // at the reference spacing the kernel ratio is 1
    EXPECT_NEAR(ap(3e4, 1101, -2e4, 1098, Wdp), strength, 10 * eps * strength);
    // closer than dp: stronger, by [W(d)/W(dp)]^n
    const double d = 0.8 * dp, ratio = double(W.value(real(d))) / double(Wdp);
    EXPECT_NEAR(ap(3e4, 1101, -2e4, 1098, W.value(real(d))), strength * std::pow(ratio, n),
                200 * eps * strength * std::pow(ratio, n));
    EXPECT_GT(ratio, 1);
    EXPECT_EQ(ap(0, 1101, 0, 1098, Wdp), 0);
}

TEST(SolidArtificialViscosity, UsesTheSolidSoundSpeedForApproachingPairs)
{
    const ArtificialViscosity visc = solidArtificialViscosity(rubber, real(h), real(1.5), real(1.5));
    const Vec3 xij(real(dp), 0, 0), vij(-1, 0, 0);  // approaching
    const double mu = h * -dp / (dp * dp + 0.01 * h * h);
    const double c = std::sqrt(double(rubber.K) / 1100.0);
    const double expected = (-1.5 * c * mu + 1.5 * mu * mu) / 1100.0;
    EXPECT_NEAR(visc(xij, vij, 1100, 1100), expected, 1e-5 * expected);
    EXPECT_EQ(visc(xij, vij * real(-1), 1100, 1100), 0);  // separating
}
