#include "sampling/probeHistory.H"
#include "sampling/samplerRegistry.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace
{
// gate (solid, body 1): particles 0..3, reference x = 0, 1, 2, 3 (but moved
// by +10 in the state), fluidForce (1, -2, 0.5) * 2^i; particle 4 of the
// fluid column carries a force that must not count
SampledState wetGate(bool withReference = true, bool withForce = true)
{
    std::vector<Particle> ps(5);
    for (int i = 0; i < 4; ++i)
    {
        ps[std::size_t(i)].x = {10.0 + i, 0, 0};
        ps[std::size_t(i)].kind = ParticleKind::solid;
        ps[std::size_t(i)].body = 1;
    }
    ps[4].x = {1, 0, 0};
    SampledState s;
    s.timeName = "0.1";
    s.path = "mem/0.1/particles.h5";
    s.fields = makeFields(ps);
    s.meta = syntheticMetadata(0.1);
    if (withReference)
    {
        real* X = s.fields.add<real>(fieldName::referencePosition, 3);
        for (int i = 0; i < 5; ++i) X[i] = real(i < 4 ? i : 1);
    }
    if (withForce)
    {
        real* F = s.fields.add<real>(fieldName::fluidForce, 3);
        for (int i = 0; i < 5; ++i)
        {
            const double w = i < 4 ? double(1 << i) : 1000;
            F[i] = real(w);
            F[5 + i] = real(-2 * w);
            F[10 + i] = real(0.5 * w);
        }
    }
    return s;
}

// the case's initial state: blockParticles' fields only
SampledState initialState()
{
    SampledState s = wetGate(false, false);
    s.timeName = "0";
    s.path = "mem/0/particles.h5";
    return s;
}

std::vector<double> sampleOnce(const std::string& dict, const SampledState& s)
{
    auto f = newSampler("push", Dictionary::parseString(dict, "dict"));
    f->start(initialState());
    return f->sample(s);
}
}

TEST(ForceSampler, sumsTheFluidForceOverTheBody)
{
    const SampledState s = wetGate();
    auto f = newSampler("push", Dictionary::parseString("type force; body gate;"));
    f->start(initialState());
    EXPECT_EQ(f->columns(), std::vector<std::string>({"fluidForce_x", "fluidForce_y", "fluidForce_z", "particles"}));
    EXPECT_EQ(f->sample(s), std::vector<double>({15, -30, 7.5, 4}));
}

TEST(ForceSampler, initialStateWithoutTheFieldGivesNaN)
{
    auto f = newSampler("push", Dictionary::parseString("type force; body gate; zone { min (10 0 0); max (11 0 0); }"));
    f->start(initialState());
    const std::vector<double> r = f->sample(initialState());
    ASSERT_EQ(r.size(), 4u);
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(r[std::size_t(k)]));
    EXPECT_EQ(r[3], 2);  // positions 10 and 11: no referencePosition there
}

TEST(ForceSampler, zoneSelectsByReferencePosition)
{
    // reference x in [0.5, 2.5]: particles 1 and 2 (their positions, 11 and 12, are outside)
    const std::string zone = "type force; body gate; zone { min (0.5 -1 -1); max (2.5 1 1); }";
    EXPECT_EQ(sampleOnce(zone, wetGate()), std::vector<double>({6, -12, 3, 2}));
    // without referencePosition the zone tests the positions: x in [10.5, 12.5] is 11, 12 again
    EXPECT_EQ(sampleOnce("type force; body gate; zone { min (10.5 -1 -1); max (12.5 1 1); }", wetGate(false)),
              std::vector<double>({6, -12, 3, 2}));
    // the box is closed: reference x = 3 on its max face counts
    EXPECT_EQ(sampleOnce("type force; body gate; zone { min (3 0 0); max (3 0 0); }", wetGate()),
              std::vector<double>({8, -16, 4, 1}));
}

TEST(ForceSampler, errors)
{
    std::string e = errorOf([] { sampleOnce("type force; body gate;", wetGate(true, false)); });
    EXPECT_NE(e.find("has no field 'fluidForce'"), std::string::npos) << e;
    EXPECT_NE(e.find("only in scenes with water and a solid"), std::string::npos) << e;

    e = errorOf([] { sampleOnce("type force; body column;", wetGate()); });
    EXPECT_NE(e.find("body 'column' is a fluid body"), std::string::npos) << e;
    EXPECT_NE(e.find("dict:1"), std::string::npos) << e;

    e = errorOf([] { sampleOnce("type force; body gate; zone { min (5 0 0); max (6 1 1); }", wetGate()); });
    EXPECT_NE(e.find("selects no particle of body 'gate' (by referencePosition)"), std::string::npos) << e;

    e = errorOf([] { sampleOnce("type force; body gate; zone { min (1 0 0); max (0 1 1); }", wetGate()); });
    EXPECT_NE(e.find("must be >= its min"), std::string::npos) << e;

    e = errorOf([] { sampleOnce("type force; body gate; zone { min (0 0 0); mx (1 1 1); }", wetGate()); });
    EXPECT_NE(e.find("did you mean 'max'"), std::string::npos) << e;

    e = errorOf([] { sampleOnce("type forse; body gate;", wetGate()); });
    EXPECT_NE(e.find("did you mean 'force'"), std::string::npos) << e;
}

TEST(ForceSampler, probeHistoryRunsFromTheInitialStateWithoutTheField)
{
    ScratchDirectory dir("forceSamplerCase");
    const SampledState wet = wetGate();
    writeTime(dir, 0, initialState().fields, syntheticMetadata(0));
    writeTime(dir, 0.1, wet.fields, wet.meta);
    writeFile(dir, "system/probeHistoryDict", "samplers { push { type force; body gate; } }\n");
    ProbeHistoryOptions o;
    o.caseDir = dir.str();
    std::ostringstream log;
    const std::vector<SamplerReport> r = runProbeHistory(o, log);
    ASSERT_EQ(r.size(), 1u);
    ASSERT_EQ(r[0].series.rows.size(), 2u);
    EXPECT_TRUE(std::isnan(r[0].series.rows[0][0]));
    EXPECT_EQ(r[0].series.rows[0][3], 4);
    EXPECT_EQ(r[0].series.rows[1], std::vector<double>({15, -30, 7.5, 4}));
    EXPECT_EQ(r[0].dataFile, dir / "postProcessing/push/0/push.dat");
}
