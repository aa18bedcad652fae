// The crack-tip analysis (crackTips.H) on synthetic plates of dp = 0.25
// (every position, mean and length is a binary fraction, so exact), and
// crackSample's crack output on written states of such plates.
#include "sampling/crackSample.H"
#include "sampling/crackTips.H"
#include "syntheticCase.H"
#include <gtest/gtest.h>
#include <cmath>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace
{
constexpr double dp = 0.25;
// the notch tip; the plate is x 0..9.75, y 0..5.75, z 0 and 0.25 (two layers)
constexpr double notchX = 2, notchY = 3, zMid = 0.125;

std::vector<Particle> plateParticles()
{
    std::vector<Particle> ps = lattice({0, 0, 0}, 40, 24, 2, dp, ParticleKind::solid, 1, 0);
    // fluid on the crack line ahead of the plate: damage there must not count
    const std::vector<Particle> fluid = lattice({6, notchY, 0}, 4, 1, 1, dp, ParticleKind::fluid, 0, 10000);
    ps.insert(ps.end(), fluid.begin(), fluid.end());
    return ps;
}

// damaged: a straight crack of `rows` rows centred on notchY from the notch to s = length
std::function<double(const Particle&)> straight(double length, int rows = 1)
{
    return [=](const Particle& p) {
        const double s = p.x[0] - notchX;
        if (p.kind == ParticleKind::fluid) return 1.0;
        return s >= 0 && s <= length && std::fabs(p.x[1] - notchY) <= (rows - 1) / 2.0 * dp ? 1.0 : 0.0;
    };
}

// damaged: a Y, a stem to s = 1.25 and two 45 degree arms y = notchY +- (s - 1.25) to s = length
std::function<double(const Particle&)> yShaped(double length)
{
    return [=](const Particle& p) {
        const double s = p.x[0] - notchX, dy = std::fabs(p.x[1] - notchY);
        if (p.kind == ParticleKind::fluid || s < 0 || s > length) return 0.0;
        return (s <= 1.25 ? dy == 0 : dy == s - 1.25) ? 0.5 : 0.0;
    };
}

std::array<double, 3> point(double x, double y, double z) { return {x, y, z}; }

CrackTipSettings plateSettings()
{
    CrackTipSettings s;
    s.origin = {notchX, notchY, zMid};
    s.direction = {1, 0, 0};
    s.branchAxis = {0, 1, 0};
    return s;
}

CrackTipState analyse(const std::function<double(const Particle&)>& damage)
{
    return analyseCrackTips(withDamage(plateParticles(), damage), plateSettings(), dp);
}

const char* crackDict = "damageThreshold 0;\n"
                        "crack\n{\n    body gate;\n    origin (2 3 0.125);\n    direction (2 0 0);\n"
                        "    branchAxis (0 1 0);\n    rayleighSpeed 2120;\n}\n";

StateMetadata plateMetadata(double t)
{
    StateMetadata m = syntheticMetadata(t);
    m.attributes["dp"] = "0.25";
    return m;
}

CrackSampleReport run(const ScratchDirectory& dir, bool plot = false, std::string* log = nullptr)
{
    CrackSampleOptions o;
    o.caseDir = dir.str();
    o.plot = plot;
    std::ostringstream os;
    CrackSampleReport r = runCrackSample(o, os);
    if (log) *log = os.str();
    return r;
}
}

TEST(CrackTips, straightCrackIsOneBranchWithItsTipAtTheFarthestDamagedParticle)
{
    const CrackTipState c = analyse(straight(2.5));
    EXPECT_TRUE(c.initiated);
    EXPECT_EQ(c.damagedAhead, 11u * 2u);  // s = 0 .. 2.5, two layers; the damaged fluid is not counted
    EXPECT_EQ(c.branches, 1);
    ASSERT_EQ(c.tips.size(), 1u);
    EXPECT_EQ(c.leadingTip().position, point(notchX + 2.5, notchY, zMid));
    EXPECT_EQ(c.crackLength(), 2.5);
    EXPECT_EQ(c.damagedLength, 2.5);
    // slices of 2 dp from s = -dp: the last, [2.25, 2.75), holds s = 2.25 and 2.5 of both layers
    ASSERT_FALSE(c.slices.empty());
    EXPECT_EQ(c.slices.back().sBegin, 2.25);
    ASSERT_EQ(c.slices.back().clusters.size(), 1u);
    EXPECT_EQ(c.slices.back().clusters[0].particles, 4u);
}

TEST(CrackTips, wideStraightCrackIsNotBranched)
{
    const CrackTipState c = analyse(straight(2.5, 7));  // 7 rows: 1.5 wide, twice the gap
    EXPECT_EQ(c.branches, 1);
    ASSERT_EQ(c.tips.size(), 1u);
    EXPECT_EQ(c.leadingTip().position, point(notchX + 2.5, notchY, zMid));
}

TEST(CrackTips, yShapedCrackHasTwoBranchesAndTwoTips)
{
    const CrackTipState c = analyse(yShaped(3.75));
    EXPECT_EQ(c.branches, 2);
    ASSERT_EQ(c.tips.size(), 2u);
    EXPECT_EQ(c.tips[0].position, point(notchX + 3.75, notchY - 2.5, zMid));
    EXPECT_EQ(c.tips[1].position, point(notchX + 3.75, notchY + 2.5, zMid));
    EXPECT_EQ(c.crackLength(), 3.75);
}

TEST(CrackTips, armsCloserThanTheGapAreOneBranch)
{
    CrackTipSettings s = plateSettings();
    s.gap = 11;  // 11 dp = 2.75: more than the arms of yShaped(2.5) ever separate (2 * (2.5 - 1.25) = 2.5)
    const CrackTipState c = analyseCrackTips(withDamage(plateParticles(), yShaped(2.5)), s, dp);
    EXPECT_EQ(c.branches, 1);
}

TEST(CrackTips, isolatedDamagedParticlesAreNoiseAndFarDamageIsNoInitiation)
{
    // one damaged column of two layers far ahead, and one single particle ahead of it
    const CrackTipState c = analyse([](const Particle& p) {
        if (p.kind != ParticleKind::solid) return 0.0;
        const bool column = p.x[0] == notchX + 2 && p.x[1] == notchY;
        const bool single = p.x[0] == notchX + 4 && p.x[1] == notchY && p.x[2] == 0;
        return column || single ? 1.0 : 0.0;
    });
    EXPECT_FALSE(c.initiated);  // 2 = 8 dp from the notch
    EXPECT_EQ(c.damagedAhead, 3u);
    ASSERT_EQ(c.tips.size(), 1u);
    EXPECT_EQ(c.crackLength(), 2.0);  // the single particle (a cluster of 1 < minParticles) is dropped
}

TEST(CrackTips, noDamageMeansNoTipAndNoInitiation)
{
    const CrackTipState c = analyse([](const Particle&) { return 0.0; });
    EXPECT_FALSE(c.initiated);
    EXPECT_FALSE(c.hasTip());
    EXPECT_EQ(c.branches, 0);
    EXPECT_EQ(c.crackLength(), 0.0);
    CrackHistory h;
    h.add(1, c);
    h.add(2, c);
    EXPECT_FALSE(h.initiationTime());
    EXPECT_FALSE(h.branchingTime());
    EXPECT_FALSE(h.maxTipSpeed());
    EXPECT_FALSE(h.entries()[1].hasSpeed);
}

TEST(CrackHistory, tipSpeedIsTheTipDisplacementOverTheTimeStep)
{
    CrackTipState a, b;
    a.tips = {{{1, 2, 3}, 0}};
    b.tips = {{{4, 6, 3}, 0}, {{1, 2, 3.5}, 0}};  // leading (4 6 3) is 5 from a's tip
    CrackHistory h;
    EXPECT_FALSE(h.add(0.5, a).hasSpeed);
    const CrackHistoryEntry& e = h.add(0.75, b);
    ASSERT_TRUE(e.hasSpeed);
    EXPECT_EQ(e.tipSpeed, 5 / 0.25);
    EXPECT_EQ(*h.maxTipSpeed(), 20.0);
    EXPECT_EQ(*h.maxTipSpeedTime(), 0.75);
    EXPECT_NE(errorOf([&] { h.add(0.75, b); }).find("does not follow"), std::string::npos);
}

TEST(CrackHistory, branchingMustPersistToTheNextState)
{
    CrackHistory h;
    for (int branches : {1, 2, 1, 2, 2, 1})
    {
        CrackTipState s;
        s.branches = branches;
        h.add(double(h.entries().size()), s);
    }
    EXPECT_EQ(*h.branchingTime(), 3.0);  // the 2 at t = 1 is followed by 1
    CrackHistory last;
    CrackTipState two;
    two.branches = 2;
    last.add(1, CrackTipState{});
    last.add(2, two);
    EXPECT_EQ(*last.branchingTime(), 2.0);  // the last state: nothing follows
}

TEST(CrackSampleCrack, seriesGivesInitiationBranchingLengthAndSpeed)
{
    ScratchDirectory dir("crackSampleY");
    const std::vector<Particle> ps = plateParticles();
    writeTime(dir, 0, withDamage(ps, [](const Particle&) { return 0.0; }), plateMetadata(0));
    writeTime(dir, 1e-5, withDamage(ps, straight(1.25)), plateMetadata(1e-5));
    writeTime(dir, 2e-5, withDamage(ps, yShaped(2.75)), plateMetadata(2e-5));
    writeTime(dir, 3e-5, withDamage(ps, yShaped(3.75)), plateMetadata(3e-5));
    writeFile(dir, "system/crackSampleDict", crackDict);
    std::string log;
    const CrackSampleReport r = run(dir, false, &log);
    ASSERT_TRUE(r.crackAnalysed);
    ASSERT_EQ(r.crack.entries().size(), 4u);
    std::vector<int> branches;
    for (const CrackHistoryEntry& e : r.crack.entries()) branches.push_back(e.state.branches);
    EXPECT_EQ(branches, (std::vector<int>{0, 1, 2, 2}));
    EXPECT_EQ(*r.crack.initiationTime(), 1e-5);
    EXPECT_EQ(*r.crack.branchingTime(), 2e-5);
    EXPECT_EQ(r.crack.finalCrackLength(), 3.75);
    // leading tips: (3.25 3) at 1e-5, (4.75 1.5) at 2e-5, (5.75 0.5) at 3e-5
    const auto& e = r.crack.entries();
    EXPECT_FALSE(e[1].hasSpeed);
    EXPECT_EQ(e[2].tipSpeed, std::hypot(1.5, 1.5) / (2e-5 - 1e-5));
    EXPECT_EQ(e[3].tipSpeed, std::hypot(1.0, 1.0) / (3e-5 - 2e-5));
    EXPECT_EQ(*r.crack.maxTipSpeed(), e[2].tipSpeed);

    EXPECT_EQ(r.summaryFile, dir / "postProcessing/crackSample/0/crackSample.summary");
    const std::string summary = readFile(r.summaryFile);
    EXPECT_NE(summary.find("initiationTime   1e-05\n"), std::string::npos) << summary;
    EXPECT_NE(summary.find("branchingTime    2e-05\n"), std::string::npos) << summary;
    EXPECT_NE(summary.find("finalCrackLength 3.75\n"), std::string::npos) << summary;
    EXPECT_NE(summary.find("rayleighSpeed    2120\n"), std::string::npos) << summary;
    EXPECT_NE(summary.find("states           4\n"), std::string::npos) << summary;
    EXPECT_NE(log.find("branchingTime    2e-05"), std::string::npos) << log;

    std::istringstream dat(readFile(r.dataFile));
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(dat, line);)
    {
        if (line[0] == '#') continue;
        std::istringstream ls(line);
        rows.emplace_back();
        for (std::string w; ls >> w;) rows.back().push_back(w);
    }
    ASSERT_EQ(rows.size(), 4u);
    ASSERT_EQ(rows[0].size(), 18u);  // the 4 fragment columns and crackArea last: -1 without the spring fields
    EXPECT_EQ(rows[0][7], "0");     // branches
    EXPECT_EQ(rows[0][9], "nan");   // tipX
    EXPECT_EQ(rows[3][7], "2");
    EXPECT_EQ(rows[3][8], "3.75");  // crackLength
    EXPECT_EQ(rows[3][9], "5.75");
    EXPECT_EQ(rows[3][10], "0.5");
    EXPECT_NEAR(std::stod(rows[3][12]), e[3].tipSpeed, 1e-8 * e[3].tipSpeed);  // written with 9 digits
    EXPECT_EQ(rows[3][13], "-1");  // fragments
}

// the errors against reference times: signed, and timingError the larger
// size; none where the run has no such time (here: no branching)
TEST(CrackSampleCrack, referenceTimesGiveSignedErrorsAndTheLargerSize)
{
    auto summaryOf = [](const std::string& name, bool branched, const std::string& references) {
        ScratchDirectory dir(name);
        const std::vector<Particle> ps = plateParticles();
        writeTime(dir, 0, withDamage(ps, [](const Particle&) { return 0.0; }), plateMetadata(0));
        writeTime(dir, 1e-5, withDamage(ps, straight(1.25)), plateMetadata(1e-5));
        writeTime(dir, 2e-5, withDamage(ps, branched ? yShaped(2.75) : straight(2.75)), plateMetadata(2e-5));
        writeTime(dir, 3e-5, withDamage(ps, branched ? yShaped(3.75) : straight(3.75)), plateMetadata(3e-5));
        std::string dict = crackDict;
        dict.insert(dict.rfind('}'), references);
        writeFile(dir, "system/crackSampleDict", dict);
        return readFile(run(dir, false, nullptr).summaryFile);
    };
    // initiation at 1e-5 (reference 1.4e-5: -4e-6), branching at 2e-5 (reference 1.5e-5: +5e-6)
    const std::string both = summaryOf("crackRefs", true, "    initiationReference 1.4e-5;\n    branchingReference 1.5e-5;\n");
    EXPECT_NE(both.find("initiationError  -4e-06\n"), std::string::npos) << both;
    EXPECT_NE(both.find("branchingError   5e-06\n"), std::string::npos) << both;
    EXPECT_NE(both.find("timingError      5e-06\n"), std::string::npos) << both;
    const std::string unbranched = summaryOf("crackRefsStraight", false, "    branchingReference 1.5e-5;\n");
    EXPECT_NE(unbranched.find("branchingError   none\n"), std::string::npos) << unbranched;
    EXPECT_NE(unbranched.find("timingError      none\n"), std::string::npos) << unbranched;
    EXPECT_EQ(unbranched.find("initiationError"), std::string::npos) << unbranched;
    const std::string none = summaryOf("crackNoRefs", true, "");
    EXPECT_EQ(none.find("timingError"), std::string::npos) << none;
}

TEST(CrackSampleCrack, plotDrawsTheTipSpeed)
{
    ScratchDirectory dir("crackSamplePlot");
    const std::vector<Particle> ps = plateParticles();
    writeTime(dir, 1e-5, withDamage(ps, straight(1.25)), plateMetadata(1e-5));
    writeTime(dir, 2e-5, withDamage(ps, straight(2.5)), plateMetadata(2e-5));
    writeFile(dir, "system/crackSampleDict", crackDict);
    const CrackSampleReport r = run(dir, true);
    ASSERT_EQ(r.pngFile, dir / "postProcessing/crackSample/crackSample.png") << "gnuplot: '" << SPH_GNUPLOT_FOR_TESTS << "'";
    EXPECT_GT(std::filesystem::file_size(r.pngFile), 0u);
    EXPECT_NE(readFile(dir / "postProcessing/crackSample/crackSample.gp").find("crackSample.rayleigh.dat"),
              std::string::npos);
}

TEST(CrackSampleCrack, keywordErrorsNameTheKeyword)
{
    ScratchDirectory dir("crackSampleCrackErrors");
    writeTime(dir, 0, withDamage(plateParticles(), straight(1)), plateMetadata(0));
    const auto errorFor = [&](const std::string& crack) {
        writeFile(dir, "system/crackSampleDict", "crack\n{\n" + crack + "}\n");
        return errorOf([&] { run(dir); });
    };
    const std::string good = "origin (2 3 0);\ndirection (1 0 0);\nbranchAxis (0 1 0);\n";
    std::string e = errorFor("origin (2 3 0);\ndirection (0 0 0);\nbranchAxis (0 1 0);\n");
    EXPECT_NE(e.find("keyword 'direction'"), std::string::npos) << e;
    EXPECT_NE(e.find("crackSampleDict:4"), std::string::npos) << e;
    e = errorFor("origin (2 3 0);\ndirection (1 0 0);\nbranchAxis (1 1 0);\n");
    EXPECT_NE(e.find("keyword 'branchAxis'"), std::string::npos) << e;
    EXPECT_NE(e.find("normal to direction"), std::string::npos) << e;
    e = errorFor(good + "orgin (2 3 0);\n");
    EXPECT_NE(e.find("'orgin'"), std::string::npos) << e;
    EXPECT_NE(e.find("did you mean 'origin'"), std::string::npos) << e;
    EXPECT_NE(e.find("crackSampleDict:6"), std::string::npos) << e;
    e = errorFor(good + "gap 1;\n");
    EXPECT_NE(e.find("keyword 'gap'"), std::string::npos) << e;
    e = errorFor(good + "branchingReference -5e-5;\n");
    EXPECT_NE(e.find("keyword 'branchingReference'"), std::string::npos) << e;
    EXPECT_NE(e.find("crackSampleDict:6"), std::string::npos) << e;
    e = errorFor(good + "initiationReference 12 us;\n");
    EXPECT_NE(e.find("initiationReference"), std::string::npos) << e;
    e = errorFor(good + "body column;\n");
    EXPECT_NE(e.find("is a fluid body"), std::string::npos) << e;
    e = errorFor(good + "body plate;\n");
    EXPECT_NE(e.find("unknown body 'plate'"), std::string::npos) << e;
    e = errorFor("direction (1 0 0);\nbranchAxis (0 1 0);\n");
    EXPECT_NE(e.find("origin"), std::string::npos) << e;
    writeFile(dir, "system/crackSampleDict", "damageThreshold 0;\n");
    e = errorOf([&] { run(dir, true); });
    EXPECT_NE(e.find("keyword 'crack'"), std::string::npos) << e;
}
