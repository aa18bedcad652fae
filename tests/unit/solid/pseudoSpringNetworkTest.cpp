// Pseudo-spring network builder: partner sets on a lattice, symmetry, groups,
// agreement with a brute-force search on random points, and reordering.
#include "fracture/pseudoSpringNetwork.H"
#include "solidTestLattice.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

using namespace sph;

namespace
{
const double dp = 2e-4;

PseudoSpringNetwork build(const test::Lattice& L, const std::int32_t* group = nullptr,
                          double radius = defaultSpringRadiusFactor * dp)
{
    return buildPseudoSpringNetwork(L.size(), L.x.data(), L.y.data(), L.z.data(), group, radius);
}

int springsOf(const PseudoSpringNetwork& n, std::size_t i) { return n.offsets[i + 1] - n.offsets[i]; }

std::set<std::pair<int, int>> pairsOf(const PseudoSpringNetwork& n)
{
    std::set<std::pair<int, int>> s;
    for (std::size_t i = 0; i < n.particleCount(); ++i)
        for (std::int32_t k = n.offsets[i]; k < n.offsets[i + 1]; ++k) s.emplace(int(i), n.partner[k]);
    return s;
}
}

TEST(PseudoSpringNetwork, LatticeParticlesGetThe3x3x3Block)
{
    // block at 0.1 m from the origin, as in the FP32 precision case
    const test::Lattice L = test::makeLattice(5, 5, 5, dp, 0, Vec3T<double>(0.1, 0.1, 0.1));
    const PseudoSpringNetwork n = build(L);
    auto id = [](int i, int j, int k) { return std::size_t((i * 5 + j) * 5 + k); };
    EXPECT_EQ(springsOf(n, id(2, 2, 2)), 26);  // interior
    EXPECT_EQ(springsOf(n, id(2, 2, 0)), 17);  // face
    EXPECT_EQ(springsOf(n, id(2, 0, 0)), 11);  // edge
    EXPECT_EQ(springsOf(n, id(0, 0, 0)), 7);   // corner
    // ordered pairs: sum over offsets d in {-1,0,1}^3 of prod_k (5 - |d_k|), minus d = 0
    EXPECT_EQ(n.springCount(), std::size_t(13 * 13 * 13 - 125));

    // symmetric, sorted partners, lengths of the three shells
    for (std::size_t i = 0; i < L.size(); ++i)
        for (std::int32_t k = n.offsets[i]; k < n.offsets[i + 1]; ++k)
        {
            if (k > n.offsets[i]) { EXPECT_LT(n.partner[k - 1], n.partner[k]); }
            const std::size_t j = std::size_t(n.partner[k]);
            const auto b = n.partner.begin();
            const auto it = std::find(b + n.offsets[j], b + n.offsets[j + 1], std::int32_t(i));
            ASSERT_NE(it, b + n.offsets[j + 1]);
            const double r = std::hypot(L.x[i] - L.x[j], L.y[i] - L.y[j], L.z[i] - L.z[j]) / dp;
            EXPECT_TRUE(std::fabs(r - 1) < 1e-3 || std::fabs(r - std::sqrt(2.0)) < 1e-3 ||
                        std::fabs(r - std::sqrt(3.0)) < 1e-3) << r;
        }
}

TEST(PseudoSpringNetwork, SpringsOnlyWithinOneGroup)
{
    const test::Lattice L = test::makeLattice(4, 3, 3, dp);
    std::vector<std::int32_t> group(L.size());
    for (std::size_t i = 0; i < L.size(); ++i) group[i] = L.x[i] < 1.5 * dp ? 0 : 1;  // two bodies side by side
    group[0] = -1;                                                                    // a fluid particle
    const PseudoSpringNetwork n = build(L, group.data());
    EXPECT_EQ(springsOf(n, 0), 0);
    for (std::size_t i = 0; i < L.size(); ++i)
        for (std::int32_t k = n.offsets[i]; k < n.offsets[i + 1]; ++k) EXPECT_EQ(group[n.partner[k]], group[i]);
    EXPECT_GT(n.springCount(), 0u);
}

TEST(PseudoSpringNetwork, CellGridFindsTheSamePairsAsBruteForce)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0, 12 * dp);
    test::Lattice L;
    for (int i = 0; i < 500; ++i)  // about 14 partners each: within the 32 of the mask
    {
        L.x.push_back(real(u(rng) - 0.3));  // negative coordinates too
        L.y.push_back(real(u(rng)));
        L.z.push_back(real(u(rng) * 0.5));
    }
    const double radius = 1.8 * dp;
    std::set<std::pair<int, int>> brute;
    for (std::size_t i = 0; i < L.size(); ++i)
        for (std::size_t j = 0; j < L.size(); ++j)
        {
            const real ex = L.x[i] - L.x[j], ey = L.y[i] - L.y[j], ez = L.z[i] - L.z[j];
            if (i != j && ex * ex + ey * ey + ez * ez <= real(radius * radius)) brute.emplace(int(i), int(j));
        }
    ASSERT_GT(brute.size(), 1000u);
    EXPECT_EQ(pairsOf(build(L, nullptr, radius)), brute);
}

TEST(PseudoSpringNetwork, RejectsMoreSpringsThanTheMaskHolds)
{
    // radius 2.3 dp on a lattice: 26 + 6 (2 dp) + 24 (sqrt(5) dp) partners for an interior particle
    const test::Lattice L = test::makeLattice(5, 5, 5, dp);
    EXPECT_THROW(build(L, nullptr, 2.3 * dp), FatalError);
    EXPECT_EQ(springsOf(build(L, nullptr, 2.1 * dp), std::size_t((2 * 5 + 2) * 5 + 2)), 32);  // exactly the mask
}

TEST(PseudoSpringNetwork, RejectsNonPositiveRadius)
{
    const test::Lattice L = test::makeLattice(2, 2, 2, dp);
    EXPECT_THROW(build(L, nullptr, 0.0), FatalError);
}

// A body that spans a period of 4 dp along y (cells of 2 dp there: the
// wrapped neighbour cells coincide) is joined across the seam: every particle
// gets the springs of an unbounded lattice along y, and each spring's nearest
// image is one of the three shells.
TEST(PseudoSpringNetwork, APeriodicAxisJoinsTheBodyAcrossTheSeam)
{
    const test::Lattice L = test::makeLattice(5, 4, 5, dp, 0, Vec3T<double>(0.1, 0.1 + 0.5 * dp, 0.1));
    MinimumImage image;
    image.period[1] = real(4 * dp);
    const PseudoSpringNetwork n = buildPseudoSpringNetwork(L.size(), L.x.data(), L.y.data(), L.z.data(), nullptr,
                                                           defaultSpringRadiusFactor * dp, image);
    auto id = [](int i, int j, int k) { return std::size_t((i * 4 + j) * 5 + k); };
    for (int j = 0; j < 4; ++j)
    {
        EXPECT_EQ(springsOf(n, id(2, j, 2)), 26) << "j = " << j;  // interior in x and z
        EXPECT_EQ(springsOf(n, id(2, j, 0)), 17) << "j = " << j;  // on the face z = 0
        EXPECT_EQ(springsOf(n, id(0, j, 0)), 11) << "j = " << j;  // on the edge x = z = 0
    }
    // ordered pairs: 13 offsets' worth along x and z (5 + 4 + 4), 3 x 4 along y, less d = 0
    EXPECT_EQ(n.springCount(), std::size_t(13 * 12 * 13 - 100));
    EXPECT_EQ(buildPseudoSpringNetwork(L.size(), L.x.data(), L.y.data(), L.z.data(), nullptr,
                                       defaultSpringRadiusFactor * dp).springCount(),
              std::size_t(13 * 10 * 13 - 100));  // without the period: 4 + 3 + 3 along y
    for (std::size_t i = 0; i < L.size(); ++i)
        for (std::int32_t k = n.offsets[i]; k < n.offsets[i + 1]; ++k)
        {
            const std::size_t j = std::size_t(n.partner[k]);
            const Vec3 e = image(Vec3(L.x[i] - L.x[j], L.y[i] - L.y[j], L.z[i] - L.z[j]));
            const double r = norm(e) / dp;
            EXPECT_TRUE(std::fabs(r - 1) < 1e-3 || std::fabs(r - std::sqrt(2.0)) < 1e-3 ||
                        std::fabs(r - std::sqrt(3.0)) < 1e-3) << r;
        }
}

// Random points periodic along x and z (periods 12 and 7 dp, whole and
// fractional numbers of cells): the pairs whose nearest image lies within the
// radius, as a brute-force search finds them.
TEST(PseudoSpringNetwork, PeriodicPairsAreThoseOfABruteForceSearchOverImages)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    MinimumImage image;
    image.period[0] = real(12 * dp);
    image.period[2] = real(7 * dp);
    test::Lattice L;
    for (int i = 0; i < 600; ++i)
    {
        L.x.push_back(real(12 * dp * u(rng) - 0.05));  // anywhere: the period is what counts
        L.y.push_back(real(10 * dp * u(rng)));
        L.z.push_back(real(7 * dp * u(rng) + 0.02));
    }
    const double radius = 1.8 * dp;
    std::set<std::pair<int, int>> brute;
    for (std::size_t i = 0; i < L.size(); ++i)
        for (std::size_t j = 0; j < L.size(); ++j)
        {
            const Vec3 e = image(Vec3(L.x[i] - L.x[j], L.y[i] - L.y[j], L.z[i] - L.z[j]));
            if (i != j && dot(e, e) <= real(radius * radius)) brute.emplace(int(i), int(j));
        }
    ASSERT_GT(brute.size(), 1000u);
    EXPECT_EQ(pairsOf(buildPseudoSpringNetwork(L.size(), L.x.data(), L.y.data(), L.z.data(), nullptr, radius, image)),
              brute);
}

TEST(PseudoSpringNetwork, APeriodNotAboveTwiceTheRadiusIsRefused)
{
    const test::Lattice L = test::makeLattice(3, 3, 3, dp);
    MinimumImage image;
    image.period[1] = real(3.5 * dp);
    EXPECT_THROW(buildPseudoSpringNetwork(L.size(), L.x.data(), L.y.data(), L.z.data(), nullptr, 1.8 * dp, image),
                 FatalError);
}
