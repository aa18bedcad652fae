// Corrected kernel gradient over the pseudo-spring partners (eq. 20) and the
// velocity gradient built from it (eqs. 17-19, 21-22): a linear velocity field
// v = G x + c is reproduced to round-off on an irregular particle set, at free
// surfaces (block faces, edges, corners) and at crack faces (broken springs).
#include "fracture/pseudoSpringNetwork.H"
#include "solid/kernelGradientCorrection.H"
#include "solid/velocityGradient.H"
#include "solidTestLattice.H"
#include "sphCore/wendlandKernel.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace sph;

namespace
{
const double dp = 0.01, h = 1.3 * dp;
const Mat3 G(0.3, -1.2, 0.5, 0.7, 0.1, -0.4, -0.9, 0.6, 0.25);  // velocity gradient dv^a/dx^b [1/s]
const Vec3 c0(0.2, -0.1, 0.05);

struct Solid
{
    test::Lattice X;
    PseudoSpringNetwork net;
    std::vector<std::uint8_t> f;  // interaction level f_ij per spring: 1 intact, 0 broken
    std::vector<real> rho, m;
    std::vector<Vec3> v;
};

Solid makeSolid(double jitter)
{
    Solid s;
    s.X = test::makeLattice(7, 7, 7, dp, jitter);
    s.net = buildPseudoSpringNetwork(s.X.size(), s.X.x.data(), s.X.y.data(), s.X.z.data(), nullptr,
                                     defaultSpringRadiusFactor * dp);
    s.f.assign(s.net.springCount(), 1);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.9, 1.1);
    for (std::size_t i = 0; i < s.X.size(); ++i)
    {
        s.rho.push_back(real(1100 * u(rng)));
        s.m.push_back(real(1100 * dp * dp * dp * u(rng)));
        s.v.push_back(G * s.X.at(i) + c0);
    }
    return s;
}

struct Gradients
{
    Mat3 A, B, l;
};

// eq. (20) then eq. (19) with f_ij What_ij, over the springs of particle i
Gradients velocityGradientOf(const Solid& s, std::size_t i, bool corrected = true)
{
    const WendlandC2 W{real(h)};
    Gradients g;
    const Vec3 xi = s.X.at(i);
    for (std::int32_t k = s.net.offsets[i]; k < s.net.offsets[i + 1]; ++k)
    {
        const std::size_t j = std::size_t(s.net.partner[k]);
        const Vec3 xij = xi - s.X.at(j);
        g.A += correctionMatrixTerm(real(s.f[k]), s.m[j], s.rho[j], xij, W.gradient(xij));
    }
    g.B = corrected ? KernelGradientCorrection{}.invert(g.A) : Mat3::identity();
    for (std::int32_t k = s.net.offsets[i]; k < s.net.offsets[i + 1]; ++k)
    {
        const std::size_t j = std::size_t(s.net.partner[k]);
        const Vec3 xij = xi - s.X.at(j);
        const Vec3 fWhat = correctedGradient(g.B, W.gradient(xij)) * real(s.f[k]);
        g.l += velocityGradientTerm(s.m[j], s.rho[j], s.v[i], s.v[j], fWhat);
    }
    return g;
}

double maxAbsDiff(const Mat3& a, const Mat3& b)
{
    double e = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) e = std::max(e, std::fabs(double(a(r, c)) - double(b(r, c))));
    return e;
}

// round-off of the sums (about 26 terms, a 3x3 inverse): |G| ~ 1
const double roundOff = 200 * std::numeric_limits<real>::epsilon();

bool isRegular(const Mat3& A) { return std::fabs(determinant(A)) > 1e-3 * std::pow(std::fabs(A(0, 0)), 3); }
}

TEST(CorrectedGradient, ReproducesLinearVelocityFieldOnIrregularParticles)
{
    const Solid s = makeSolid(0.15);
    double worst = 0;
    for (std::size_t i = 0; i < s.X.size(); ++i)  // interior, faces, edges and corners
    {
        const Gradients g = velocityGradientOf(s, i);
        ASSERT_TRUE(isRegular(g.A)) << "particle " << i;
        worst = std::max(worst, maxAbsDiff(g.l, G));
    }
    EXPECT_LT(worst, roundOff);
}

TEST(CorrectedGradient, StrainRateAndSpinAreTheSymmetricAndSkewParts)
{
    const Solid s = makeSolid(0.15);
    const Gradients g = velocityGradientOf(s, 3 * 49 + 3 * 7 + 3);
    const SymMat3 d = strainRate(g.l);
    const Mat3 w = spin(g.l);
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
        {
            EXPECT_NEAR(d(a, b), 0.5 * (G(a, b) + G(b, a)), roundOff);
            EXPECT_NEAR(w(a, b), 0.5 * (G(a, b) - G(b, a)), roundOff);
        }
}

TEST(CorrectedGradient, ReproducesLinearFieldAtFreeSurfaceWhereThePlainGradientFails)
{
    const Solid s = makeSolid(0.0);
    // the top face z = 6 dp: a half-space cut of the kernel support
    const std::size_t i = 3 * 49 + 3 * 7 + 6;
    EXPECT_EQ(s.net.offsets[i + 1] - s.net.offsets[i], 17);
    EXPECT_LT(maxAbsDiff(velocityGradientOf(s, i).l, G), roundOff);
    EXPECT_GT(maxAbsDiff(velocityGradientOf(s, i, false).l, G), 0.3);  // without eq. (20)
}

TEST(CorrectedGradient, ReproducesLinearFieldAtCrackFaces)
{
    Solid s = makeSolid(0.15);
    // a crack: break every spring that crosses the plane x = 3.5 dp
    int broken = 0;
    for (std::size_t i = 0; i < s.X.size(); ++i)
        for (std::int32_t k = s.net.offsets[i]; k < s.net.offsets[i + 1]; ++k)
        {
            const double xi = s.X.x[i], xj = s.X.x[std::size_t(s.net.partner[k])];
            if ((xi - 3.5 * dp) * (xj - 3.5 * dp) < 0)
            {
                s.f[k] = 0;
                ++broken;
            }
        }
    ASSERT_GT(broken, 0);
    double worst = 0;
    for (std::size_t i = 0; i < s.X.size(); ++i) worst = std::max(worst, maxAbsDiff(velocityGradientOf(s, i).l, G));
    EXPECT_LT(worst, roundOff);
}

TEST(CorrectedGradient, ParticleWithAllSpringsBrokenHasZeroGradient)
{
    Solid s = makeSolid(0.0);
    const std::size_t i = 3 * 49 + 3 * 7 + 3;
    for (std::int32_t k = s.net.offsets[i]; k < s.net.offsets[i + 1]; ++k) s.f[k] = 0;
    const Gradients g = velocityGradientOf(s, i);
    EXPECT_EQ(maxAbsDiff(g.B, Mat3::identity()), 0);  // identity fallback
    EXPECT_EQ(maxAbsDiff(g.l, Mat3()), 0);
}
