// The dam break on an elastic obstacle of Walhorn et al. (2005)
// (tutorials/elasticObstacle, the paper's section 5.4), coarse and narrow
// enough for CI: dp = 4 mm (the obstacle 3 particles thick), a slice 4 dp
// wide that is periodic across its width (domain { periodic (y); }: the
// plane flow of the references, without the side walls), maxCo 0.5, to
// 0.3 s, no laminar viscous stress (viscosity none, as in the breaking
// obstacle's test: water's mu is negligible beside the artificial viscosity
// at this dp), one thread, the tutorial's schemes otherwise. probeHistory's
// peak of the top upstream corner's horizontal displacement, against the
// references' 0.041-0.049 m at 0.235 s. Measured (FP32, CPU, 2026-12-21):
// 0.0741 m at 0.250 s (0.0745 m before the water was sorted apart from the
// walls, 0.0729 m with the tutorial's laminar stress) since the obstacle's springs join across the periodic faces (an
// obstacle infinite across the slice); 0.0682 m at 0.225 s (3 313 steps)
// before, with free faces there. The same slice between no-slip side
// walls (the CI variant until then, 1.9 times the cost per step) gave
// 0.0573 m at 0.280 s: the walls 16
// mm apart held the water back; the tutorial at dp = 2.4 mm, 48 mm wide, on
// an H100 gave 0.0520 m at 0.245 s: an obstacle 3 particles thick bends
// more. The band 0.035-0.09 m at 0.20-0.30 s fails an obstacle that does not
// move, moves upstream or is twice too stiff or too soft (the deflection of
// a cantilever under a given load goes as 1/E).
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
                                          {"system/blockParticlesDict", "domain/min", "(-0.02 0 -0.02)"},
                                          {"system/blockParticlesDict", "domain/max", "(0.604 0.016 0.6)"},
                                          {"system/blockParticlesDict", "domain/periodic", "(y)"},
                                          {"system/probeHistoryDict", "W", "0.016"},
                                          {"system/sphSchemes", "viscosity/type", "none"},
                                          {"system/controlDict", "maxCo", "0.5"},
                                          {"system/controlDict", "endTime", "0.3"}},
                                         {SPH_PROBEHISTORY_EXE});
    const std::string metric = c + "/postProcessing/topCornerMeduri/topCornerMeduri.metric";
    const double peak = metricValue(metric, "peak"), time = metricValue(metric, "time");
    std::printf("top corner: peak dx %.4f m at %.3f s (references 0.041-0.049 m at 0.235 s)\n", peak, time);
    EXPECT_GT(peak, 0.035);
    EXPECT_LT(peak, 0.09);
    EXPECT_GT(time, 0.20);
    EXPECT_LT(time, 0.30);
    std::filesystem::remove_all(c);
}
