// The solid-wall contact (solid/wallContact.H, sphSchemes solid {
// wallContact { type noPenetration; } }) on tests/regression/cases/
// fallingBlock: a soft 6 x 6 x 4 block (E = 0.1 MPa) dropped 0.02 m onto the
// floor of a tank without water, to 0.2 s (it lands at 0.064 s at 0.63 m/s).
//   - with the contact no particle of the block ever goes below the floor's
//     face (z = 0), and at 0.2 s the block rests on it: its lowest particles
//     at dp/2 above the face, where blockParticles puts solids next to walls
//     (measured, FP32, 2026-12-15: 0.0025 m), and its centre 0.02 m below its
//     start (measured 0.00999 m; start 0.03 m);
//   - without it (type none, the paper's framework) the block falls through
//     the floor and out of the domain.
#include "regressionCase.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

using namespace sph;
using namespace sph::regression;

namespace
{
constexpr double dp = 0.005;

struct BlockHeight
{
    std::size_t particles = 0;
    double lowest = std::numeric_limits<double>::infinity();
    double centre = 0;
};

BlockHeight blockHeight(const ParticleFields& f)
{
    const std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    const real* x = f.get<real>(fieldName::position);
    const std::size_t n = f.count();
    BlockHeight b;
    for (std::size_t i = 0; i < n; ++i)
        if (kind[i] == std::int8_t(ParticleKind::solid))
        {
            ++b.particles;
            b.lowest = std::min(b.lowest, double(x[2 * n + i]));
            b.centre += x[2 * n + i];
        }
    if (b.particles) b.centre /= double(b.particles);
    return b;
}

std::string solvedFallingBlock(const std::string& contactType)
{
    return solvedTestCase("fallingBlock", "fallingBlock-" + contactType,
                          {{"system/sphSchemes", "solid/wallContact/type", contactType}});
}
}

TEST(WallContact, FallingBlockLandsOnTheFloorAndRests)
{
    const std::string c = solvedFallingBlock("noPenetration");
    const BlockHeight start = blockHeight(readState(c + "/0/particles.h5"));
    ASSERT_EQ(start.particles, 144u);
    BlockHeight b;
    double lowestEver = start.lowest;
    for (const auto& [t, name] : listTimes(c))
    {
        b = blockHeight(readState(stateFilePath(c, name)));
        ASSERT_EQ(b.particles, 144u) << "solid particles were removed by t = " << t;
        lowestEver = std::min(lowestEver, b.lowest);
    }
    std::printf("at 0.2 s: lowest particle %.5f m, centre %.5f m (start %.5f m); lowest ever %.5f m\n", b.lowest,
                b.centre, start.centre, lowestEver);
    EXPECT_GT(lowestEver, 0.0);  // never into the floor
    EXPECT_NEAR(b.lowest, 0.5 * dp, 0.1 * dp);
    EXPECT_NEAR(b.centre, start.centre - 0.02, 0.1 * dp);
    std::filesystem::remove_all(c);
}

TEST(WallContact, WithoutItTheBlockFallsThroughTheFloor)
{
    const std::string c = solvedFallingBlock("none");
    const BlockHeight end = blockHeight(readState(latestStatePath(c)));
    std::printf("at 0.2 s: %zu of 144 block particles left, lowest %.5f m\n", end.particles, end.lowest);
    EXPECT_TRUE(end.particles == 0 || end.lowest < 0);
    std::filesystem::remove_all(c);
}
