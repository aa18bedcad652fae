// A fixed deltaT above the acoustic stability limit is refused before the
// first step: exit code 1, a message naming the limit, its coefficient and a
// step that would do, and no time folder written.
#include "regressionCase.H"
#include "caseIO/timeDirectories.H"
#include <gtest/gtest.h>
#include <filesystem>

using namespace sph;
using namespace sph::regression;

TEST(TimeStepRefusal, UnstableFixedDeltaTStopsBeforeTheFirstStep)
{
    const std::string c = preparedTutorial("hydrostaticTank", "refusal",
                                           {{"system/blockParticlesDict", "dp", "0.01"},
                                            {"system/controlDict", "deltaT", "1e-3"}});
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    // acoustic limit 0.25 h / c0 with h = 1.5 dp = 0.015 m, c0 = 15 m/s: 2.5e-4 s
    EXPECT_NE(r.output.find("deltaT 0.001 is above the acoustic stability limit 0.00025 s"), std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("C = 0.25"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("use deltaT 0.00024 or smaller"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("controlDict"), std::string::npos) << "the message names the file: " << r.output;
    EXPECT_EQ(r.output.find("Time = "), std::string::npos) << "no step was taken: " << r.output;
    ASSERT_EQ(listTimes(c).size(), 1u);  // only 0/ from blockParticles
    std::filesystem::remove_all(c);
}

// allowDeltaTAboveLimit yes: the same step runs, with the warning, for
// measuring where a scheme really breaks (docs/stability.md)
TEST(TimeStepRefusal, AllowDeltaTAboveLimitRunsWithAWarning)
{
    const std::string c = preparedTutorial("hydrostaticTank", "allowed",
                                           {{"system/blockParticlesDict", "dp", "0.01"},
                                            {"system/controlDict", "deltaT", "1e-3"},
                                            {"system/controlDict", "endTime", "0.01"},
                                            {"system/controlDict", "allowDeltaTAboveLimit", "yes"}});
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("Warning: deltaT 0.001 is above the acoustic stability limit 0.00025 s"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("running anyway, 4 times the limit"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("10 steps in"), std::string::npos) << r.output;
    std::filesystem::remove_all(c);
}
