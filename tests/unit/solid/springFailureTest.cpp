// Brittle failure of pseudo-springs: the break functor at the threshold,
// irreversibility, damage, and the per-particle update on a small network.
#include "fracture/breakSprings.H"
#include "fracture/pseudoSpringNetwork.H"
#include "fracture/springFailure.H"
#include <gtest/gtest.h>
#include <cmath>
#include <vector>

using namespace sph;

TEST(SpringFailure, BreaksExactlyAtTheFailureStrain)
{
    const real epsF = real(0.01);
    const SpringFailure fail{epsF};
    EXPECT_EQ(fail(1, std::nextafter(epsF, real(0))), 1);  // just below: intact
    EXPECT_EQ(fail(1, epsF), 0);                            // at the threshold: broken
    EXPECT_EQ(fail(1, real(-0.5)), 1);                      // compression never breaks
    EXPECT_EQ(fail(1, std::nan("")), 0);
}

TEST(SpringFailure, BrokenSpringNeverHeals)
{
    const SpringFailure fail{real(0.01)};
    std::uint8_t f = 1;
    for (real e : {real(0.005), real(0.0099), real(0.01), real(0.002), real(0), real(-0.02)}) f = fail(f, e);
    EXPECT_EQ(f, 0);
}

TEST(SpringFailure, DamageIsTheBrokenFraction)
{
    const std::uint8_t state[] = {1, 0, 1, 1, 0, 0, 0};
    EXPECT_EQ(damage(state, 0, 4), real(0.25));
    EXPECT_EQ(damage(state, 4, 7), real(1));
    EXPECT_EQ(damage(state, 2, 2), real(0));  // no springs
}

// Two particles pulled apart step by step, then pushed back: both stored
// directions of the spring break in the first step with strain >= eps_f and
// stay broken; the third particle's springs are untouched.
TEST(BreakSprings, PairBreaksTogetherAndStaysBrokenOnCompression)
{
    const double dp = 2e-4;
    const std::size_t n = 3;
    std::vector<real> X = {0, real(dp), real(-dp), 0, 0, 0, 0, 0, 0};  // x components, then y, then z
    const PseudoSpringNetwork net0 = buildPseudoSpringNetwork(n, X.data(), X.data() + n, X.data() + 2 * n, nullptr,
                                                              1.1 * dp);
    // springs: 0->1, 0->2 (particle 0), 1->0, 2->0
    ASSERT_EQ(net0.springCount(), 4u);
    ASSERT_EQ(net0.partner, (std::vector<std::int32_t>{1, 2, 0, 0}));
    PseudoSpringNetwork net = net0;
    std::vector<real> u(3 * n, 0), D(n, -1);
    const real epsF = real(0.01);
    const BreakSprings update{n, X.data(), u.data(), net.offsets.data(), net.partner.data(), net.restLength.data(),
                              net.state.data(), D.data(), SpringFailure{epsF}};

    int brokeAt = -1;
    for (int step = 1; step <= 20; ++step)
    {
        u[1] = real(step * 0.001 * dp);  // particle 1 moves away along x: strain = step * 1e-3
        for (std::size_t i = 0; i < n; ++i) update(i);
        const real strain = springStrain(Vec3(X[1], 0, 0), Vec3(u[1], 0, 0), net.restLength[2]);
        if (brokeAt < 0 && net.state[0] == 0) brokeAt = step;
        EXPECT_EQ(net.state[0] == 0, strain >= epsF || brokeAt > 0) << step;  // spring 0->1
        EXPECT_EQ(net.state[2], net.state[0]);                                // spring 1->0
    }
    EXPECT_GE(brokeAt, 9);
    EXPECT_LE(brokeAt, 11);
    EXPECT_EQ(D[1], real(1));
    EXPECT_EQ(D[0], real(0.5));
    EXPECT_EQ(D[2], real(0));

    for (int step = 20; step >= -20; --step)  // back through zero into compression
    {
        u[1] = real(step * 0.001 * dp);
        for (std::size_t i = 0; i < n; ++i) update(i);
        EXPECT_EQ(net.state[0], 0);
        EXPECT_EQ(net.state[2], 0);
    }
    EXPECT_EQ(net.state[1], 1);  // 0->2
    EXPECT_EQ(net.state[3], 1);  // 2->0
}
