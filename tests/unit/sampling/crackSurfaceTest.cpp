// The crack surface of crackSample (sampling/crackSurface.H) on lattice
// blocks cut by hand: area, facet geometry, first-broken times, the .vtp
// written (its appended raw data read back here) and the .pvd series.
#include "sampling/crackSample.H"
#include "crackLattice.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstring>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace
{
CrackSampleReport run(const ScratchDirectory& dir, std::string* log = nullptr) { return crackSampleOf(dir, log); }

// every spring crossing x = x0 of a block whose column i has x = i dp
BrokenRule cutAtColumn(double columnsLeft)
{
    return [columnsLeft](const CrackLattice& l, std::size_t s, std::size_t t) {
        return (l.cell(s)[0] < columnsLeft) != (l.cell(t)[0] < columnsLeft);
    };
}

// the value of attribute `name` in the first element that has it
std::string attribute(const std::string& xml, const std::string& name)
{
    const std::size_t a = xml.find(" " + name + "=\"");
    if (a == std::string::npos) return "";
    const std::size_t b = a + name.size() + 3;
    return xml.substr(b, xml.find('"', b) - b);
}

// the doubles of the first appended block (the points) of a .vtp
std::vector<double> appendedPoints(const std::string& vtp)
{
    const std::size_t start = vtp.find("<AppendedData encoding=\"raw\">");
    const std::size_t underscore = vtp.find('_', start);
    if (start == std::string::npos || underscore == std::string::npos) return {};
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, vtp.data() + underscore + 1, sizeof bytes);
    std::vector<double> v(bytes / sizeof(double));
    std::memcpy(v.data(), vtp.data() + underscore + 1 + sizeof bytes, bytes);
    return v;
}
}

TEST(CrackSurface, aPlaneCutOfABlockHasTheCrossSectionAsArea)
{
    ScratchDirectory dir("crackSurfaceCut");
    const CrackLattice l = crackLattice(6, 4, 3);
    writeTime(dir, 0.1, crackState(l, cutAtColumn(3)), syntheticMetadata(0.1));  // x0 = 2.5 dp
    writeFile(dir, "system/crackSampleDict", "damageThreshold 0;\n");
    std::string log;
    const CrackSampleReport r = run(dir, &log);
    ASSERT_EQ(r.rows.size(), 1u) << log;
    ASSERT_TRUE(r.rows[0].crackArea.has_value());
    const double x0 = 2.5 * crackDp, area = (4 * crackDp) * (3 * crackDp);  // the block's 4 x 3 dual cells
    EXPECT_NEAR(*r.rows[0].crackArea, area, 1e-15);

    // the surface written: 12 facets, all on x = x0, tiling y in [-dp/2, 3.5 dp], z in [-dp/2, 2.5 dp]
    EXPECT_NE(log.find("crack surface: 12 facets"), std::string::npos) << log;
    const std::string vtp = readFile(r.rows[0].surfaceFile);
    EXPECT_EQ(r.rows[0].surfaceFile, dir / "postProcessing/crackSample/0.1/surface/crackSurface_0.1.vtp");
    EXPECT_EQ(attribute(vtp, "NumberOfPoints"), "48");
    EXPECT_EQ(attribute(vtp, "NumberOfPolys"), "12");
    EXPECT_NE(vtp.find("Name=\"firstBrokenTime\""), std::string::npos);
    EXPECT_EQ(vtp.find("Name=\"displacement\""), std::string::npos);  // the state has none
    EXPECT_EQ(vtp.substr(vtp.size() - 28), "\n</AppendedData>\n</VTKFile>\n");
    const std::vector<double> points = appendedPoints(vtp);
    ASSERT_EQ(points.size(), 48u * 3);
    double yLo = 1, yHi = -1, zLo = 1, zHi = -1;
    for (std::size_t p = 0; p < 48; ++p)
    {
        EXPECT_NEAR(points[3 * p], x0, 1e-9) << "point " << p;
        yLo = std::min(yLo, points[3 * p + 1]);
        yHi = std::max(yHi, points[3 * p + 1]);
        zLo = std::min(zLo, points[3 * p + 2]);
        zHi = std::max(zHi, points[3 * p + 2]);
    }
    EXPECT_NEAR(yLo, -0.5 * crackDp, 1e-9);
    EXPECT_NEAR(yHi, 3.5 * crackDp, 1e-9);
    EXPECT_NEAR(zLo, -0.5 * crackDp, 1e-9);
    EXPECT_NEAR(zHi, 2.5 * crackDp, 1e-9);

    const std::string data = readFile(r.dataFile);
    EXPECT_NE(data.find(" crackArea\n"), std::string::npos) << data;
    EXPECT_NE(data.find(" 0.0012\n"), std::string::npos) << data;
}

TEST(CrackSurface, facetsAreTheDualCellFacesOfTheBrokenNearestNeighbourSprings)
{
    ScratchDirectory dir("crackSurfaceFacets");
    const CrackLattice l = crackLattice(3, 3, 2);
    // only the spring (1,1,0)-(1,2,0) along y, and the diagonal (0,0,0)-(1,1,0)
    auto rule = [](const CrackLattice& l, std::size_t s, std::size_t t) {
        const auto a = l.cell(s), b = l.cell(t);
        return (a == std::array<int, 3>{1, 1, 0} && b == std::array<int, 3>{1, 2, 0}) ||
               (a == std::array<int, 3>{0, 0, 0} && b == std::array<int, 3>{1, 1, 0});
    };
    writeTime(dir, 0.1, crackState(l, rule), syntheticMetadata(0.1));
    const SampledState state = readSampledState(dir.str(), 0.1, "0.1", {});
    const FragmentAnalysis fragments(state, {}, 1.8 * crackDp);
    CrackSurfaceTracker tracker(fragments.network(), {}, crackDp);
    const CrackSurface s = tracker.surface(state);
    ASSERT_EQ(s.facets.size(), 1u);  // the diagonal gives none
    const CrackFacet& f = s.facets[0];
    EXPECT_NEAR(f.springLength, crackDp, 1e-9);
    EXPECT_EQ(f.body, 1);
    EXPECT_DOUBLE_EQ(f.firstBrokenTime, 0.1);
    const std::array<double, 3> centre{crackDp, 1.5 * crackDp, 0};
    for (int k = 0; k < 3; ++k)
    {
        EXPECT_NEAR(f.centre[k], centre[k], 1e-9);
        EXPECT_NEAR(f.normal[k], k == 1 ? 1.0 : 0.0, 1e-12);
    }
    // corners: the square of side dp in y = 1.5 dp, counter-clockwise about +y
    double turn = 0;
    for (std::size_t c = 0; c < 4; ++c)
    {
        const auto& a = f.corners[c];
        const auto& b = f.corners[(c + 1) % 4];
        EXPECT_NEAR(a[1], 1.5 * crackDp, 1e-9);
        EXPECT_NEAR(std::abs(a[0] - centre[0]), 0.5 * crackDp, 1e-9);
        EXPECT_NEAR(std::abs(a[2] - centre[2]), 0.5 * crackDp, 1e-9);
        turn += (a[2] - centre[2]) * (b[0] - centre[0]) - (a[0] - centre[0]) * (b[2] - centre[2]);  // (a x b).y
    }
    EXPECT_NEAR(turn, 4 * 0.5 * crackDp * crackDp, 1e-12);  // twice the area, positive about +y
    EXPECT_NEAR(s.area(), crackDp * crackDp, 1e-18);

    // facetSpringLength 1.5 takes the sqrt(2) dp diagonal too
    CrackSurfaceTracker wide(fragments.network(), {1.5}, crackDp);
    EXPECT_EQ(wide.surface(state).facets.size(), 2u);
    // states in time order only
    EXPECT_NE(errorOf([&] { tracker.surface(state); }).find("must be in time order"), std::string::npos);
}

TEST(CrackSurface, firstBrokenTimeAndDisplacementFollowTheSeries)
{
    ScratchDirectory dir("crackSurfaceSeries");
    const CrackLattice l = crackLattice(4, 4, 1);
    // at 0.1 the cut x0 = 1.5 dp runs through rows j < 2, at 0.2 through all 4
    auto half = [](const CrackLattice& l, std::size_t s, std::size_t t) {
        return cutAtColumn(2)(l, s, t) && l.cell(s)[1] < 2 && l.cell(t)[1] < 2;
    };
    auto opening = [&](std::size_t s) {
        return std::array<double, 3>{l.cell(s)[0] < 2 ? -0.001 : 0.003, 0.0005 * l.cell(s)[1], 0};
    };
    writeTime(dir, 0, makeFields(l.solid), syntheticMetadata(0));  // no fracture fields
    writeTime(dir, 0.1, crackState(l, half), syntheticMetadata(0.1));
    writeTime(dir, 0.2, crackState(l, cutAtColumn(2), opening), syntheticMetadata(0.2));
    writeFile(dir, "system/crackSampleDict", "surface { facetSpringLength 1.2; }\n");
    const CrackSampleReport r = run(dir);
    ASSERT_EQ(r.rows.size(), 2u);
    EXPECT_NEAR(*r.rows[0].crackArea, 2 * crackDp * crackDp, 1e-15);
    EXPECT_NEAR(*r.rows[1].crackArea, 4 * crackDp * crackDp, 1e-15);

    const SampledState last = readSampledState(dir.str(), 0.2, "0.2", {});
    const SampledState first = readSampledState(dir.str(), 0.1, "0.1", {});
    const FragmentAnalysis fragments(first, {}, 1.8 * crackDp);
    CrackSurfaceTracker tracker(fragments.network(), {}, crackDp);
    tracker.surface(first);
    const CrackSurface s = tracker.surface(last);
    ASSERT_EQ(s.facets.size(), 4u);
    EXPECT_TRUE(s.hasDisplacement);
    for (const CrackFacet& f : s.facets)
    {
        const int row = int(std::lround(f.centre[1] / crackDp));
        EXPECT_DOUBLE_EQ(f.firstBrokenTime, row < 2 ? 0.1 : 0.2) << "row " << row;
        EXPECT_NEAR(f.displacement[0], 0.001, 1e-9);  // the mean of -1 and 3 mm
        EXPECT_NEAR(f.displacement[1], 0.0005 * row, 1e-9);
    }
    const std::string vtp = readFile(r.rows[1].surfaceFile);
    EXPECT_NE(vtp.find("<PointData Vectors=\"displacement\">"), std::string::npos);

    ASSERT_EQ(r.surfaceSeriesFile, dir / "postProcessing/crackSample/0.1/surface/crackSurface.pvd");
    const std::string pvd = readFile(r.surfaceSeriesFile);
    EXPECT_NE(pvd.find("<DataSet timestep=\"0.10000000000000001\" group=\"\" part=\"0\" file=\"crackSurface_0.1.vtp\"/>\n"
                       "<DataSet timestep=\"0.20000000000000001\" group=\"\" part=\"0\" file=\"crackSurface_0.2.vtp\"/>"),
              std::string::npos)
        << pvd;
    std::istringstream summary(readFile(r.summaryFile));
    bool found = false;
    for (std::string line; std::getline(summary, line);)
        if (line.rfind("finalCrackArea ", 0) == 0) found = line.substr(line.find_last_of(' ') + 1) == "0.0004";
    EXPECT_TRUE(found) << readFile(r.summaryFile);
}

TEST(CrackSurface, dictionaryErrors)
{
    ScratchDirectory dir("crackSurfaceErrors");
    writeTime(dir, 0.1, crackState(crackLattice(2, 2, 2), cutAtColumn(1)), syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "surface { facetSpringLength 0.5; }\n");
    std::string e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("facetSpringLength (in dp) must be >= 1"), std::string::npos) << e;
    EXPECT_NE(e.find("crackSampleDict:1"), std::string::npos) << e;
    writeFile(dir, "system/crackSampleDict", "surface { facetSpringLenght 1.2; }\n");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("did you mean 'facetSpringLength'"), std::string::npos) << e;
    writeFile(dir, "system/crackSampleDict", "surfaces { }\n");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("did you mean 'surface'"), std::string::npos) << e;
}

// A block that spans the period along x (system/blockParticlesDict domain
// periodic (x), 6 dp), cut only at the periodic face: its broken springs
// join column 0 to column 5's image. crackSample must rebuild the network
// through the images (the masks' bits count the springs across the face)
// and draw the cut at the face, x = -dp/2, with the cross-section as area.
TEST(CrackSurface, aCutAtAPeriodicFaceIsDrawnThere)
{
    ScratchDirectory dir("crackSurfacePeriodic");
    const CrackLattice l = crackLattice(6, 4, 3, true);
    auto acrossTheFace = [](const CrackLattice& l, std::size_t s, std::size_t t) {
        return std::abs(l.cell(s)[0] - l.cell(t)[0]) > 1;
    };
    writeTime(dir, 0.1, crackState(l, acrossTheFace), syntheticMetadata(0.1));
    writeFile(dir, "system/crackSampleDict", "damageThreshold 0;\n");
    writeFile(dir, "system/blockParticlesDict",
              "dp 0.01;\ndomain { min (-0.005 -0.005 -0.005); max (0.055 0.035 0.025); periodic (x); }\n");
    std::string log;
    const CrackSampleReport r = run(dir, &log);
    ASSERT_EQ(r.rows.size(), 1u) << log;
    ASSERT_TRUE(r.rows[0].crackArea.has_value());
    EXPECT_NEAR(*r.rows[0].crackArea, (4 * crackDp) * (3 * crackDp), 1e-15) << log;
    const std::vector<double> points = appendedPoints(readFile(r.rows[0].surfaceFile));
    ASSERT_EQ(points.size(), 48u * 3);
    // (the period is taken in the working precision, as the solver's)
    for (std::size_t p = 0; p < 48; ++p) EXPECT_NEAR(points[3 * p], -0.5 * crackDp, 1e-7) << "point " << p;
}
