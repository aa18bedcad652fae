#include "sampling/samplerRegistry.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;
using namespace sph::test;

namespace
{
// dp 0.01 (syntheticMetadata). A fluid layer of `rows` particle rows on a floor
// at z = 0: cells [0, 0.1]^2 x [0, rows dp], centres from (0.005 0.005 0.005),
// so its height is rows * dp; wall particles below the floor.
std::vector<Particle> layer(int rows)
{
    std::vector<Particle> ps = lattice({0.005, 0.005, 0.005}, 10, 10, rows, 0.01, ParticleKind::fluid, 0, 0);
    for (const Particle& p : lattice({0.005, 0.005, -0.025}, 10, 10, 3, 0.01, ParticleKind::wall, 0, 10000))
        ps.push_back(p);
    return ps;
}

void addFluid(std::vector<Particle>& ps, std::array<double, 3> x)
{
    Particle p;
    p.x = x;
    p.id = std::int64_t(ps.size()) + 20000;
    ps.push_back(p);
}

SampledState state(const std::vector<Particle>& ps)
{
    SampledState s;
    s.path = "mem";
    s.fields = makeFields(ps);
    s.meta = syntheticMetadata(0);
    return s;
}

// [height, wet, above] of the sampler `dict` on the state
std::vector<double> heightOf(const std::string& dict, const SampledState& s)
{
    auto sampler = newSampler("h", Dictionary::parseString("type height; " + dict));
    sampler->start(s);
    return sampler->sample(s);
}

constexpr double tol = 1e-6;  // positions are stored as float
}

TEST(HeightSampler, layerOfKnownDepth)
{
    const SampledState s = state(layer(5));
    auto sampler = newSampler("h", Dictionary::parseString("type height; position (0.045 0.045);"));
    sampler->start(s);
    EXPECT_EQ(sampler->columns(), (std::vector<std::string>{"height", "wet", "above"}));
    EXPECT_NE(sampler->description()[0].find("within 0.02 m of the line"), std::string::npos);
    const std::vector<double> r = sampler->sample(s);
    EXPECT_NEAR(r[0], 0.05, tol);
    EXPECT_EQ(r[1], 1);
    EXPECT_EQ(r[2], 0);
    // the line need not pass through particles, the wall below never counts
    EXPECT_NEAR(heightOf("position (0.05 0.0731); axis z;", s)[0], 0.05, tol);
}

TEST(HeightSampler, onlyTheColumnNearTheLineCounts)
{
    // a step: 5 rows for x < 0.05, 8 rows for x > 0.05
    std::vector<Particle> ps = layer(5);
    for (const Particle& p : lattice({0.055, 0.005, 0.055}, 5, 10, 3, 0.01, ParticleKind::fluid, 0, 30000))
        ps.push_back(p);
    const SampledState s = state(ps);
    EXPECT_NEAR(heightOf("position (0.02 0.05);", s)[0], 0.05, tol);
    EXPECT_NEAR(heightOf("position (0.08 0.05);", s)[0], 0.08, tol);
    // radius 0.0105: the column at x = 0.04 holds x = 0.035, 0.045 only, the one at 0.05 reaches the step
    EXPECT_NEAR(heightOf("position (0.04 0.05); radius 0.0105;", s)[0], 0.05, tol);
    EXPECT_NEAR(heightOf("position (0.05 0.05); radius 0.0105;", s)[0], 0.08, tol);
}

TEST(HeightSampler, neighboursOutsideTheColumnCount)
{
    // line at a cell corner, radius 0.0105: the column is a 2 x 2 stack; its top
    // particles have 2 column neighbours + 1 below + 2 outside the column
    // within radius: 5 >= 4, so the top row sets the height
    const SampledState s = state(layer(5));
    const std::vector<double> r = heightOf("position (0.05 0.05); radius 0.0105;", s);
    EXPECT_NEAR(r[0], 0.05, tol);
    EXPECT_EQ(r[2], 0);
}

TEST(HeightSampler, detachedDropletsAboveAreIgnored)
{
    std::vector<Particle> ps = layer(5);
    addFluid(ps, {0.045, 0.045, 0.2});   // a lone droplet on the line
    addFluid(ps, {0.045, 0.05, 0.12});   // a pair, 0.005 apart
    addFluid(ps, {0.05, 0.05, 0.12});
    addFluid(ps, {0.045, 0.045, 0.5});   // far off the line: not in the column at all
    addFluid(ps, {0.3, 0.3, 0.5});
    const SampledState s = state(ps);
    const std::vector<double> r = heightOf("position (0.045 0.045);", s);
    EXPECT_NEAR(r[0], 0.05, tol);
    EXPECT_EQ(r[1], 1);
    EXPECT_EQ(r[2], 4);  // the three droplets on the line and the one at 0.5 above it
    // minNeighbours 0 is the plain highest particle
    EXPECT_NEAR(heightOf("position (0.045 0.045); minNeighbours 0;", s)[0], 0.505, tol);
}

TEST(HeightSampler, aClusterWithEnoughNeighboursCounts)
{
    // 5 particles within 0.016 of each other at z = 0.12: each has 4 others within 2 dp
    std::vector<Particle> ps = layer(5);
    for (double x : {0.037, 0.041, 0.045, 0.049, 0.053}) addFluid(ps, {x, 0.045, 0.12});
    addFluid(ps, {0.045, 0.045, 0.2});
    const std::vector<double> r = heightOf("position (0.045 0.045);", state(ps));
    EXPECT_NEAR(r[0], 0.125, tol);
    EXPECT_EQ(r[2], 1);
}

TEST(HeightSampler, noFluidNearTheLineIsNaNAndFlagged)
{
    const SampledState s = state(layer(5));
    for (const char* d : {"position (0.5 0.5);", "position (0.045 0.045); phase solid;"})
    {
        const std::vector<double> r = heightOf(d, s);
        EXPECT_TRUE(std::isnan(r[0])) << d;
        EXPECT_EQ(r[1], 0) << d;
        EXPECT_EQ(r[2], 0) << d;
    }
    // fluid near the line but none qualifies (spray only): NaN, all of it counted as above
    std::vector<Particle> spray;
    addFluid(spray, {0.5, 0.5, 0.1});
    addFluid(spray, {0.5, 0.5, 0.3});
    const std::vector<double> r = heightOf("position (0.5 0.5);", state(spray));
    EXPECT_TRUE(std::isnan(r[0]));
    EXPECT_EQ(r[1], 0);
    EXPECT_EQ(r[2], 2);
}

TEST(HeightSampler, otherAxisAndAPointOnTheLine)
{
    // the layer of rows along y: 6 rows from y = 0, height along y 0.06
    const std::vector<Particle> ps = lattice({0.005, 0.005, 0.005}, 10, 6, 10, 0.01, ParticleKind::fluid, 0, 0);
    const SampledState s = state(ps);
    EXPECT_NEAR(heightOf("axis y; position (0.045 0.045);", s)[0], 0.06, tol);               // (x z)
    EXPECT_NEAR(heightOf("axis y; position (0.045 123 0.045);", s)[0], 0.06, tol);           // y ignored
    EXPECT_NEAR(heightOf("axis x; position (0.025 0.045);", s)[0], 0.1, tol);                // (y z)
}

TEST(HeightSampler, badKeywordsAreClearErrors)
{
    const auto error = [](const std::string& d) {
        return errorOf([&] { newSampler("h", Dictionary::parseString("type height; " + d)); });
    };
    EXPECT_NE(error("position (0 0); radious 0.1;").find("did you mean 'radius'"), std::string::npos);
    EXPECT_NE(error("position (0.1);").find("got 1 numbers"), std::string::npos);
    EXPECT_NE(error("position (0 0); axis w;").find("axis"), std::string::npos);
    EXPECT_NE(error("position (0 0); radius -1;").find("radius"), std::string::npos);
    EXPECT_NE(error("position (0 0); minNeighbours -1;").find("minNeighbours must be >= 0"), std::string::npos);
    EXPECT_NE(error("axis z;").find("position"), std::string::npos);
}
