#include "sampling/crackSample.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace
{
CrackSampleReport run(const ScratchDirectory& dir, std::string* log = nullptr) { return crackSampleOf(dir, log); }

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

// Fragments of crackSample (sampling/fragments.H) on a 4x2x2 solid lattice
// (dp 0.01) whose spring masks are set by hand: the springs and their CSR
// ranks are found here by brute force (partners within 1.8 dp, by slot), not
// with the network builder the analysis uses.
namespace
{
constexpr double fragmentDp = 0.01;

struct Lattice
{
    std::vector<Particle> solid;                  // slot s = index in solid
    std::vector<std::vector<std::size_t>> partners;  // per slot, by slot, within radius
};

Lattice springLattice(double radiusFactor = 1.8)
{
    Lattice l;
    l.solid = lattice({0, 0, 0}, 4, 2, 2, fragmentDp, ParticleKind::solid, 1, 0);
    l.partners = partnersWithin(l.solid, radiusFactor * fragmentDp);
    return l;
}

using SpringRule = std::function<bool(const Lattice&, std::size_t s, std::size_t t)>;

// the lattice's state: fluid particles first, the solid ones in reverse slot
// order (the solver re-sorts particles), bit k of slot s set when broken(s, t_k)
ParticleFields fractureState(const Lattice& l, const SpringRule& broken, double shift = 0)
{
    std::vector<Particle> ps = lattice({0, 0, 0.1}, 3, 1, 1, fragmentDp, ParticleKind::fluid, 0, 100);
    for (auto p = l.solid.rbegin(); p != l.solid.rend(); ++p) ps.push_back(*p);
    for (Particle& p : ps)
        if (p.kind == ParticleKind::solid) p.x[0] += shift;  // the state's positions move; X does not
    ParticleFields f = makeFields(ps);
    const std::size_t n = ps.size(), solid0 = 3, m = l.solid.size();
    real* X = f.add<real>(fieldName::referencePosition, 3);
    std::int32_t* slot = f.add<std::int32_t>(fieldName::springSlot);
    std::int32_t* mask = f.add<std::int32_t>(fieldName::brokenSpringMask);
    f.add<real>(fieldName::damage);
    for (std::size_t i = 0; i < n; ++i)
    {
        slot[i] = i < solid0 ? -1 : std::int32_t(m - 1 - (i - solid0));
        for (int k = 0; k < 3; ++k) X[k * n + i] = real(ps[i].x[k] - (i < solid0 ? 0 : shift));
        mask[i] = 0;
        if (slot[i] < 0) continue;
        const std::size_t s = std::size_t(slot[i]);
        for (std::size_t k = 0; k < l.partners[s].size(); ++k)
            if (broken(l, s, l.partners[s][k])) mask[i] |= std::int32_t(1u << k);
    }
    return f;
}

int column(const Lattice& l, std::size_t s) { return int(std::lround(l.solid[s].x[0] / fragmentDp)); }
bool crossesCut(const Lattice& l, std::size_t s, std::size_t t) { return (column(l, s) <= 1) != (column(l, t) <= 1); }

// the last n words of the data line that starts with time (the last five:
// the fragment columns and crackArea, dp^2 = 1e-4 m^2 per broken
// nearest-neighbour spring)
std::vector<std::string> lastWords(const std::string& file, const std::string& time, std::size_t n)
{
    std::istringstream lines(readFile(file));
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(time + " ", 0) == 0)
        {
            std::istringstream is(line);
            std::vector<std::string> w;
            for (std::string x; is >> x;) w.push_back(x);
            return std::vector<std::string>(w.end() - std::ptrdiff_t(n), w.end());
        }
    return {};
}

std::string summaryValue(const std::string& file, const std::string& key)
{
    std::istringstream lines(readFile(file));
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(key + " ", 0) == 0) return line.substr(line.find_first_not_of(' ', key.size()));
    return "";
}
}

TEST(Fragments, aCutThroughThePlateDetachesTwoHalvesAtTheRightState)
{
    ScratchDirectory dir("fragmentsCut");
    const Lattice l = springLattice();
    const std::size_t corner = l.solid.size() - 1;  // (3, 1, 1): right half
    auto none = [](const Lattice&, std::size_t, std::size_t) { return false; };
    // every crossing spring broken but one: still one piece
    auto allButOne = [](const Lattice& l, std::size_t s, std::size_t t) {
        return crossesCut(l, s, t) && !(std::min(s, t) == 4 && std::max(s, t) == 8);  // (1,0,0)-(2,0,0)
    };
    // all crossing springs, marked at one end only (the lower slot for even s + t, else the higher)
    auto cut = [](const Lattice& l, std::size_t s, std::size_t t) {
        return crossesCut(l, s, t) && (((s + t) % 2 == 0) == (s < t));
    };
    auto cutAndCorner = [&](const Lattice& l, std::size_t s, std::size_t t) {
        return crossesCut(l, s, t) || s == corner || t == corner;
    };
    ASSERT_TRUE(crossesCut(l, 4, 8) && !allButOne(l, 4, 8));  // slot = 4 x + 2 y + z
    writeTime(dir, 0, makeFields(l.solid), syntheticMetadata(0));  // blockParticles' state: no fracture fields
    writeTime(dir, 0.1, fractureState(l, none, 0.002), syntheticMetadata(0.1));
    writeTime(dir, 0.2, fractureState(l, allButOne), syntheticMetadata(0.2));
    writeTime(dir, 0.3, fractureState(l, cut), syntheticMetadata(0.3));
    writeTime(dir, 0.4, fractureState(l, cutAndCorner), syntheticMetadata(0.4));
    writeFile(dir, "system/crackSampleDict", "fragments { }\n");
    std::string log;
    const CrackSampleReport r = run(dir, &log);
    ASSERT_EQ(r.rows.size(), 4u) << log;
    EXPECT_NEAR(r.springRadius, 1.8 * fragmentDp, 1e-12);  // no system/sphSchemes: the default
    const std::size_t expectedSprings = [&] {
        std::size_t ends = 0;
        for (const auto& p : l.partners) ends += p.size();
        return ends / 2;
    }();
    EXPECT_NE(log.find(std::to_string(expectedSprings) + " springs"), std::string::npos) << log;

    const auto sizes = [&](std::size_t row) { return r.rows[row].fragments->bodies.at(0).sizes; };
    for (std::size_t k = 0; k < 4; ++k)
    {
        ASSERT_TRUE(r.rows[k].fragments.has_value());
        ASSERT_EQ(r.rows[k].fragments->bodies.size(), 1u);  // gate, the only solid body
        EXPECT_EQ(r.rows[k].fragments->bodies[0].name, "gate");
    }
    EXPECT_EQ(sizes(0), std::vector<std::size_t>({16}));
    EXPECT_EQ(sizes(1), std::vector<std::size_t>({16}));
    EXPECT_EQ(sizes(2), std::vector<std::size_t>({8, 8}));
    EXPECT_EQ(sizes(3), std::vector<std::size_t>({8, 7}));
    EXPECT_EQ(r.rows[3].fragments->debris(), 1u);
    EXPECT_EQ(r.rows[3].fragments->largest(), 8u);
    EXPECT_EQ(r.rows[3].fragments->second(), 7u);

    EXPECT_EQ(lastWords(r.dataFile, "0.1", 5), std::vector<std::string>({"1", "0", "16", "0", "0"}));
    EXPECT_EQ(lastWords(r.dataFile, "0.3", 5), std::vector<std::string>({"2", "0", "8", "8", "0.0004"}));
    EXPECT_EQ(lastWords(r.dataFile, "0.4", 5), std::vector<std::string>({"2", "1", "8", "7", "0.0007"}));
    ASSERT_TRUE(r.detachment.has_value());
    EXPECT_EQ(r.detachment->timeName, "0.3");
    ASSERT_FALSE(r.summaryFile.empty());
    EXPECT_EQ(summaryValue(r.summaryFile, "detachmentTime"), "0.3");
    EXPECT_EQ(summaryValue(r.summaryFile, "detachmentBody"), "gate");
    EXPECT_EQ(summaryValue(r.summaryFile, "detachmentFragments"), "(8 8)");
    EXPECT_EQ(summaryValue(r.summaryFile, "finalFragments"), "2");
    EXPECT_EQ(summaryValue(r.summaryFile, "minFragmentParticles"), "2");
    EXPECT_EQ(summaryValue(r.summaryFile, "initiationTime"), "");  // no crack sub-dictionary
}

TEST(Fragments, intactPlateIsOneFragmentAndDetachmentIsNone)
{
    ScratchDirectory dir("fragmentsIntact");
    const Lattice l = springLattice();
    writeTime(dir, 0.1, fractureState(l, [](const Lattice&, std::size_t, std::size_t) { return false; }),
              syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "damageThreshold 0;\n");
    const CrackSampleReport r = run(dir);
    ASSERT_EQ(r.rows.size(), 1u);
    EXPECT_EQ(r.rows[0].fragments->fragments(), 1u);
    EXPECT_EQ(r.rows[0].fragments->largest(), 16u);
    EXPECT_EQ(r.rows[0].fragments->second(), 0u);
    EXPECT_FALSE(r.detachment.has_value());
    EXPECT_EQ(summaryValue(r.summaryFile, "detachmentTime"), "none");
    EXPECT_EQ(summaryValue(r.summaryFile, "detachmentFragments"), "none");
}

// the detachment against a reference time: signed, none without a detachment
TEST(Fragments, detachmentReferenceGivesTheSignedError)
{
    ScratchDirectory dir("fragmentsReference");
    const Lattice l = springLattice();
    auto none = [](const Lattice&, std::size_t, std::size_t) { return false; };
    writeTime(dir, 0.1, fractureState(l, none), syntheticMetadata(0.1));
    writeTime(dir, 0.2, fractureState(l, crossesCut), syntheticMetadata(0.2));
    writeFile(dir, "system/crackSampleDict", "fragments { detachmentReference 0.25; }\n");
    const CrackSampleReport early = run(dir);
    ASSERT_TRUE(early.detachment.has_value());
    EXPECT_EQ(summaryValue(early.summaryFile, "detachmentReference"), "0.25");
    EXPECT_NEAR(std::stod(summaryValue(early.summaryFile, "detachmentError")), -0.05, 1e-12);  // 0.2 - 0.25

    ScratchDirectory intact("fragmentsReferenceIntact");
    writeTime(intact, 0.1, fractureState(l, none), syntheticMetadata(0.1));
    writeFile(intact, "system/crackSampleDict", "fragments { detachmentReference 0.25; }\n");
    EXPECT_EQ(summaryValue(run(intact).summaryFile, "detachmentError"), "none");

    writeFile(intact, "system/crackSampleDict", "fragments { }\n");
    EXPECT_EQ(summaryValue(run(intact).summaryFile, "detachmentError"), "");  // no reference, no line
    writeFile(intact, "system/crackSampleDict", "fragments { detachmentReference -0.1; }\n");
    EXPECT_NE(errorOf([&] { run(intact); }).find("detachmentReference"), std::string::npos);
}

TEST(Fragments, minParticlesTurnsSmallPiecesIntoDebris)
{
    ScratchDirectory dir("fragmentsMin");
    const Lattice l = springLattice();
    // the column x = 3 (4 particles) cut off, and within it nothing else broken
    writeTime(dir, 0.1, fractureState(l, [](const Lattice& l, std::size_t s, std::size_t t) {
                  return (column(l, s) == 3) != (column(l, t) == 3);
              }), syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "fragments { minParticles 5; body gate; }\n");
    const CrackSampleReport r = run(dir);
    ASSERT_EQ(r.rows.size(), 1u);
    EXPECT_EQ(r.rows[0].fragments->bodies[0].sizes, std::vector<std::size_t>({12}));
    EXPECT_EQ(r.rows[0].fragments->debris(), 4u);
    EXPECT_FALSE(r.detachment.has_value());
    EXPECT_EQ(lastWords(r.dataFile, "0.1", 5), std::vector<std::string>({"1", "4", "12", "0", "0.0004"}));
}

TEST(Fragments, springRadiusComesFromSphSchemes)
{
    ScratchDirectory dir("fragmentsRadius");
    const Lattice l = springLattice(1.2);  // the first shell only: a face-connected lattice
    // springs across x = 1.5 dp broken: with face springs only the cut is clean
    writeTime(dir, 0.1, fractureState(l, crossesCut), syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "fragments { }\n");
    writeFile(dir, "system/sphSchemes", "#includeEtc \"caseDicts/sphSchemes.defaults\"\nsolid { springRadius 1.2; }\n");
    std::string log;
    const CrackSampleReport r = run(dir, &log);
    EXPECT_NEAR(r.springRadius, 1.2 * fragmentDp, 1e-12);
    EXPECT_NE(log.find(" 28 springs"), std::string::npos) << log;  // 3*2*2 + 4*1*2 + 4*2*1
    EXPECT_EQ(r.rows.at(0).fragments->bodies[0].sizes, std::vector<std::size_t>({8, 8}));

    writeFile(dir, "system/sphSchemes", "#includeEtc \"caseDicts/sphSchemes.defaults\"\n");
    SampledState s = readSampledState(dir.str(), 0.1, "0.1", {});
    EXPECT_NEAR(caseSpringRadius(s, dir.str()), 1.8 * fragmentDp, 1e-12);  // the etc defaults
    writeFile(dir, "system/sphSchemes", "solid { springRadius 3; }\n");
    EXPECT_NE(errorOf([&] { caseSpringRadius(s, dir.str()); }).find("[1, 2.5)"), std::string::npos);
    s.meta.attributes.erase("dp");  // dp from system/blockParticlesDict
    writeFile(dir, "system/sphSchemes", "solid { springRadius 1.5; }\n");
    writeFile(dir, "system/blockParticlesDict", "dp 0.02;\n");
    EXPECT_NEAR(caseSpringRadius(s, dir.str()), 1.5 * 0.02, 1e-12);
}

TEST(Fragments, statesWithoutSpringFieldsKeepMinusOneAndNoSummary)
{
    ScratchDirectory dir("fragmentsNoSlots");
    ParticleFields f = makeFields(springLattice().solid);
    f.add<std::int32_t>(brokenSpringMaskFieldName);
    writeTime(dir, 0.1, f, syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "damageThreshold 0;\n");
    const CrackSampleReport r = run(dir);
    ASSERT_EQ(r.rows.size(), 1u);
    EXPECT_FALSE(r.rows[0].fragments.has_value());
    EXPECT_FALSE(r.fragmentsCounted);
    EXPECT_TRUE(r.summaryFile.empty());
    EXPECT_EQ(lastWords(r.dataFile, "0.1", 5), std::vector<std::string>({"-1", "-1", "-1", "-1", "-1"}));
}

TEST(Fragments, dictionaryErrors)
{
    ScratchDirectory dir("fragmentsErrors");
    writeTime(dir, 0.1, fractureState(springLattice(), crossesCut), syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "fragments { minParticles 0; }\n");
    EXPECT_NE(errorOf([&] { run(dir); }).find("minParticles (particles of a fragment) must be >= 1"), std::string::npos);
    writeFile(dir, "system/crackSampleDict", "fragments { minParticle 2; }\n");
    EXPECT_NE(errorOf([&] { run(dir); }).find("did you mean 'minParticles'"), std::string::npos);
    writeFile(dir, "system/crackSampleDict", "fragments { body column; }\n");
    const std::string e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("body 'column' is a fluid body"), std::string::npos) << e;
}

TEST(Fragments, aSlotBeyondTheNetworkIsAnError)
{
    ScratchDirectory dir("fragmentsSlots");
    const Lattice l = springLattice();
    auto none = [](const Lattice&, std::size_t, std::size_t) { return false; };
    writeTime(dir, 0.1, fractureState(l, none), syntheticMetadata(0.1));
    ParticleFields later = fractureState(l, none);
    later.get<std::int32_t>(fieldName::springSlot)[3] = 99;
    writeTime(dir, 0.2, later, syntheticMetadata(0.2));
    writeFile(dir, "system/crackSampleDict", "fragments { }\n");
    const std::string e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("springSlot 99, beyond the 16 slots of the network built from"), std::string::npos) << e;
}
