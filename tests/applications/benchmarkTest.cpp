// sphFsiFoam -benchmark N: N steps without output, then particles, steps,
// speed, device memory per particle and the share of each stage.
#include "appTestSupport.H"
#include <gtest/gtest.h>
#include <regex>
#include <sstream>

using namespace sph::test;

TEST(Benchmark, reportsSpeedMemoryAndStagesAndWritesNoTime)
{
    CaseCopy c(testCase("damBreakTiny"), "damBreakTiny");
    ASSERT_EQ(c.blockParticles().exitCode, 0);
    const std::string xdmfBefore = readText(c / "damBreakTiny.xdmf");
    const AppResult r = c.sphFsiFoam({"-benchmark", "5"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("\n  particles               560\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n  steps                   5\n"), std::string::npos) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\n  particle-steps/s        [0-9.]+e\\+[0-9]+\n"))) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\n  device memory           [1-9][0-9]* bytes \\([0-9.]+ bytes/particle\\)\n")))
        << r.out;
    // stage shares: the weakly compressible stages, adding up to 100 %
    const std::size_t at = r.out.find("stage shares");
    ASSERT_NE(at, std::string::npos) << r.out;
    std::istringstream lines(r.out.substr(r.out.find('\n', at) + 1));
    double total = 0;
    std::vector<std::string> stages;
    std::string name, percent;
    double share = 0;
    while (lines >> name >> share >> percent && percent == "%")
    {
        stages.push_back(name);
        total += share;
    }
    EXPECT_NEAR(total, 100.0, 0.5) << r.out;
    for (const char* stage : {"neighbourSearch", "integration", "equationOfState", "fluidRates"})
        EXPECT_NE(std::find(stages.begin(), stages.end(), stage), stages.end()) << stage << " missing:\n" << r.out;
    EXPECT_EQ(c.times(), std::vector<std::string>{"0"});
    EXPECT_EQ(readText(c / "damBreakTiny.xdmf"), xdmfBefore);
    EXPECT_NE(r.out.find("\nEnd\n"), std::string::npos);
}
