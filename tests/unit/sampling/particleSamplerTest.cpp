#include "sampling/particleSampler.H"
#include "sampling/samplerRegistry.H"
#include "sphCore/hostDevice.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <algorithm>

using namespace sph;
using namespace sph::test;

namespace
{
SampledState state(double t, const std::vector<Particle>& ps)
{
    SampledState s;
    s.time = t;
    s.path = "state@" + std::to_string(t);
    s.fields = makeFields(ps);
    s.meta = syntheticMetadata(t);
    return s;
}

std::unique_ptr<Sampler> sampler(const std::string& text)
{
    const Dictionary d = Dictionary::parseString(text, "probeHistoryDict");
    return newSampler("tip", d);
}

// 4 x 2 x 2 fluid column (body 0) and a 3 x 2 x 2 solid gate (body 1) at x = 0.1 .. 0.12
std::vector<Particle> initialParticles()
{
    std::vector<Particle> ps = lattice({0, 0, 0}, 4, 2, 2, 0.01, ParticleKind::fluid, 0, 0);
    const std::vector<Particle> gate = lattice({0.1, 0, 0}, 3, 2, 2, 0.01, ParticleKind::solid, 1, 100);
    ps.insert(ps.end(), gate.begin(), gate.end());
    return ps;
}
}

TEST(ParticleSampler, followsTheNearestParticleOfTheBodyById)
{
    std::vector<Particle> ps = initialParticles();
    auto s = sampler("type particle; body gate; position (0.121 0.011 0.002);");
    const SampledState s0 = state(0, ps);
    s->start(s0);
    // nearest gate particle: (0.12 0.01 0), lattice index (2,1,0) -> id 100 + 2*4 + 1*2 + 0
    const std::int64_t id = 110;
    EXPECT_EQ(dynamic_cast<ParticleSampler&>(*s).particleId(), id);

    // later state: sorted differently, the particle moved and has a velocity and pressure
    std::reverse(ps.begin(), ps.end());
    for (Particle& p : ps)
        if (p.id == id)
        {
            p.x = {0.125, 0.01, 0.03};
            p.v = {1, -2, 3};
            p.pressure = 250;
            p.density = 1002;
        }
        else
            p.x[2] += 0.5;  // everything else far away: must not matter
    const std::vector<double> row = s->sample(state(0.1, ps));
    const std::vector<std::string> cols = s->columns();
    ASSERT_EQ(cols.size(), 11u);
    ASSERT_EQ(row.size(), 11u);
    EXPECT_EQ(cols[3], "displacement_x");
    EXPECT_FLOAT_EQ(row[0], 0.125f);
    EXPECT_FLOAT_EQ(row[2], 0.03f);
    EXPECT_FLOAT_EQ(row[3], real(0.125) - real(0.12));
    EXPECT_FLOAT_EQ(row[4], 0.0f);
    EXPECT_FLOAT_EQ(row[5], real(0.03));
    EXPECT_EQ(row[6], 1);
    EXPECT_EQ(row[7], -2);
    EXPECT_EQ(row[8], 3);
    EXPECT_EQ(row[9], 250);
    EXPECT_EQ(row[10], 1002);
}

TEST(ParticleSampler, extraFieldsAreColumns)
{
    auto s = sampler("type particle; body gate; position (0.1 0 0); fields (displacement velocity id);");
    s->start(state(0, initialParticles()));
    const std::vector<std::string> cols = s->columns();
    ASSERT_EQ(cols.size(), 12u);
    EXPECT_EQ(cols.back(), "id");
    EXPECT_EQ(s->sample(state(0, initialParticles())).back(), 100);
}

TEST(ParticleSampler, withoutBodyTheBodyContainingThePointIsUsed)
{
    auto s = sampler("type particle; position (0.011 0.001 0.001);");
    s->start(state(0, initialParticles()));
    EXPECT_EQ(dynamic_cast<ParticleSampler&>(*s).particleId(), 4);  // fluid (1,0,0)
}

TEST(ParticleSampler, probeOutsideEveryBodyIsAnError)
{
    auto s = sampler("type particle;\nposition (0.5 0.5 0.5);");
    const std::string e = errorOf([&] { s->start(state(0, initialParticles())); });
    EXPECT_NE(e.find("outside every body"), std::string::npos) << e;
    EXPECT_NE(e.find("column: (0 0 0) - (0.03 0.01 0.01)"), std::string::npos) << e;
    EXPECT_NE(e.find("probeHistoryDict:2"), std::string::npos) << e;

    auto g = sampler("type particle; body gate; position (0.01 0 0);");  // inside the column, not the gate
    const std::string eg = errorOf([&] { g->start(state(0, initialParticles())); });
    EXPECT_NE(eg.find("outside body 'gate'"), std::string::npos) << eg;
}

TEST(ParticleSampler, unknownBodyListsTheBodies)
{
    auto s = sampler("type particle; body gat; position (0.1 0 0);");
    const std::string e = errorOf([&] { s->start(state(0, initialParticles())); });
    EXPECT_NE(e.find("unknown body 'gat' (did you mean 'gate'?)"), std::string::npos) << e;
    EXPECT_NE(e.find("column (fluid) gate (solid)"), std::string::npos) << e;
}

TEST(ParticleSampler, lostParticleIsAnError)
{
    auto s = sampler("type particle; body gate; position (0.1 0 0);");
    s->start(state(0, initialParticles()));
    std::vector<Particle> ps = initialParticles();
    ps.erase(ps.begin() + 16);  // id 100
    EXPECT_NE(errorOf([&] { s->sample(state(0.1, ps)); }).find("particle id 100 is not in state"), std::string::npos);
}
