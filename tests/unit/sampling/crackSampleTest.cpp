#include "sampling/crackSample.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace
{
CrackSampleReport run(const ScratchDirectory& dir, std::string* log = nullptr)
{
    CrackSampleOptions o;
    o.caseDir = dir.str();
    std::ostringstream os;
    CrackSampleReport r = runCrackSample(o, os);
    if (log) *log = os.str();
    return r;
}

std::vector<Particle> plate()
{
    std::vector<Particle> ps = lattice({0, 0, 0}, 2, 2, 1, 0.01, ParticleKind::solid, 1, 0);
    const std::vector<Particle> fluid = lattice({0, 0, 0.1}, 2, 1, 1, 0.01, ParticleKind::fluid, 0, 10);
    ps.insert(ps.end(), fluid.begin(), fluid.end());
    return ps;
}
}

TEST(CrackSample, statesWithoutFractureFieldsGiveANote)
{
    ScratchDirectory dir("crackSampleNone");
    writeTime(dir, 0, plate());
    writeFile(dir, "system/crackSampleDict", "damageThreshold 0;\n");
    std::string log;
    const CrackSampleReport r = run(dir, &log);
    EXPECT_TRUE(r.rows.empty());
    EXPECT_TRUE(r.dataFile.empty());
    EXPECT_NE(log.find("carry no fracture fields"), std::string::npos) << log;
}

TEST(CrackSample, countsDamagedSolidParticlesAndBrokenSpringsFromTheMask)
{
    ScratchDirectory dir("crackSampleDamage");
    ParticleFields f = makeFields(plate());
    real* d = f.add<real>(damageFieldName);
    std::int32_t* b = f.add<std::int32_t>(brokenSpringMaskFieldName);
    d[0] = real(0.5); d[1] = real(0.25); d[4] = real(1);  // particle 4 is fluid: not counted
    b[0] = std::int32_t(0x80000001u); b[1] = 0x10; b[2] = 0x4;  // 4 spring ends: 2 springs
    b[4] = 0xff;                                                // fluid: not counted
    writeTime(dir, 0.1, f, syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "damageThreshold 0.3;\n");
    const CrackSampleReport r = run(dir);
    ASSERT_EQ(r.rows.size(), 1u);
    const FractureSummary& s = r.rows[0].summary;
    EXPECT_EQ(s.solidParticles, 4u);
    EXPECT_EQ(s.damagedParticles, 1u);
    EXPECT_DOUBLE_EQ(s.damagedFraction, 0.25);
    EXPECT_DOUBLE_EQ(s.maxDamage, 0.5);
    EXPECT_DOUBLE_EQ(s.meanDamage, 0.75 / 4);
    EXPECT_EQ(s.brokenSprings, 2);
    EXPECT_EQ(r.dataFile, dir / "postProcessing/crackSample/0.1/crackSample.dat");
    EXPECT_FALSE(r.crackAnalysed);  // no crack sub-dictionary: the summary only
    EXPECT_TRUE(r.summaryFile.empty());
    EXPECT_EQ(readFile(r.dataFile).find("branches"), std::string::npos);
}

TEST(CrackSample, dictionaryErrors)
{
    ScratchDirectory dir("crackSampleErrors");
    writeTime(dir, 0, plate());
    EXPECT_NE(errorOf([&] { run(dir); }).find("cannot find"), std::string::npos);
    writeFile(dir, "system/crackSampleDict", "damageTreshold 0;\n");
    const std::string e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("did you mean 'damageThreshold'"), std::string::npos) << e;
}
