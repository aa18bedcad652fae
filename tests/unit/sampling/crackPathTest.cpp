// The crack path of crackSample (sampling/crackPath.H): a straight crack cut
// by hand into a lattice plate, compared with reference polylines whose
// distances are known exactly; the plot, and the errors.
#include "sampling/crackSample.H"
#include "crackLattice.H"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace
{
// a 20 x 10 x 2 plate in xy; the crack: every spring crossing y = 4.5 dp
// with both ends at x <= 11 dp (24 broken y-springs: points (i dp, 4.5 dp),
// i = 0..11, twice; their facets cover y = 4.5 dp for x in [-dp/2, 11.5 dp])
const double crackY = 4.5 * crackDp;

ParticleFields crackedPlate()
{
    return crackState(crackLattice(20, 10, 2), [](const CrackLattice& l, std::size_t s, std::size_t t) {
        const auto a = l.cell(s), b = l.cell(t);
        return (a[1] <= 4) != (b[1] <= 4) && a[0] <= 11 && b[0] <= 11;
    });
}

struct PathCase
{
    ScratchDirectory dir;
    explicit PathCase(const std::string& name, const std::string& csv) : dir(name)
    {
        writeTime(dir, 0.1, crackedPlate(), syntheticMetadata(0.1));
        writeFile(dir, "constant/crackPath.csv", csv);
        writeFile(dir, "system/crackSampleDict",
                  "path\n{\n    plane xy;\n    reference { file \"constant/crackPath.csv\"; xColumn x; yColumn y; }\n}\n");
    }
    CrackSampleReport run(bool plot = false) const
    {
        CrackSampleOptions o;
        o.caseDir = dir.str();
        o.plot = plot;
        std::ostringstream log;
        return runCrackSample(o, log);
    }
};

std::string csv(const std::vector<std::array<double, 2>>& vertices)
{
    std::ostringstream os;
    os << "# a crack path\nx,y\n";
    os.precision(17);
    for (const auto& v : vertices) os << v[0] << "," << v[1] << "\n";
    return os.str();
}

std::string summaryValue(const std::string& file, const std::string& key)
{
    std::istringstream lines(readFile(file));
    for (std::string line; std::getline(lines, line);)
        if (line.rfind(key + " ", 0) == 0) return line.substr(line.find_first_not_of(' ', key.size()));
    return "";
}

constexpr double tight = 1e-8;  // float reference positions of the state
}

TEST(CrackPath, theSameLineGivesZeroDistances)
{
    const PathCase c("crackPathSame", csv({{0, crackY}, {11 * crackDp, crackY}}));
    const CrackSampleReport r = c.run();
    ASSERT_TRUE(r.path.has_value());
    EXPECT_EQ(r.path->points.size(), 24u);
    for (const Point2& p : r.path->points) EXPECT_NEAR(p[1], crackY, tight);
    ASSERT_TRUE(r.pathDistances.has_value());
    EXPECT_NEAR(r.pathDistances->mean, 0, tight);
    EXPECT_NEAR(r.pathDistances->max, 0, tight);
    EXPECT_NEAR(r.pathDistances->referenceMax, 0, tight);
    EXPECT_NEAR(r.pathDistances->hausdorff, 0, tight);
    EXPECT_EQ(r.pathDistances->referenceSamples, 23u);  // 11 dp in pieces of dp/2, and the first vertex
    EXPECT_EQ(summaryValue(r.summaryFile, "pathTime"), "0.1");
    EXPECT_EQ(summaryValue(r.summaryFile, "pathPlane"), "xy");
    EXPECT_EQ(summaryValue(r.summaryFile, "pathPoints"), "24");
    EXPECT_EQ(r.pathDataFile, c.dir / "postProcessing/crackSample/0.1/crackPath.dat");
    EXPECT_NE(readFile(r.pathDataFile).find("# x y firstBrokenTime\n0 0.04"), std::string::npos)
        << readFile(r.pathDataFile);
}

TEST(CrackPath, aReferenceMovedBy3mmIs3mmAway)
{
    const double a = 0.003;
    const PathCase c("crackPathOffset", csv({{0, crackY + a}, {5 * crackDp, crackY + a}, {11 * crackDp, crackY + a}}));
    const CrackSampleReport r = c.run();
    ASSERT_TRUE(r.pathDistances.has_value());
    EXPECT_NEAR(r.pathDistances->mean, a, tight);
    EXPECT_NEAR(r.pathDistances->max, a, tight);
    EXPECT_NEAR(r.pathDistances->referenceMax, a, tight);
    EXPECT_NEAR(r.pathDistances->hausdorff, a, tight);
    EXPECT_NEAR(std::stod(summaryValue(r.summaryFile, "pathHausdorffDistance")), a, tight);
    EXPECT_NEAR(std::stod(summaryValue(r.summaryFile, "pathMeanDistance")), a, tight);
}

TEST(CrackPath, aBranchTheCrackLacksIsCaughtByTheHausdorffDistance)
{
    // start, junction at 6 dp, tip 1 on the crack, back to the junction, tip 2 5 dp above tip 1
    const PathCase c("crackPathBranch", csv({{0, crackY}, {6 * crackDp, crackY}, {11 * crackDp, crackY}, {6 * crackDp, crackY},
                                             {11 * crackDp, crackY + 5 * crackDp}}));
    const CrackSampleReport r = c.run();
    ASSERT_TRUE(r.pathDistances.has_value());
    EXPECT_NEAR(r.pathDistances->max, 0, tight);           // every crack point lies on the reference
    EXPECT_NEAR(r.pathDistances->referenceMax, 5 * crackDp, tight);  // tip 2 to the crack's end
    EXPECT_NEAR(r.pathDistances->hausdorff, 5 * crackDp, tight);
}

TEST(CrackPath, aCrackLongerThanTheReferenceIsCaughtByTheMaxDistance)
{
    const PathCase c("crackPathShort", csv({{0, crackY}, {5 * crackDp, crackY}}));
    const CrackSampleReport r = c.run();
    ASSERT_TRUE(r.pathDistances.has_value());
    EXPECT_NEAR(r.pathDistances->max, 6 * crackDp, tight);  // the point at 11 dp
    EXPECT_NEAR(r.pathDistances->mean, (1 + 2 + 3 + 4 + 5 + 6) * crackDp / 12, tight);
    EXPECT_NEAR(r.pathDistances->referenceMax, 0, tight);
    EXPECT_NEAR(r.pathDistances->hausdorff, 6 * crackDp, tight);
}

TEST(CrackPath, polylineDistanceOfAPointAndOfSegments)
{
    const Curve single{{1}, {2}};
    EXPECT_DOUBLE_EQ(polylineDistance({4, 6}, single), 5);
    const Curve l{{0, 2, 2}, {0, 0, 2}};
    EXPECT_DOUBLE_EQ(polylineDistance({1, 1}, l), 1);
    EXPECT_DOUBLE_EQ(polylineDistance({-3, 4}, l), 5);   // beyond the first vertex
    EXPECT_DOUBLE_EQ(polylineDistance({3, 1.5}, l), 1);  // next to the second segment
}

TEST(CrackPath, plotDrawsThePathWithTheReference)
{
    const PathCase c("crackPathPlot", csv({{0, crackY}, {11 * crackDp, crackY}}));
    const CrackSampleReport r = c.run(true);
    ASSERT_EQ(r.pathPngFile, c.dir / "postProcessing/crackSample/crackPath.png")
        << "gnuplot: '" << SPH_GNUPLOT_FOR_TESTS << "'";
    EXPECT_GT(std::filesystem::file_size(r.pathPngFile), 5000u);
    EXPECT_TRUE(r.pngFile.empty());  // no crack sub-dictionary: no tip-speed plot
    const std::string gp = readFile(c.dir / "postProcessing/crackSample/crackPath.gp");
    EXPECT_NE(gp.find("lc palette"), std::string::npos) << gp;
    EXPECT_NE(gp.find("crackPath.reference.dat"), std::string::npos) << gp;
    // the plate's box from (-dp/2, -dp/2) to (19.5 dp, 9.5 dp)
    std::istringstream box(readFile(c.dir / "postProcessing/crackSample/crackPath.outline.dat"));
    std::string comment;
    std::getline(box, comment);
    double x[3], y[3];
    for (int k = 0; k < 3; ++k) box >> x[k] >> y[k];
    EXPECT_NEAR(x[0], -0.5 * crackDp, tight);
    EXPECT_NEAR(y[0], -0.5 * crackDp, tight);
    EXPECT_NEAR(x[2], 19.5 * crackDp, tight);
    EXPECT_NEAR(y[2], 9.5 * crackDp, tight);
}

TEST(CrackPath, malformedReferencesAreErrorsAtTheirLine)
{
    PathCase c("crackPathBadCsv", "x,y\n0,0.045\n0.01,abc\n");
    std::string e = errorOf([&] { c.run(); });
    EXPECT_NE(e.find("column 'y': 'abc' is not a number"), std::string::npos) << e;
    EXPECT_NE(e.find("constant/crackPath.csv:3"), std::string::npos) << e;
    writeFile(c.dir, "constant/crackPath.csv", "x,y\n0,0.045\n0.01\n");
    e = errorOf([&] { c.run(); });
    EXPECT_NE(e.find("line has 1 cells, the header 2"), std::string::npos) << e;
    EXPECT_NE(e.find("constant/crackPath.csv:3"), std::string::npos) << e;
    writeFile(c.dir, "constant/crackPath.csv", "x,Y\n0,0.045\n");
    e = errorOf([&] { c.run(); });
    EXPECT_NE(e.find("has no column 'y'; its columns are: x Y"), std::string::npos) << e;
    EXPECT_NE(e.find("crackSampleDict:4"), std::string::npos) << e;  // the reference entry
    std::filesystem::remove(c.dir / "constant/crackPath.csv");
    e = errorOf([&] { c.run(); });
    EXPECT_NE(e.find("cannot open reference file"), std::string::npos) << e;
}

TEST(CrackPath, dictionaryErrors)
{
    PathCase c("crackPathErrors", csv({{0, crackY}, {0.1, crackY}}));
    writeFile(c.dir, "system/crackSampleDict", "path { plane xw; }\n");
    std::string e = errorOf([&] { c.run(); });
    EXPECT_NE(e.find("xy"), std::string::npos) << e;
    EXPECT_NE(e.find("xz"), std::string::npos) << e;
    EXPECT_NE(e.find("yz"), std::string::npos) << e;
    writeFile(c.dir, "system/crackSampleDict", "path { plane xy; refrence { } }\n");
    e = errorOf([&] { c.run(); });
    EXPECT_NE(e.find("did you mean 'reference'"), std::string::npos) << e;
    writeFile(c.dir, "system/crackSampleDict",
              "path { plane xy; reference { file \"constant/crackPath.csv\"; xColumn x; yColumn y; column x; } }\n");
    e = errorOf([&] { c.run(); });
    EXPECT_NE(e.find("Unknown keyword 'column'"), std::string::npos) << e;

    // no state with the spring fields: the path has nothing to draw
    ScratchDirectory plain("crackPathNoSprings");
    writeTime(plain, 0.1, withDamage(crackLattice(2, 2, 1).solid, [](const Particle&) { return 0.5; }),
              syntheticMetadata(0.1));
    writeFile(plain, "system/crackSampleDict", "path { plane xz; }\n");
    CrackSampleOptions o;
    o.caseDir = plain.str();
    std::ostringstream log;
    e = errorOf([&] { runCrackSample(o, log); });
    EXPECT_NE(e.find("none of the 1 selected states has the fields referencePosition, springSlot"), std::string::npos) << e;
    EXPECT_NE(e.find("crackSampleDict:1"), std::string::npos) << e;
    // -plot needs crack or path
    writeFile(plain, "system/crackSampleDict", "damageThreshold 0;\n");
    o.plot = true;
    e = errorOf([&] { runCrackSample(o, log); });
    EXPECT_NE(e.find("there is neither"), std::string::npos) << e;
}
