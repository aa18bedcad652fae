// The pseudo-spring solid in bending (tutorials/oscillatingPlate, conservative
// form of eq. (22)) at the coarsest spacing that still bends, H/4 (704
// particles, 4 across): probeHistory's oscillationPeriod of the tip against
// the Euler-Bernoulli period 0.276874 s of the tutorial's metric. At H/4 the
// scheme is +31 % slow (measured 0.3628 s, CPU, 2026-12-15; +9.2 % at H/8
// and +3.1 % at H/16, docs/validation.md), so the band [+24 %, +38 %] holds
// that figure: a wrong stiffness factor (E or K off by 2 moves the period by
// 41 %) or density, or a wrong sign of a stress term (no oscillation) falls
// outside it. The swing must also keep its amplitude (ratio >= 0.95 over
// the sampled half periods): no spurious damping or growth. At maxCo 0.5
// (the tutorial's 0.25 takes twice the steps for the same period: 12 080
// steps instead of about 24 000, 2026-12-21) the period is 0.362793 s
// (+31.0 %) and the amplitude ratio 0.998.
#include "regressionCase.H"
#include <gtest/gtest.h>
#include <filesystem>
#include <string>

using namespace sph;
using namespace sph::regression;

TEST(OscillatingPlate, CoarsePeriodAndAmplitude)
{
    const std::string c = solvedTutorial("oscillatingPlate", "period",
                                         {{"system/blockParticlesDict", "dp", "0.005"},
                                          {"system/controlDict", "maxCo", "0.5"},
                                          {"system/controlDict", "endTime", "0.6"}},
                                         {SPH_PROBEHISTORY_EXE});
    const std::string metric = c + "/postProcessing/tip/tip.metric";
    const double error = metricValue(metric, "relativeError");
    EXPECT_GT(error, 0.24);
    EXPECT_LT(error, 0.38);
    EXPECT_GE(metricValue(metric, "halfPeriods"), 3);
    EXPECT_GT(metricValue(metric, "amplitudeRatio"), 0.95);
    EXPECT_LT(metricValue(metric, "amplitudeRatio"), 1.05);
    std::filesystem::remove_all(c);
}
