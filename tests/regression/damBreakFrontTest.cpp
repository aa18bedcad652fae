// Coarse 3D dam break (tutorials/damBreak3D at dp = a/10, 0.1 s) against the
// Martin & Moyce (1952) surge front (tests/regression/data, copied from the
// project's validation set). The front is the 99.5th percentile of the fluid
// particles' x (the few droplets that run ahead of the front do not count).
#include "regressionCase.H"
#include "stateMetrics.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace sph;
using namespace sph::regression;

TEST(DamBreak, SurgeFrontFollowsMartinMoyce)
{
    const double a = 0.05715, g = 9.81, dp = a / 10;
    // Measured (single precision): the front leads the data by 0.05-0.07 in Z at
    // T = 1.3-1.85 (0.5-0.7 dp; SPH fronts run slightly ahead of the experiment, whose
    // gate took time to lift). At maxCo 0.5 (2026-12-21): Z = 1.598, 1.793,
    // 1.993, 2.192 at T = 1.30-1.85, the maxCo 0.25 values to 0.001.
    // Band: 1 dp (0.1 in Z) behind to 2 dp ahead.
    constexpr double bandBelow = 0.1, bandAbove = 0.2;
    const auto table = readMartinMoyce(std::string(SPH_TEST_DATA_DIR) +
                                       "/data/martin_moyce_1952_surge_front_tabulated_a2.25in_n2_2.csv");
    const std::string c = copyTutorial("damBreak3D", "damBreak");
    setEntry(c + "/system/blockParticlesDict", "dp", std::to_string(dp));
    setEntry(c + "/system/controlDict", "endTime", "0.1");
    setEntry(c + "/system/controlDict", "deltaT", "8e-5");  // the first step; acoustic limit 0.25 h / c0 = 9.3e-5 s
    // maxCo 0.5: half the steps of the tutorial's 0.25, the same front
    // (docs/tradeoffs.md: front RMS 0.0764 for both at dp 0.0058)
    setEntry(c + "/system/controlDict", "maxCo", "0.5");
    setEntry(c + "/system/controlDict", "writeInterval", "0.01");
    ASSERT_EQ(runOnCase(SPH_BLOCKPARTICLES_EXE, c).exitCode, 0);
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    int compared = 0;
    for (const auto& [t, name] : listTimes(c))
    {
        const double T = t * std::sqrt(2 * g / a);
        if (T < 1.19 || T > 1.9) continue;  // the front has formed and is well inside the table
        const double Z = surgeFront(readState(stateFilePath(c, name)), 0.995) / a;
        const double Zexp = martinMoyceFront(table, T);
        std::printf("t = %.3f s  T = %.3f  Z = %.3f  Martin & Moyce %.3f\n", t, T, Z, Zexp);
        EXPECT_GT(Z, Zexp - bandBelow) << "t = " << t;
        EXPECT_LT(Z, Zexp + bandAbove) << "t = " << t;
        ++compared;
    }
    EXPECT_GE(compared, 3);
    std::filesystem::remove_all(c);
}
