// Brittle failure of pseudo-springs: the break functor at the threshold,
// irreversibility, damage, and the per-particle update on a small network.
#include "fracture/breakSprings.H"
#include "fracture/pseudoSpringNetwork.H"
#include "fracture/springFailure.H"
#include "fracture/springStrain.H"
#include "sphCore/hostExec.H"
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
    EXPECT_EQ(damageOfMask(0b0100u, 4), real(0.25));
    EXPECT_EQ(damageOfMask(0b0111u, 3), real(1));
    EXPECT_EQ(damageOfMask(0xFFFFFFFFu, 32), real(1));
    EXPECT_EQ(damageOfMask(0u, 26), real(0));
    EXPECT_EQ(damageOfMask(0u, 0), real(0));  // no springs
}

// Network of n particles with the identity slot map (slot = index)
struct SlotNetwork
{
    PseudoSpringNetwork net;
    std::vector<std::int32_t> slot, indexOfSlot, mask;
    explicit SlotNetwork(PseudoSpringNetwork n) : net(std::move(n))
    {
        const std::size_t count = net.particleCount();
        for (std::size_t i = 0; i < count; ++i) slot.push_back(std::int32_t(i));
        indexOfSlot = slot;
        mask.assign(count, 0);
    }
    SpringNetworkView view()
    {
        return {net.offsets.data(), net.partner.data(), slot.data(), indexOfSlot.data(), mask.data()};
    }
    bool broken(std::size_t i, int k) const { return (std::uint32_t(mask[i]) >> k) & 1u; }
};

// Two particles pulled apart step by step, then pushed back: both stored
// directions of the spring break in the first step with strain >= eps_f and
// stay broken; the third particle's springs are untouched.
TEST(BreakSprings, PairBreaksTogetherAndStaysBrokenOnCompression)
{
    const double dp = 2e-4;
    const std::size_t n = 3;
    std::vector<real> X = {0, real(dp), real(-dp), 0, 0, 0, 0, 0, 0};  // x components, then y, then z
    SlotNetwork s(buildPseudoSpringNetwork(n, X.data(), X.data() + n, X.data() + 2 * n, nullptr, 1.1 * dp));
    // springs: 0->1, 0->2 (particle 0), 1->0, 2->0
    ASSERT_EQ(s.net.springCount(), 4u);
    ASSERT_EQ(s.net.partner, (std::vector<std::int32_t>{1, 2, 0, 0}));
    std::vector<real> u(3 * n, 0), D(n, -1);
    const real epsF = real(0.01);
    const BreakSprings update{n, X.data(), u.data(), s.view(), s.mask.data(), D.data(), SpringFailure{epsF}};

    int brokeAt = -1;
    for (int step = 1; step <= 20; ++step)
    {
        u[1] = real(step * 0.001 * dp);  // particle 1 moves away along x: strain = step * 1e-3
        for (std::size_t i = 0; i < n; ++i) update(i);
        const real strain = springStrain(Vec3(X[1], 0, 0), Vec3(u[1], 0, 0), real(dp));
        if (brokeAt < 0 && s.broken(0, 0)) brokeAt = step;
        EXPECT_EQ(s.broken(0, 0), strain >= epsF || brokeAt > 0) << step;  // spring 0->1
        EXPECT_EQ(s.broken(1, 0), s.broken(0, 0));                         // spring 1->0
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
        EXPECT_TRUE(s.broken(0, 0));
        EXPECT_TRUE(s.broken(1, 0));
    }
    EXPECT_FALSE(s.broken(0, 1));  // 0->2
    EXPECT_FALSE(s.broken(2, 0));  // 2->0
}

// The particle-strain measure (fracture/springStrain.H): the normal strain of
// the mean tensor along the spring. Under eps_xx = e alone a spring along x
// sees e, one along y nothing, the diagonal of the xy plane e / 2; a shear
// eps_xy = g gives the diagonal g and the axes nothing.
TEST(SpringStrain, MeanNormalStrainOfTheParticlesTensors)
{
    const real e = real(1e-3), g = real(4e-4), tol = real(1e-9);
    const SymMat3 uniaxial(e, 0, 0, 0, 0, 0), shear(0, 0, 0, g, 0, 0), none(0, 0, 0, 0, 0, 0);
    EXPECT_NEAR(meanNormalStrain(uniaxial, uniaxial, Vec3(real(2e-4), 0, 0)), e, tol);
    EXPECT_NEAR(meanNormalStrain(uniaxial, uniaxial, Vec3(0, real(-2e-4), 0)), 0, tol);
    EXPECT_NEAR(meanNormalStrain(uniaxial, uniaxial, Vec3(real(1e-4), real(1e-4), 0)), e / 2, tol);
    EXPECT_NEAR(meanNormalStrain(uniaxial, none, Vec3(real(2e-4), 0, 0)), e / 2, tol);  // the mean of the two
    EXPECT_NEAR(meanNormalStrain(shear, shear, Vec3(real(1e-4), real(1e-4), 0)), g, tol);
    EXPECT_NEAR(meanNormalStrain(shear, shear, Vec3(0, 0, real(2e-4))), 0, tol);
}

// With strainTensor the pair breaks on the tensors, not on the displacements:
// both ends in the same update once the mean normal strain reaches eps_f,
// while u says the spring is unstretched; the spring across the load stays.
TEST(BreakSprings, ParticleStrainBreaksOnTheTensorsAlongTheSpring)
{
    const double dp = 2e-4;
    const std::size_t n = 3;
    std::vector<real> X = {0, real(dp), 0, 0, 0, real(dp), 0, 0, 0};  // 1 along x of 0, 2 along y
    SlotNetwork s(buildPseudoSpringNetwork(n, X.data(), X.data() + n, X.data() + 2 * n, nullptr, 1.1 * dp));
    ASSERT_EQ(s.net.partner, (std::vector<std::int32_t>{1, 2, 0, 0}));
    std::vector<real> u(3 * n, 0), D(n, -1), strain(6 * n, 0);
    const real epsF = real(5.09e-4);
    const BreakSprings update{n, X.data(), u.data(), s.view(), s.mask.data(), D.data(), SpringFailure{epsF},
                              MinimumImage{}, strain.data()};
    for (std::size_t i = 0; i < n; ++i) strain[i] = std::nextafter(epsF, real(0));  // eps_xx just below
    for (std::size_t i = 0; i < n; ++i) update(i);
    EXPECT_FALSE(s.broken(0, 0));
    for (std::size_t i = 0; i < n; ++i) strain[i] = epsF;  // at the threshold
    for (std::size_t i = 0; i < n; ++i) update(i);
    EXPECT_TRUE(s.broken(0, 0));   // 0->1, along x
    EXPECT_TRUE(s.broken(1, 0));   // 1->0
    EXPECT_FALSE(s.broken(0, 1));  // 0->2, along y: no normal strain
    EXPECT_FALSE(s.broken(2, 0));
    EXPECT_EQ(D[0], real(0.5));
    EXPECT_EQ(D[1], real(1));
}

// A spring whose partner left the domain (indexOfSlot -1) counts as broken.
TEST(BreakSprings, RemovedPartnerBreaksTheSpring)
{
    const double dp = 1e-3;
    const std::size_t n = 2;
    std::vector<real> X = {0, real(dp), 0, 0, 0, 0};
    SlotNetwork s(buildPseudoSpringNetwork(n, X.data(), X.data() + n, X.data() + 2 * n, nullptr, 1.5 * dp));
    std::vector<real> u(3 * n, 0), D(n, 0);
    s.indexOfSlot[1] = -1;
    const BreakSprings update{n, X.data(), u.data(), s.view(), s.mask.data(), D.data(), SpringFailure{real(0.01)}};
    update(0);
    EXPECT_TRUE(s.broken(0, 0));
    EXPECT_EQ(D[0], real(1));
}

// The 3x3x3 block of particles dp apart (index x + 3 y + 9 z) with springs
// to the 26 neighbours within 1.8 dp: a corner has 7, an edge middle 11, a
// face centre 17, the centre 26.
struct LatticeBlock
{
    static constexpr std::size_t side = 3, n = side * side * side;
    std::vector<real> X = lattice();
    SlotNetwork s{buildPseudoSpringNetwork(n, X.data(), X.data() + n, X.data() + 2 * n, nullptr, 1.8e-3)};
    std::vector<real> D = std::vector<real>(n);

    static std::vector<real> lattice()
    {
        std::vector<real> X(3 * n);
        for (std::size_t i = 0; i < n; ++i)
        {
            X[i] = real(1e-3 * double(i % side));
            X[n + i] = real(1e-3 * double(i / side % side));
            X[2 * n + i] = real(1e-3 * double(i / (side * side)));
        }
        return X;
    }
    int rankOf(std::size_t i, std::size_t j) const
    {
        for (std::int32_t k = s.net.offsets[i]; k < s.net.offsets[i + 1]; ++k)
            if (std::size_t(s.net.partner[std::size_t(k)]) == j) return int(k - s.net.offsets[i]);
        return -1;
    }
    void breakPair(std::size_t i, std::size_t j)
    {
        s.mask[i] |= std::int32_t(1u << rankOf(i, j));
        s.mask[j] |= std::int32_t(1u << rankOf(j, i));
    }
    DamageOfMasks damage() { return {s.view(), D.data()}; }
    DetachFragments detach() { return {s.view(), s.mask.data(), D.data()}; }
    void updateDamage()
    {
        for (std::size_t i = 0; i < n; ++i) damage()(i);
    }
    // every spring is broken at both ends or at neither
    bool symmetric() const
    {
        for (std::size_t i = 0; i < n; ++i)
            for (std::int32_t k = s.net.offsets[i]; k < s.net.offsets[i + 1]; ++k)
            {
                const std::size_t j = std::size_t(s.net.partner[std::size_t(k)]);
                if (s.broken(i, int(k - s.net.offsets[i])) != s.broken(j, rankOf(j, i))) return false;
            }
        return true;
    }
};

// The corner particle 0 has 7 springs. Once one of them breaks it is a
// fragment (6 < minIntactSprings): one DetachFragments pass breaks all its
// springs at both ends, and its partners' damage counts them; a particle that
// keeps 7 or more is left alone, and so is one that never had more.
TEST(DetachFragments, ParticleBelowTheMinimumLosesAllItsSpringsAtBothEnds)
{
    LatticeBlock b;
    auto& s = b.s;
    auto& D = b.D;
    const auto rankOf = [&](std::size_t i, std::size_t j) { return b.rankOf(i, j); };
    ASSERT_EQ(s.view().springCount(0), minIntactSprings);
    ASSERT_EQ(s.view().springCount(13), 26);  // the centre
    b.breakPair(0, 1);   // corner 0 keeps 6: a fragment
    b.breakPair(2, 5);   // corner 2 keeps 6 as well
    b.breakPair(4, 13);  // face centre 4 keeps 16: not a fragment
    b.updateDamage();
    for (std::size_t i = 0; i < b.n; ++i) b.detach()(i);
    b.updateDamage();
    EXPECT_TRUE(b.symmetric());

    EXPECT_EQ(D[0], real(1));
    EXPECT_EQ(D[2], real(1));
    for (std::size_t corner : {std::size_t(0), std::size_t(2)})
        for (std::int32_t k = s.net.offsets[corner]; k < s.net.offsets[corner + 1]; ++k)
        {
            const std::size_t j = std::size_t(s.net.partner[std::size_t(k)]);
            EXPECT_TRUE(s.broken(j, rankOf(j, corner))) << corner << "-" << j;
        }
    // particle 1 (an edge middle, 11 springs) lost those to both corners
    EXPECT_EQ(D[1], real(2) / real(11));
    // the face centre 4 (17 springs) lost those to the centre and to both
    // corners (1.41 dp away) and keeps 14; the centre lost 4 and both corners
    EXPECT_EQ(D[4], real(3) / real(17));
    EXPECT_EQ(D[13], real(3) / real(26));
    EXPECT_EQ(D[5], real(1) / real(11));  // (2,1,0): only its spring to corner 2

    // a particle that never had minIntactSprings springs is no fragment
    const std::vector<real>& X = b.X;
    const std::size_t n = b.n;
    SlotNetwork pair(buildPseudoSpringNetwork(2, X.data(), X.data() + n, X.data() + 2 * n, nullptr, 1.5e-3));
    std::vector<real> Dpair(2, 0);
    const DetachFragments detachPair{pair.view(), pair.mask.data(), Dpair.data()};
    detachPair(0);
    detachPair(1);
    EXPECT_FALSE(pair.broken(0, 0));
    EXPECT_FALSE(pair.broken(1, 0));
}

// A cascade: corner 0 loses one spring and detaches; the edge particle 1,
// left with 7 springs (4 broken before), then has 6 and detaches in the
// second round; corner 2 loses its spring to 1 and detaches in the third.
// detachFragments makes the rounds until no fragment keeps a spring.
TEST(DetachFragments, RoundsGoOnWhileAPartnerDropsBelowTheMinimum)
{
    LatticeBlock b;
    for (std::size_t j : {5, 11, 14, 12}) b.breakPair(1, j);  // particle 1 keeps 7 of its 11
    b.breakPair(0, 3);                                        // corner 0 keeps 6
    b.updateDamage();
    const auto over = [](auto particleUpdate) { return particleUpdate; };
    EXPECT_EQ(detachFragments<HostExec>(b.n, over, b.detach(), b.damage()), 3);
    EXPECT_EQ(detachFragments<HostExec>(b.n, over, b.detach(), b.damage()), 0);  // nothing left to do
    EXPECT_TRUE(b.symmetric());
    for (std::size_t i : {0, 1, 2}) EXPECT_EQ(b.D[i], real(1)) << i;
    // the others keep at least 7 springs
    EXPECT_EQ(b.D[3], real(2) / real(11));   // (0,1,0): to 0 (broken first) and 1
    EXPECT_EQ(b.D[5], real(2) / real(11));   // (2,1,0): to 1 (broken first) and 2
    EXPECT_EQ(b.D[4], real(3) / real(17));   // (1,1,0): to 0, 1 and 2
    EXPECT_EQ(b.D[12], real(2) / real(17));  // (0,1,1): to 1 (broken first) and 0
    EXPECT_EQ(b.D[13], real(3) / real(26));  // the centre: to 0, 1 and 2
}
