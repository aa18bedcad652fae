#include "sampling/samplerRegistry.H"
#include "sampling/shepardInterpolation.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;
using namespace sph::test;

namespace
{
// 9^3 lattice of spacing dp = 0.01 from the origin, pressure = f(x)
struct LatticeCloud
{
    std::vector<double> x, y, z, volume, p;
    template <class F> explicit LatticeCloud(F f)
    {
        for (int i = 0; i < 9; ++i)
            for (int j = 0; j < 9; ++j)
                for (int k = 0; k < 9; ++k)
                {
                    x.push_back(i * 0.01);
                    y.push_back(j * 0.01);
                    z.push_back(k * 0.01);
                    volume.push_back(1e-6);
                    p.push_back(f(i * 0.01, j * 0.01, k * 0.01));
                }
    }
};

double pressureAt(const LatticeCloud& c, std::array<double, 3> at)
{
    return shepardInterpolate(at, c.x, c.y, c.z, c.volume, {&c.p}, 0.013).values[0];
}
}

TEST(ShepardInterpolation, exactForAConstant)
{
    const LatticeCloud c([](double, double, double) { return 1234.5; });
    for (std::array<double, 3> at : {std::array<double, 3>{0.04, 0.04, 0.04}, {0.0123, 0.0711, 0.003}, {0, 0, 0}})
        EXPECT_NEAR(pressureAt(c, at), 1234.5, 1e-9);
}

TEST(ShepardInterpolation, linearFieldInTheInterior)
{
    const auto f = [](double x, double y, double z) { return 1000 + 5000 * x - 2000 * y + 300 * z; };
    const LatticeCloud c(f);
    // at a node and at a cell centre the neighbours are symmetric: exact
    EXPECT_NEAR(pressureAt(c, {0.04, 0.04, 0.04}), f(0.04, 0.04, 0.04), 1e-9);
    EXPECT_NEAR(pressureAt(c, {0.035, 0.045, 0.035}), f(0.035, 0.045, 0.035), 1e-9);
    // elsewhere in the interior: close (error 0.05 Pa here, 0.1% of |grad p| dp = 50 Pa)
    EXPECT_NEAR(pressureAt(c, {0.0412, 0.0437, 0.0391}), f(0.0412, 0.0437, 0.0391), 0.1);
    // at the boundary Shepard is biased towards the interior (no exactness claim), but bounded by the data
    const double edge = pressureAt(c, {0, 0.04, 0.04});
    EXPECT_GT(edge, f(0, 0.04, 0.04));
    EXPECT_LT(edge, f(0.026, 0.04, 0.04));
}

TEST(ShepardInterpolation, nothingInRangeGivesNaN)
{
    const LatticeCloud c([](double, double, double) { return 1.0; });
    const ShepardSample s = shepardInterpolate({1, 1, 1}, c.x, c.y, c.z, c.volume, {&c.p}, 0.013);
    EXPECT_EQ(s.neighbours, 0u);
    EXPECT_TRUE(std::isnan(s.values[0]));
}

TEST(PointSampler, interpolatesFluidOnlyAndFlagsEmptyPoints)
{
    std::vector<Particle> ps = lattice({0, 0, 0}, 7, 7, 7, 0.01, ParticleKind::fluid, 0, 0);
    for (Particle& p : ps)
    {
        p.pressure = 100;
        p.v = {1, 2, 3};
        p.mass = 1e-3;
    }
    std::vector<Particle> wall = lattice({0, 0, -0.03}, 7, 7, 3, 0.01, ParticleKind::wall, 0, 1000);
    for (Particle& p : wall) p.pressure = 1e6;  // must not leak into the fluid value
    ps.insert(ps.end(), wall.begin(), wall.end());
    SampledState s;
    s.path = "mem";
    s.fields = makeFields(ps);
    s.meta = syntheticMetadata(0);

    auto in = newSampler("p1", Dictionary::parseString("type point; position (0.03 0.03 0.001);"));
    in->start(s);
    const std::vector<std::string> cols = in->columns();
    ASSERT_EQ(cols, (std::vector<std::string>{"pressure", "velocity_x", "velocity_y", "velocity_z", "density", "inRange", "neighbours"}));
    const std::vector<double> r = in->sample(s);
    EXPECT_NEAR(r[0], 100, 1e-4);
    EXPECT_NEAR(r[3], 3, 1e-6);
    EXPECT_NEAR(r[4], 1000, 1e-3);
    EXPECT_EQ(r[5], 1);
    EXPECT_GT(r[6], 0);

    auto out = newSampler("p2", Dictionary::parseString("type point; position (0.5 0.5 0.5); fields (pressure);"));
    out->start(s);
    const std::vector<double> o = out->sample(s);
    EXPECT_TRUE(std::isnan(o[0]));
    EXPECT_EQ(o[1], 0);
    EXPECT_EQ(o[2], 0);
}
