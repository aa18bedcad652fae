#include "sampling/samplerRegistry.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>

using namespace sph;
using namespace sph::test;

TEST(BodySampler, centreOfMassBoxAndKineticEnergy)
{
    std::vector<Particle> ps(4);
    ps[0].x = {0, 0, 0};   ps[0].mass = 1; ps[0].body = 1; ps[0].v = {2, 0, 0};
    ps[1].x = {0.4, 0.2, -0.1}; ps[1].mass = 3; ps[1].body = 1; ps[1].v = {0, 1, 1};
    ps[2].x = {9, 9, 9};   ps[2].mass = 5; ps[2].body = 0; ps[2].v = {7, 7, 7};  // other body
    ps[3].x = {0.1, 0.4, 0.3}; ps[3].mass = 4; ps[3].body = 1;
    SampledState s;
    s.path = "mem";
    s.fields = makeFields(ps);
    s.meta = syntheticMetadata(0);
    auto b = newSampler("gate", Dictionary::parseString("type body; body gate;"));
    b->start(s);
    const std::vector<double> r = b->sample(s);
    ASSERT_EQ(r.size(), 11u);
    ASSERT_EQ(b->columns()[0], "centreOfMass_x");
    // centre: (1*0 + 3*0.4 + 4*0.1)/8, (3*0.2 + 4*0.4)/8, (-0.3 + 1.2)/8
    EXPECT_NEAR(r[0], 1.6 / 8, 1e-7);
    EXPECT_NEAR(r[1], 2.2 / 8, 1e-7);
    EXPECT_NEAR(r[2], 0.9 / 8, 1e-7);
    EXPECT_FLOAT_EQ(r[3], 0.0f);
    EXPECT_FLOAT_EQ(r[5], -0.1f);
    EXPECT_FLOAT_EQ(r[6], 0.4f);
    EXPECT_FLOAT_EQ(r[7], 0.4f);
    EXPECT_FLOAT_EQ(r[8], 0.3f);
    EXPECT_EQ(r[9], 0.5 * 1 * 4 + 0.5 * 3 * 2);  // kinetic energy
    EXPECT_EQ(r[10], 8);
}

TEST(BodySampler, misspelledKeywordSaysDidYouMean)
{
    const std::string e = errorOf([] { newSampler("gate", Dictionary::parseString("type body; bdy gate;", "dict")); });
    EXPECT_NE(e.find("'bdy'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'body'"), std::string::npos) << e;
    EXPECT_NE(e.find("dict:1"), std::string::npos) << e;
}
