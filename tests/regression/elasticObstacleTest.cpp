// The dam break on an elastic obstacle of Walhorn et al. (2005)
// (tutorials/elasticObstacle, the paper's section 5.4), coarse and narrow
// enough for CI: dp = 4 mm (the obstacle 3 particles thick), the width cut to
// 4 dp, maxCo 0.5, to 0.3 s, one thread, the tutorial's schemes otherwise.
// probeHistory's peak of the top upstream corner's horizontal displacement,
// against the references' 0.041-0.049 m at 0.235 s. Measured (FP32, CPU,
// 2026-12-15): 0.0573 m at 0.280 s; the tutorial at dp = 2.4 mm on an H100
// gave 0.0520 m at 0.245 s: an obstacle 3 particles thick bends more and
// later. The band 0.035-0.075 m at 0.22-0.32 s fails an obstacle that does
// not move, moves upstream or is twice too stiff or too soft (the deflection
// of a cantilever under a given load goes as 1/E).
#include "regressionCase.H"
#include <gtest/gtest.h>
#include <filesystem>
#include <string>

using namespace sph;
using namespace sph::regression;

TEST(ElasticObstacle, CoarseObstacleBendsLikeTheReferences)
{
    const std::string c = solvedTutorial("elasticObstacle", "elasticObstacleCoarse",
                                         {{"system/blockParticlesDict", "dp", "0.004"},
                                          {"system/blockParticlesDict", "W", "0.016"},
                                          {"system/probeHistoryDict", "W", "0.016"},
                                          {"system/controlDict", "maxCo", "0.5"},
                                          {"system/controlDict", "endTime", "0.3"}},
                                         {SPH_PROBEHISTORY_EXE});
    const std::string metric = c + "/postProcessing/topCornerMeduri/topCornerMeduri.metric";
    const double peak = metricValue(metric, "peak"), time = metricValue(metric, "time");
    std::printf("top corner: peak dx %.4f m at %.3f s (references 0.041-0.049 m at 0.235 s)\n", peak, time);
    EXPECT_GT(peak, 0.035);
    EXPECT_LT(peak, 0.075);
    EXPECT_GT(time, 0.22);
    EXPECT_LT(time, 0.32);
    std::filesystem::remove_all(c);
}
