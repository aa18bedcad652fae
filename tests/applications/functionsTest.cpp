// The solver's in-loop sampling (controlDict functions, sampling/solverFunctions.H)
// end to end: the same sampler entry gives the same numbers in the loop as
// probeHistory gives afterwards from the written states; a restarted run
// continues in a new start-time folder that probeHistory -functions
// concatenates in time order; a solid body's energies are sampled in the loop
// from a run started elsewhere than the case; bad entries stop with a located error.
#include "appTestSupport.H"
#include <gtest/gtest.h>
#include <fstream>
#include <sstream>

using namespace sph;
using namespace sph::test;

namespace
{
const char* frontEntry = R"(
    front
    {
        type    front;
        axis    x;
        executeInterval 5;
    }
)";

std::string functionsBlock(const std::string& entries) { return "\nfunctions\n{\n" + entries + "}\n"; }

void appendText(const CaseCopy& c, const std::string& rel, const std::string& text)
{
    writeText(c / rel, readText(c / rel) + text);
}

AppResult probeHistory(const CaseCopy& c, const std::vector<std::string>& extra = {})
{
    std::vector<std::string> args{"-case", c.str()};
    args.insert(args.end(), extra.begin(), extra.end());
    return runApp(SPH_PROBE_HISTORY_EXE, args, c.dir().parent_path(), "probeHistory");
}

// the rows (non-'#' lines) of a sampler data file
std::vector<std::string> dataRows(const std::filesystem::path& file)
{
    std::istringstream in(readText(file));
    std::vector<std::string> rows;
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#') rows.push_back(line);
    return rows;
}

double firstNumber(const std::string& row) { return std::stod(row); }
}

TEST(SolverFunctions, InLoopSamplesEqualThoseOfTheWrittenStates)
{
    CaseCopy c(testCase("damBreakTiny"), "functionsSame");
    c.set("system/controlDict", "writeControl", "timeStep");
    c.set("system/controlDict", "writeInterval", "5");  // written every 5 steps: where the function samples
    appendText(c, "system/controlDict", functionsBlock(frontEntry));
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    const AppResult run = c.sphFsiFoam();
    ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
    EXPECT_NE(run.out.find("Function output: " + (c / "postProcessing/front/0/front.dat").string()), std::string::npos)
        << run.out;
    const std::vector<std::string> inLoop = dataRows(c / "postProcessing/front/0/front.dat");
    ASSERT_EQ(inLoop.size(), 5u);  // t = 0, 0.001, ..., 0.004 (20 steps of 2e-4)

    // the same entry in probeHistoryDict, sampling the written states afterwards
    std::filesystem::rename(c / "postProcessing", c / "postProcessing.inLoop");
    writeText(c / "system/probeHistoryDict",
              "FoamFile { format ascii; class dictionary; object probeHistoryDict; }\nsamplers\n{\n" +
                  std::string(frontEntry) + "}\n");
    const AppResult post = probeHistory(c);
    ASSERT_EQ(post.exitCode, 0) << post.out << post.err;
    EXPECT_EQ(dataRows(c / "postProcessing/front/0/front.dat"), inLoop);
    // the front moves: the rows are not all the same
    EXPECT_NE(inLoop.front().substr(16), inLoop.back().substr(16));
}

TEST(SolverFunctions, RestartContinuesInANewStartTimeFolderAndProbeHistoryConcatenates)
{
    CaseCopy c(testCase("damBreakTiny"), "functionsRestart");
    c.set("system/controlDict", "endTime", "0.002");
    appendText(c, "system/controlDict",
               functionsBlock("    front { type front; axis x; executeInterval 2; }\n"
                              "    column { type height; position (0.02 0.01); }\n"));
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    ASSERT_EQ(c.sphFsiFoam().exitCode, 0);
    c.set("system/controlDict", "endTime", "0.004");
    const AppResult second = c.sphFsiFoam();
    ASSERT_EQ(second.exitCode, 0) << second.out << second.err;
    // 10 steps each: every 2nd step sampled, the start included
    EXPECT_EQ(dataRows(c / "postProcessing/front/0/front.dat").size(), 6u);
    EXPECT_EQ(dataRows(c / "postProcessing/front/0.002/front.dat").size(), 6u);
    EXPECT_EQ(dataRows(c / "postProcessing/column/0.002/column.dat").size(), 11u);

    const AppResult collect = probeHistory(c, {"-functions", "-plot"});
    ASSERT_EQ(collect.exitCode, 0) << collect.out << collect.err;
    const std::vector<std::string> all = dataRows(c / "postProcessing/front/front.all.dat");
    ASSERT_EQ(all.size(), 11u);  // 0, 0.0004, ..., 0.004: t = 0.002 once
    for (std::size_t k = 1; k < all.size(); ++k) EXPECT_LT(firstNumber(all[k - 1]), firstNumber(all[k]));
    EXPECT_NEAR(firstNumber(all.back()), 0.004, 1e-12);
    EXPECT_EQ(dataRows(c / "postProcessing/column/column.all.dat").size(), 21u);
    EXPECT_TRUE(std::filesystem::is_regular_file(c / "postProcessing/front/front.png"));
}

// the body sampler of a solid reads the case's constant/physicalProperties
// for its strain energy: the in-loop one found it relative to the working
// directory (the solver run with -case from elsewhere stopped), and it
// gets the solid's stresses from the device though they are optional fields
TEST(SolverFunctions, SolidBodyEnergiesInTheLoopEqualThoseOfTheWrittenStates)
{
    CaseCopy c(std::filesystem::path(SPH_STABILITY_TEST_CASES) / "plate", "functionsSolidBody");
    c.set("system/controlDict", "endTime", "0.002");
    c.set("system/controlDict", "writeControl", "timeStep");
    c.set("system/controlDict", "writeInterval", "20");
    c.set("system/controlDict", "functions/plate/executeInterval", "20");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    const AppResult run = c.sphFsiFoam();
    ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
    const std::vector<std::string> inLoop = dataRows(c / "postProcessing/plate/0/plate.dat");
    ASSERT_GE(inLoop.size(), 3u);

    std::filesystem::rename(c / "postProcessing", c / "postProcessing.inLoop");
    writeText(c / "system/probeHistoryDict", "FoamFile { format ascii; class dictionary; object probeHistoryDict; }\n"
                                             "samplers { plate { type body; body plate; } }\n");
    const AppResult collect = probeHistory(c);
    ASSERT_EQ(collect.exitCode, 0) << collect.out << collect.err;
    // the same numbers (the time column of the written states has the time folders' precision)
    const std::vector<std::string> post = dataRows(c / "postProcessing/plate/0/plate.dat");
    ASSERT_EQ(post.size(), inLoop.size());
    for (std::size_t k = 0; k < post.size(); ++k) EXPECT_EQ(post[k].substr(17), inLoop[k].substr(17)) << k;
    // the columns after time: 9 of the box and centre, kineticEnergy, mass,
    // strainEnergy, totalEnergy, deviatoricEnergy, volumetricEnergy; the
    // plate is released from its bending mode's velocity, so its strain
    // energy grows from zero
    std::istringstream last(inLoop.back());
    std::vector<double> v;
    for (double x; last >> x;) v.push_back(x);
    ASSERT_EQ(v.size(), 16u) << inLoop.back();
    EXPECT_GT(v[12], 0.0);
    EXPECT_NEAR(v[13], v[10] + v[12], 1e-6 * v[13]);
    EXPECT_NEAR(v[14] + v[15], v[12], 1e-6 * v[12]);
}

TEST(SolverFunctions, BadEntriesAndMissingOutputAreLocatedErrors)
{
    CaseCopy c(testCase("damBreakTiny"), "functionsBad");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    // probeHistory -functions without functions, then without their output
    AppResult r = probeHistory(c, {"-functions"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("has no functions"), std::string::npos) << r.err;
    appendText(c, "system/controlDict", functionsBlock("    front { type front; axis x; executeInterval 0; }\n"));
    r = c.sphFsiFoam();
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("controlDict:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("executeInterval must be a whole number of steps >= 1"), std::string::npos) << r.err;
    c.replace("system/controlDict", "executeInterval 0;", "executeInterval 1; axsi y;");
    r = c.sphFsiFoam();
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("axsi"), std::string::npos) << r.err;
    c.replace("system/controlDict", " axsi y;", "");
    r = probeHistory(c, {"-functions"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("function 'front' has no output"), std::string::npos) << r.err;
    EXPECT_TRUE(c.times() == std::vector<std::string>{"0"});
}
