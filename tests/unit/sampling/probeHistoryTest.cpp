#include "sampling/probeHistory.H"
#include "caseIO/timeDirectories.H"
#include "syntheticCase.H"
#include "sphCore/hostDevice.H"
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace sph;
using namespace sph::test;
namespace fs = std::filesystem;

namespace
{
// a fluid block 4 x 3 x 3 (dp 0.01) whose front is at xFront, a lone droplet
// 0.05 ahead, and a 2 x 2 x 2 solid gate (body 1, ids from 100) moving up by t
std::vector<Particle> frontState(double xFront, double t)
{
    std::vector<Particle> ps = lattice({xFront - 0.03, 0, 0}, 4, 3, 3, 0.01, ParticleKind::fluid, 0, 0);
    Particle drop;
    drop.x = {xFront + 0.05, 0.01, 0.01};
    drop.id = 50;
    ps.push_back(drop);
    for (Particle p : lattice({0.5, 0, t}, 2, 2, 2, 0.01, ParticleKind::solid, 1, 100))
    {
        p.v = {0, 0, 1};
        ps.push_back(p);
    }
    return ps;
}

std::vector<SamplerReport> run(const ScratchDirectory& dir, const TimeSelection& times = {}, bool plot = false)
{
    ProbeHistoryOptions o;
    o.caseDir = dir.str();
    o.times = times;
    o.plot = plot;
    std::ostringstream log;
    return runProbeHistory(o, log);
}

struct MovingFront : ::testing::Test
{
    ScratchDirectory dir{"probeHistory"};
    void SetUp() override
    {
        writeTime(dir, 0, frontState(0.05, 0));
        writeTime(dir, 0.1, frontState(0.08, 0.1));
        writeTime(dir, 0.2, frontState(0.13, 0.2));
    }
    void dict(const std::string& samplers)
    {
        writeFile(dir, "system/probeHistoryDict",
                  "FoamFile { format ascii; class dictionary; object probeHistoryDict; }\nsamplers\n{\n" + samplers + "\n}\n");
    }
};

std::vector<std::string> dataLines(const std::string& path)
{
    std::istringstream in(readFile(path));
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
}
}

TEST_F(MovingFront, samplesEveryTimeIntoThePostProcessingLayout)
{
    dict("front { type front; phase fluid; axis x; }\n"
         "tip { type particle; body gate; position (0.51 0.01 0.01); }\n"
         "gate { type body; body gate; }");
    const std::vector<SamplerReport> r = run(dir);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(r[0].dataFile, dir / "postProcessing/front/0/front.dat");
    EXPECT_EQ(r[0].series.times, (std::vector<double>{0, 0.1, 0.2}));
    EXPECT_FLOAT_EQ(r[0].series.rows[1][0], real(0.08 - 0.03) + real(0.03));
    EXPECT_FLOAT_EQ(r[0].series.rows[2][0], real(0.13));
    EXPECT_EQ(r[0].series.rows[2][1], 1);  // the droplet
    EXPECT_FLOAT_EQ(r[1].series.rows[2][5], real(0.2));  // displacement_z of the tip
    EXPECT_FLOAT_EQ(r[2].series.rows[1][2], real(0.105));  // gate centre z

    const std::vector<std::string> lines = dataLines(r[0].dataFile);
    ASSERT_EQ(lines.size(), 7u);
    EXPECT_EQ(lines[0], "# Sampler front (type front)");
    EXPECT_EQ(lines[3].substr(0, 4), "# Ti");
    EXPECT_NE(lines[3].find(" x "), std::string::npos);
    EXPECT_NE(lines[3].find("beyond"), std::string::npos);
    EXPECT_EQ(lines[4].substr(0, 2), "0 ");
    EXPECT_TRUE(fs::is_regular_file(dir / "postProcessing/tip/0/tip.dat"));
}

TEST_F(MovingFront, timeSelectionNamesTheStartFolder)
{
    dict("front { type front; }");
    const std::vector<SamplerReport> r = run(dir, parseTimeSelection("0.1:"));
    EXPECT_EQ(r[0].dataFile, dir / "postProcessing/front/0.1/front.dat");
    EXPECT_EQ(r[0].series.times, (std::vector<double>{0.1, 0.2}));
    EXPECT_EQ(dataLines(r[0].dataFile).size(), 6u);
}

TEST_F(MovingFront, referenceMetricAndPlot)
{
    // reference: the front (x * 10) reaches Z = 0.8 at T = 1 and 1.29 at T = 2.5; time scale 10
    writeFile(dir, "constant/ref.csv", "# synthetic\nT,Z\n0,0.5\n1,0.8\n2.5,1.29\n");
    dict("front { type front; reference { file \"$FOAM_CASE/constant/ref.csv\"; xColumn T; yColumn Z;\n"
         "xScale 10; yScale #eval{ 1/0.1 }; title synthetic; } metric { type arrivalTimeRms; minY 0.6; } }");
    const std::vector<SamplerReport> r = run(dir, {}, true);
    ASSERT_TRUE(r[0].hasMetric);
    // sampled (T, Z): (0, 0.5) (1, 0.8) (2, 1.3): arrivals 1 and 1 + 0.49/0.5 -> d = 0 and -0.52
    EXPECT_EQ(r[0].metric.n, 2u);
    EXPECT_NEAR(r[0].metric.rms, 0.52 / std::sqrt(2.0), 1e-5);
    EXPECT_NEAR(r[0].metric.max, 0.52, 1e-5);
    EXPECT_EQ(r[0].metricFile, dir / "postProcessing/front/front.metric");
    EXPECT_EQ(readFile(r[0].metricFile).substr(0, 4), "rms ");
    EXPECT_NE(readFile(r[0].metricFile).find(" n 2 missed 0"), std::string::npos);

    ASSERT_EQ(r[0].pngFile, dir / "postProcessing/front/front.png") << "gnuplot: '" << SPH_GNUPLOT_FOR_TESTS << "'";
    const std::string png = readFile(r[0].pngFile);
    ASSERT_GT(png.size(), 1000u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST_F(MovingFront, plotWithoutReferenceDrawsTheColumns)
{
    dict("gate { type body; body gate; }");
    const std::vector<SamplerReport> r = run(dir, {}, true);
    EXPECT_EQ(readFile(r[0].pngFile).substr(1, 3), "PNG");
}

// a scalar metric of one column without a reference curve: the plot draws that column alone
TEST_F(MovingFront, plotOfAScalarMetricDrawsItsColumn)
{
    dict("tip { type particle; body gate; position (0.5 0 0); metric { type oscillationPeriod; column displacement_z; "
         "period 1; } }");
    const std::vector<SamplerReport> r = run(dir, {}, true);
    ASSERT_EQ(r[0].pngFile, dir / "postProcessing/tip/tip.png");
    EXPECT_EQ(readFile(r[0].pngFile).substr(1, 3), "PNG");
    const std::string gp = readFile(dir / "postProcessing/tip/tip.gp");
    EXPECT_NE(gp.find("title 'displacement_z'"), std::string::npos) << gp;
    EXPECT_EQ(gp.find("'pressure'"), std::string::npos) << gp;
    EXPECT_EQ(gp.find("'position_x'"), std::string::npos) << gp;
    // the metric on its own line under the sampler's name (a gnuplot string expression)
    EXPECT_NE(gp.find("set title 'tip (particle)'.\"\\n\".'oscillationPeriod: period "), std::string::npos) << gp;
}

TEST_F(MovingFront, errorsAreClearAndLocated)
{
    dict("front { type frnt; }");
    std::string e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("'frnt' is not valid; valid choices: body force front height particle point; did you mean 'front'?"),
              std::string::npos) << e;
    EXPECT_NE(e.find("probeHistoryDict:4"), std::string::npos) << e;

    dict("front { type front; minNeighbors 3; }");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("did you mean 'minNeighbours'"), std::string::npos) << e;

    dict("p { type point; position (0 0 0); fields (pressure vorticity); }");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("vorticity"), std::string::npos) << e;
    EXPECT_NE(e.find("particles.h5"), std::string::npos) << e;

    dict("tip { type particle; position (3 3 3); }");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("outside every body"), std::string::npos) << e;

    dict("front { type front; metric { type valueRms; } }");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("a metric needs a reference"), std::string::npos) << e;

    writeFile(dir, "constant/bad.csv", "T,Z\n0,0.5\n1;0.8\n");
    dict("front { type front; reference { file \"constant/bad.csv\"; xColumn T; yColumn Z; } }");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("bad.csv:3"), std::string::npos) << e;

    dict("front 3;");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("must be a dictionary"), std::string::npos) << e;

    fs::remove(dir / "system/probeHistoryDict");
    e = errorOf([&] { run(dir); });
    EXPECT_NE(e.find("cannot find"), std::string::npos) << e;

    ProbeHistoryOptions o;
    o.caseDir = dir / "nonexistent";
    std::ostringstream log;
    e = errorOf([&] { runProbeHistory(o, log); });
    EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
}

// The damBreak3D tutorial's dictionary and its copy of the Martin & Moyce data:
// synthetic states whose front passes exactly through the measured points
// (x = Z a at t = T / sqrt(2 g / a), 1e-6 ahead so that single-precision
// positions do not fall short of a level) give an arrival-time RMS of zero.
TEST(DamBreakTutorial, probeHistoryDictAgainstTheMeasuredFront)
{
    ScratchDirectory dir("probeHistoryDamBreak");
    const fs::path tutorial = fs::path(SPH_SOURCE_DIR) / "tutorials/damBreak3D";
    fs::create_directories(dir.path() / "system");
    fs::copy(tutorial / "system/probeHistoryDict", dir.path() / "system/probeHistoryDict");
    fs::copy(tutorial / "constant", dir.path() / "constant", fs::copy_options::recursive);

    const double a = 0.05715, g = 9.81, dp = 0.0029;
    const double Z[] = {1.0, 1.11, 1.22, 1.44, 1.67, 1.89, 2.11, 2.33, 2.56, 2.78, 3.0, 3.22, 3.44, 3.67, 3.89, 4.11};
    const double T[] = {0.0, 0.41, 0.84, 1.19, 1.43, 1.63, 1.83, 1.98, 2.2, 2.32, 2.51, 2.65, 2.83, 2.98, 3.11, 3.33};
    for (int k = 0; k < 16; ++k)
    {
        const double t = std::stod(timeName(T[k] / std::sqrt(2 * g / a)));
        ParticleFields f = makeFields(lattice({Z[k] * a * (1 + 1e-6) - 4 * dp, 0, 0}, 5, 2, 2, dp, ParticleKind::fluid, 0, 0));
        StateMetadata meta = syntheticMetadata(t);
        meta.attributes["dp"] = "0.0029";
        writeTime(dir, t, f, meta);
    }
    const std::vector<SamplerReport> r = run(dir);
    ASSERT_EQ(r.size(), 1u);
    ASSERT_TRUE(r[0].hasMetric);
    EXPECT_EQ(r[0].metricType, "arrivalTimeRms");
    EXPECT_EQ(r[0].metric.n, 14u);  // the 14 points with Z >= 1.2
    EXPECT_EQ(r[0].metric.missed, 0u);
    EXPECT_LT(r[0].metric.max, 1e-4);
}
