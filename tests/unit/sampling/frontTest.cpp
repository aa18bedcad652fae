#include "sampling/frontPosition.H"
#include "sphCore/fatalError.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;

namespace
{
// 11 x 3 x 3 block of spacing dp from the origin (front at x = 10 dp) plus
// a single droplet at x = 0.2 and a pair at x = 0.15, 0.16: all ahead of it
struct Cloud
{
    std::vector<double> x, y, z;
    void add(double a, double b, double c) { x.push_back(a); y.push_back(b); z.push_back(c); }
};

Cloud blockWithDroplets(double dp)
{
    Cloud c;
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c.add(i * dp, j * dp, k * dp);
    c.add(0.2, 0.01, 0.01);
    c.add(0.15, 0.01, 0.01);
    c.add(0.16, 0.01, 0.01);
    return c;
}
}

TEST(FrontPosition, detachedDropletsAreIgnored)
{
    const double dp = 0.01;
    const Cloud c = blockWithDroplets(dp);
    FrontRule rule;
    rule.radius = 2 * dp;
    const FrontResult r = frontPosition(c.x, c.y, c.z, rule);
    ASSERT_TRUE(r.found);
    EXPECT_EQ(r.position, 10 * dp);
    EXPECT_EQ(r.beyond, 3u);
}

TEST(FrontPosition, minNeighboursZeroIsThePlainExtreme)
{
    const Cloud c = blockWithDroplets(0.01);
    FrontRule rule;
    rule.radius = 0.02;
    rule.minNeighbours = 0;
    const FrontResult r = frontPosition(c.x, c.y, c.z, rule);
    EXPECT_EQ(r.position, 0.2);
    EXPECT_EQ(r.beyond, 0u);
}

TEST(FrontPosition, aDropletWithEnoughNeighboursCounts)
{
    // the pair becomes a cluster of 5 (each has 4 others within 2 dp): it sets the front
    Cloud c = blockWithDroplets(0.01);
    for (double x : {0.148, 0.153, 0.158}) c.add(x, 0.01, 0.01);
    FrontRule rule;
    rule.radius = 0.02;
    const FrontResult r = frontPosition(c.x, c.y, c.z, rule);
    EXPECT_EQ(r.position, 0.16);
    EXPECT_EQ(r.beyond, 1u);  // the single droplet at 0.2
}

TEST(FrontPosition, minSideAndOtherAxis)
{
    Cloud c = blockWithDroplets(0.01);
    c.add(0.05, -0.3, 0.01);  // lone droplet below in y
    FrontRule rule;
    rule.axis = 1;
    rule.maximum = false;
    rule.radius = 0.02;
    const FrontResult r = frontPosition(c.x, c.y, c.z, rule);
    EXPECT_EQ(r.position, 0.0);
    EXPECT_EQ(r.beyond, 1u);
}

TEST(FrontPosition, nothingQualifies)
{
    FrontRule rule;
    rule.radius = 0.02;
    const FrontResult r = frontPosition({0.0, 1.0}, {0.0, 0.0}, {0.0, 0.0}, rule);
    EXPECT_FALSE(r.found);
    EXPECT_TRUE(std::isnan(r.position));
    EXPECT_EQ(r.beyond, 2u);
    rule.radius = 0;
    EXPECT_THROW(frontPosition({0.0}, {0.0}, {0.0}, rule), FatalError);
}
