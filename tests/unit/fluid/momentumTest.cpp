// Momentum equation, paper eq. (6): pressure, viscous stress (eq. (3)) and
// artificial viscosity (eqs. (7)-(8)); velocity gradient first pass.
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
}

// i at (r,0,0), j at the origin, equal pressures: the force on i points away from j
TEST(Momentum, PressureForceHandCalculation)
{
    const double r = 0.01, m = 0.0022, pi = 3000, pj = 1000, rhoi = 1004, rhoj = 1001;
    const WendlandC2 W(h);
    const Vec3 xij(real(r), 0, 0);
    const Vec3 a = PressureForcePair()(real(pi), real(pj), real(rhoi), real(rhoj), real(m), W.gradient(xij));
    const double expected = -m * (pi / (rhoi * rhoi) + pj / (rhoj * rhoj)) * sph::test::wendlandDWdr(r, 0.013);
    EXPECT_GT(expected, 0);  // repulsive
    EXPECT_LT(relErr(a.x, expected), 10 * roundOff);
    EXPECT_EQ(a.y, real(0));
    EXPECT_EQ(a.z, real(0));
    // the full pair without viscosity gives the same
    const FluidMomentumPair inviscid{ArtificialViscosity(eos, h, 0, 0)};
    const Vec3 b = inviscid(xij, Vec3(-1, 0, 0), real(rhoi), real(rhoj), real(pi), real(pj), real(m), SymMat3(),
                            SymMat3(), W.gradient(xij));
    EXPECT_LT(relErr(b.x, expected), 10 * roundOff);
}

TEST(ArtificialViscosity, HandValueAndSign)
{
    const double r = 0.01, hh = 0.013, beta1 = 0.3, beta2 = 0.5, rhoi = 1005, rhoj = 995;
    const ArtificialViscosity av(eos, h, real(beta1), real(beta2));
    const Vec3 xij(real(r), 0, 0);
    // approaching: v_ij . x_ij < 0
    const double vx = -2.0;
    const double mu = hh * vx * r / (r * r + 0.01 * hh * hh);
    const double expected = (-beta1 * 20 * mu + beta2 * mu * mu) / (0.5 * (rhoi + rhoj));
    EXPECT_GT(expected, 0);
    EXPECT_LT(relErr(av(xij, Vec3(real(vx), 0, 0), real(rhoi), real(rhoj)), expected), 10 * roundOff);
    // separating: exactly zero
    EXPECT_EQ(av(xij, Vec3(real(2), 0, 0), real(rhoi), real(rhoj)), real(0));
    // perpendicular relative motion: v_ij . x_ij = 0 -> mu = 0 -> zero
    EXPECT_EQ(av(xij, Vec3(0, real(2), 0), real(rhoi), real(rhoj)), real(0));
    // local sound speed model averages c(rho_i) and c(rho_j)
    const ArtificialViscosity avLocal(eos, h, real(beta1), real(beta2), SoundSpeedModel::local);
    const double cbar = 0.5 * 20 * (std::pow(rhoi / 1000, 3) + std::pow(rhoj / 1000, 3));
    const double expectedLocal = (-beta1 * cbar * mu + beta2 * mu * mu) / (0.5 * (rhoi + rhoj));
    EXPECT_LT(relErr(avLocal(xij, Vec3(real(vx), 0, 0), real(rhoi), real(rhoj)), expectedLocal), 10 * roundOff);
}

TEST(ArtificialViscosity, ApproachingIsRepulsiveSeparatingIsFree)
{
    const WendlandC2 W(h);
    const FluidMomentumPair pair{ArtificialViscosity(eos, h, real(1), real(1))};
    const SymMat3 zero;
    const Vec3 xij(real(0.006), real(0.004), real(-0.003));
    const Vec3 gradW = W.gradient(xij);
    // zero pressure: only artificial viscosity acts
    const Vec3 approaching = pair(xij, xij * real(-50), 1000, 1000, 0, 0, real(0.002), zero, zero, gradW);
    EXPECT_GT(dot(approaching, xij), 0);  // pushes i away from j
    const Vec3 separating = pair(xij, xij * real(50), 1000, 1000, 0, 0, real(0.002), zero, zero, gradW);
    EXPECT_EQ(norm(separating), real(0));
}

// two particles in shear: v_j - v_i = (0, U, 0) for x_ij = (r, 0, 0)
TEST(Momentum, VelocityGradientAndViscousForceHandCalculation)
{
    const double r = 0.008, m = 0.002, rho = 1000, U = 0.7, muf = 0.05;
    const WendlandC2 W(h);
    const Vec3 xij(real(r), 0, 0);
    const Vec3 vij(0, real(-U), 0);
    const Mat3 l = VelocityGradientPair()(vij, real(rho), real(m), W.gradient(xij));
    const double dWdr = sph::test::wendlandDWdr(r, 0.013);
    // l^{ab} = (m/rho) (v_j - v_i)^a gradW^b: only l^{yx} = (m/rho) U dW/dr
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            if (a == 1 && b == 0) EXPECT_LT(relErr(l(a, b), m / rho * U * dWdr), 10 * roundOff);
            else EXPECT_EQ(l(a, b), real(0)) << a << b;
    const SymMat3 tau = viscousStress(l, real(muf));
    EXPECT_LT(relErr(tau(0, 1), muf * m / rho * U * dWdr), 10 * roundOff);
    EXPECT_EQ(tau(0, 1), tau(1, 0));
    EXPECT_EQ(tau(0, 0), real(0));
    // a_i = m (tau_i + tau_j)/rho^2 . gradW with tau_j = tau_i: y-component only
    const Vec3 a = ViscousForcePair()(tau, tau, real(rho), real(rho), real(m), W.gradient(xij));
    const double expected = m * 2 * (muf * m / rho * U * dWdr) / (rho * rho) * dWdr;
    EXPECT_LT(relErr(a.y, expected), 10 * roundOff);
    EXPECT_EQ(a.x, real(0));
    EXPECT_EQ(a.z, real(0));
    // unequal stresses and densities: m (tau_i/rho_i^2 + tau_j/rho_j^2) . gradW, tau_j = 3 tau_i
    const double rhoj = 1012;
    const Vec3 b = ViscousForcePair()(tau, tau * real(3), real(rho), real(rhoj), real(m), W.gradient(xij));
    const double tauyx = muf * m / rho * U * dWdr;
    EXPECT_LT(relErr(b.y, m * (tauyx / (rho * rho) + 3 * tauyx / (rhoj * rhoj)) * dWdr), 10 * roundOff);
}

// v = A x on a full lattice: l reproduces A
TEST(Momentum, VelocityGradientOfLinearFieldOnLattice)
{
    const real dp = real(0.01);
    const WendlandC2 W(real(1.3) * dp);
    const Mat3 A(1, 2, -1, real(0.5), -3, real(0.25), 2, 1, real(1.5));
    Mat3 l;
    const real rho = 1000, m = rho * dp * dp * dp;
    for (const Vec3& xj : sph::test::cubicLattice<real>(dp, 3))
        l += VelocityGradientPair()(-(A * xj), rho, m, W.gradient(-xj));  // i at the origin, v_i = 0
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) EXPECT_NEAR(l(a, b), A(a, b), 0.03 * std::abs(A(a, b)) + 1e-4) << a << b;
}

// Five random particles, all within each other's support: sum_i m_i a_i = 0 to
// round-off with pressure, viscous stress and artificial viscosity together; the
// central terms (pressure, artificial viscosity) also conserve angular momentum.
TEST(Momentum, PairForcesConserveMomentum)
{
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> u(-1, 1);
    const WendlandC2 W(h);
    const FluidMomentumPair full{ArtificialViscosity(eos, h, real(0.5), real(0.8))};
    for (int trial = 0; trial < 20; ++trial)
    {
        const int n = 5;
        Vec3 x[n], v[n];
        real rho[n], p[n], m[n];
        for (int i = 0; i < n; ++i)
        {
            x[i] = Vec3(real(0.01 * u(rng)), real(0.01 * u(rng)), real(0.01 * u(rng))) * real(0.6);
            v[i] = Vec3(real(u(rng)), real(u(rng)), real(u(rng)));
            rho[i] = real(1000 + 15 * u(rng));
            p[i] = eos.pressure(rho[i]);
            m[i] = real(0.002 * (1 + 0.3 * u(rng)));
        }
        SymMat3 tau[n];
        for (int i = 0; i < n; ++i)
        {
            Mat3 l;
            for (int j = 0; j < n; ++j)
                if (j != i) l += VelocityGradientPair()(v[i] - v[j], rho[j], m[j], W.gradient(x[i] - x[j]));
            tau[i] = viscousStress(l, real(0.05));
        }
        Vec3T<double> total, totalCentral, angular;
        double scale = 0, scaleAngular = 0;
        int approachingPairs = 0;
        for (int i = 0; i < n; ++i)
        {
            Vec3 ai, ci;
            for (int j = 0; j < n; ++j)
            {
                if (j == i) continue;
                const Vec3 xij = x[i] - x[j], vij = v[i] - v[j], gradW = W.gradient(xij);
                if (dot(xij, vij) < 0) ++approachingPairs;
                ai += full(xij, vij, rho[i], rho[j], p[i], p[j], m[j], tau[i], tau[j], gradW);
                ci += PressureForcePair()(p[i], p[j], rho[i], rho[j], m[j], gradW) -
                      gradW * (m[j] * full.artificialViscosity(xij, vij, rho[i], rho[j]));
            }
            const Vec3T<double> f(m[i] * ai.x, m[i] * ai.y, m[i] * ai.z);
            const Vec3T<double> fc(m[i] * ci.x, m[i] * ci.y, m[i] * ci.z);
            const Vec3T<double> xd(x[i].x, x[i].y, x[i].z);
            total += f;
            totalCentral += fc;
            angular += Vec3T<double>(xd.y * fc.z - xd.z * fc.y, xd.z * fc.x - xd.x * fc.z, xd.x * fc.y - xd.y * fc.x);
            scale += norm(f);
            scaleAngular += norm(xd) * norm(fc);
        }
        EXPECT_GT(approachingPairs, 0);
        EXPECT_LT(norm(total), 10 * roundOff * scale) << "trial " << trial;
        EXPECT_LT(norm(totalCentral), 10 * roundOff * scale) << "trial " << trial;
        EXPECT_LT(norm(angular), 10 * roundOff * scaleAngular) << "trial " << trial;
    }
}
