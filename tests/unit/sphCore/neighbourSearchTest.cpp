#include "neighbourSearchCheck.H"
#include "sphCore/hostExec.H"
#include <gtest/gtest.h>
#include <numeric>
#include <string>

using namespace sph;

namespace
{
void expectSame(const test::NeighbourResult& a, const test::NeighbourResult& b)
{
    ASSERT_EQ(a.count.size(), b.count.size());
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < a.count.size(); ++i)
        if (a.count[i] != b.count[i] || a.idSum[i] != b.idSum[i]) ++mismatches;
    EXPECT_EQ(mismatches, 0u);
}
}

TEST(NeighbourSearch, MatchesBruteForceOnRandomParticles)
{
    const double box = 1.0, radius = 0.07;
    const ParticleFields f = test::randomParticles(4000, box, 7);
    const auto brute = test::bruteForce(f, radius);
    const auto grid = test::gridSearch<HostExec>(f, box, radius);
    expectSame(brute, grid);
    // the search actually finds neighbours (about 4000 * 4/3 pi r^3 each)
    double mean = 0;
    for (auto c : brute.count) mean += double(c) / brute.count.size();
    EXPECT_GT(mean, 4.0);
}

TEST(NeighbourSearch, SmallerCellsFindTheSameNeighbours)
{
    // cells of edge radius / 2 and radius / 3 (cellsPerSupport 2 and 3),
    // particles outside the box included: the same neighbours as brute force
    const double box = 0.5, radius = 0.09;
    ParticleFields f = test::randomParticles(2000, box, 5);
    real* p = f.get<real>(fieldName::position);
    p[0] = real(-0.02);
    p[2 * 2000 + 3] = real(0.52);
    const auto brute = test::bruteForce(f, radius);
    for (int reach : {2, 3})
    {
        SCOPED_TRACE(reach);
        expectSame(brute, test::gridSearch<HostExec>(f, box, radius, reach));
    }
}

TEST(NeighbourSearch, ReachOutsideOneToThreeIsRefused)
{
    for (int reach : {0, 4})
        EXPECT_THROW(NeighbourGrid<HostExec>(Vec3(0, 0, 0), Vec3(1, 1, 1), real(0.1), reach), FatalError);
}

TEST(NeighbourSearch, CellsLargerThanRadiusAndClampedOutliers)
{
    // radius not dividing the box; particles outside the box are clamped into
    // the edge cells and must still find all their neighbours
    const double box = 0.5, radius = 0.09;
    ParticleFields f = test::randomParticles(1500, box, 11);
    real* p = f.get<real>(fieldName::position);
    p[0] = real(-0.03);       // x of particle 0 outside on the low side
    p[1500 + 1] = real(0.53); // y of particle 1 outside on the high side
    expectSame(test::bruteForce(f, radius), test::gridSearch<HostExec>(f, box, radius));
}

TEST(NeighbourSearch, PeriodicAxesSeeEveryImageWithinTheRadius)
{
    // a period of 2.2 radii: a pair may interact through two images of j at
    // once; y alone, then x and z, then all three, with each cell size
    const double box = 0.2, radius = 0.09;
    const ParticleFields f = test::randomParticles(1200, box, 13);
    const auto total = [](const test::NeighbourResult& r) {
        return std::accumulate(r.count.begin(), r.count.end(), std::int64_t(0));
    };
    const std::int64_t bounded = total(test::bruteForce(f, radius));
    for (unsigned periodic : {2u, 5u, 7u})
        for (int reach : {1, 2, 3})
        {
            SCOPED_TRACE("periodic mask " + std::to_string(periodic) + ", cells per support " + std::to_string(reach));
            const auto brute = test::bruteForce(f, radius, periodic, box);
            expectSame(brute, test::gridSearch<HostExec>(f, box, radius, reach, periodic));
            // without the images the counts are lower: the test sees them
            EXPECT_GT(total(brute), bounded);
        }
}

// The grid built with kinds sorts kind 1 first within each cell:
// forEachLeadingNeighbour finds exactly the neighbours of that kind, and
// forEachNeighbour still all of them (bounded and periodic, 1-3 cells per
// support). Kind 1 of three, so that a leading kind other than 0 is used.
TEST(NeighbourSearch, LeadingNeighboursAreThoseOfTheLeadingKind)
{
    const double box = 0.3, radius = 0.05;
    const ParticleFields f = test::randomParticles(2500, box, 17, 3);
    for (unsigned periodic : {0u, 5u})
        for (int reach : {1, 2, 3})
        {
            SCOPED_TRACE("periodic mask " + std::to_string(periodic) + ", cells per support " + std::to_string(reach));
            const auto leading = test::bruteForce(f, radius, periodic, box, 1);
            expectSame(leading, test::gridSearch<HostExec>(f, box, radius, reach, periodic, 1));
            const auto all = test::bruteForce(f, radius, periodic, box);
            expectSame(all, test::gridSearch<HostExec>(f, box, radius, reach, periodic));
            // about a third of the neighbours are leading: the two answers differ
            const auto sum = [](const test::NeighbourResult& r) {
                return std::accumulate(r.count.begin(), r.count.end(), std::int64_t(0));
            };
            EXPECT_GT(sum(leading), sum(all) / 4);
            EXPECT_LT(sum(leading), sum(all) / 2);
        }
}

// markLeadingCells: a cell is marked exactly when it holds a particle of the
// leading kind
TEST(NeighbourSearch, MarkLeadingCellsFindsTheCellsWithTheLeadingKind)
{
    const double box = 0.2, radius = 0.02;
    const ParticleFields f = test::randomParticles(400, box, 19, 4);
    const real* p = f.get<real>(fieldName::position);
    const std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    const std::size_t n = f.count();
    NeighbourGrid<HostExec> grid(Vec3(0, 0, 0), Vec3(real(box), real(box), real(box)), real(radius));
    grid.build(p, p + n, p + 2 * n, n, kind, std::int8_t(2));  // positions unsorted here: cells from p below
    std::vector<std::uint8_t> marks(grid.cellCount()), expected(grid.cellCount(), 0);
    grid.markLeadingCells(marks.data());
    for (std::size_t i = 0; i < n; ++i)
        if (kind[i] == 2) expected[grid.view().cellOf(p[i], p[n + i], p[2 * n + i])] = 1;
    const auto marked = std::accumulate(expected.begin(), expected.end(), std::size_t(0));
    EXPECT_GT(marked, 20u);
    EXPECT_LT(marked, grid.cellCount() / 2);
    EXPECT_EQ(marks, expected);
}

TEST(NeighbourSearch, AFullyPeriodicLatticeHasNoSurface)
{
    // 6^3 sites of spacing 1/6 in the unit box, periodic on all axes: every
    // site has the same neighbours as in an infinite lattice (radius 0.3: the
    // 6 + 12 + 8 sites at 1, sqrt 2, sqrt 3 spacings), none fewer at the faces
    const int m = 6;
    ParticleFields f(m * m * m);
    real* p = f.add<real>(fieldName::position, 3);
    std::int64_t* id = f.add<std::int64_t>(fieldName::id);
    const std::size_t n = f.count();
    for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b)
            for (int c = 0; c < m; ++c)
            {
                const std::size_t i = std::size_t((a * m + b) * m + c);
                p[i] = real((a + 0.5) / m); p[n + i] = real((b + 0.5) / m); p[2 * n + i] = real((c + 0.5) / m);
                id[i] = std::int64_t(i);
            }
    const auto grid = test::gridSearch<HostExec>(f, 1.0, 0.3, 2, 7u);
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(grid.count[i], 26) << "site " << i;
}

TEST(NeighbourSearch, APeriodNotAboveTheSupportIsRefused)
{
    EXPECT_THROW(NeighbourGrid<HostExec>(Vec3(0, 0, 0), Vec3(1, 0.1, 1), real(0.1), 2, 2u), FatalError);
    EXPECT_NO_THROW(NeighbourGrid<HostExec>(Vec3(0, 0, 0), Vec3(1, 0.11, 1), real(0.1), 2, 2u));
}

TEST(NeighbourSearch, ReorderKeepsEveryField)
{
    ParticleFields f = test::randomParticles(500, 1.0, 3);
    std::int32_t* tag = f.add<std::int32_t>("tag");
    std::int8_t* kind = f.add<std::int8_t>("kind");
    for (int i = 0; i < 500; ++i) { tag[i] = 3 * i; kind[i] = std::int8_t(i % 3); }
    DeviceFields<HostExec> d;
    d.upload(f);
    NeighbourGrid<HostExec> grid(Vec3(0, 0, 0), Vec3(1, 1, 1), real(0.1));
    d.reorder(grid.build(d.get<real>("position", 0), d.get<real>("position", 1), d.get<real>("position", 2), 500));
    ParticleFields back;
    d.download(back);
    const std::int64_t* id = back.get<std::int64_t>("id");
    const real* p = back.get<real>("position");
    const real* p0 = f.get<real>("position");
    for (int k = 0; k < 500; ++k)
    {
        const auto i = id[k];
        EXPECT_EQ(back.get<std::int32_t>("tag")[k], 3 * i);
        EXPECT_EQ(back.get<std::int8_t>("kind")[k], std::int8_t(i % 3));
        EXPECT_EQ(p[k], p0[i]);
        EXPECT_EQ(p[500 + k], p0[500 + i]);
        EXPECT_EQ(p[1000 + k], p0[1000 + i]);
    }
}

// the in-loop samplers' download: the fields named (and existing) only, each whole
TEST(DeviceFields, DownloadOfNamedFieldsCopiesThoseAlone)
{
    const ParticleFields f = test::randomParticles(200, 1.0, 5);
    DeviceFields<HostExec> d;
    d.upload(f);
    ParticleFields some;
    d.download(some, {"position", "noSuchField"});
    ASSERT_EQ(some.count(), 200u);
    ASSERT_EQ(some.fields().size(), 1u);
    EXPECT_TRUE(some.has("position"));
    EXPECT_EQ(some.field("position").bytes, f.field("position").bytes);
    ParticleFields all;
    d.download(all);
    EXPECT_TRUE(all.identical(f));
}

// NeighbourGrid::spreadCellMarks, which the solver uses to find the walls
// with water around them: for every particle, its cell's spread mark equals
// "some cell that forEachCellRowAround visits from it is marked", for each
// cells-per-support, bounded and periodic
TEST(NeighbourSearch, SpreadCellMarksMatchTheCellsWithinReach)
{
    const double box = 0.2, radius = 0.03;
    const ParticleFields f = test::randomParticles(3000, box, 21);
    const real* p = f.get<real>(fieldName::position);
    const std::size_t n = f.count();
    struct AnyMarked
    {
        const std::uint8_t* marks;
        bool found;
        void operator()(CellIndex first, CellIndex last, const Vec3&)
        {
            for (CellIndex c = first; c <= last; ++c) found = found || marks[c] != 0;
        }
    };
    for (unsigned periodic : {0u, 2u, 7u})
        for (int reach : {1, 2, 3})
        {
            SCOPED_TRACE("periodic mask " + std::to_string(periodic) + ", cells per support " + std::to_string(reach));
            NeighbourGrid<HostExec> grid(Vec3(0, 0, 0), Vec3(real(box), real(box), real(box)), real(radius), reach,
                                         periodic);
            grid.build(p, p + n, p + 2 * n, n);
            const std::size_t cells = grid.cellCount();
            std::vector<std::uint8_t> marks(cells), scratch(cells), spread(cells);
            // about one cell in a block of (2 reach + 1)^3 marked
            const std::size_t every = std::size_t((2 * reach + 1) * (2 * reach + 1) * (2 * reach + 1) + 2);
            for (std::size_t c = 0; c < cells; ++c) marks[c] = (c * 2654435761u) % every == 0;
            grid.spreadCellMarks(marks.data(), scratch.data(), spread.data());
            std::size_t near = 0, mismatches = 0;
            for (std::size_t i = 0; i < n; ++i)
            {
                AnyMarked any{marks.data(), false};
                forEachCellRowAround(grid.view(), p[i], p[n + i], p[2 * n + i], any);
                near += any.found;
                mismatches += any.found != (spread[grid.view().cellOf(p[i], p[n + i], p[2 * n + i])] != 0);
            }
            EXPECT_EQ(mismatches, 0u);
            // both answers occur, so the comparison can fail either way
            EXPECT_GT(near, n / 10);
            EXPECT_LT(near, n - n / 10);
        }
}
