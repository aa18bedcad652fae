// The elastic obstacle with brittle fracture (tutorials/breakingObstacle,
// failure strain 0.09), coarse and narrow enough for CI: dp = 4 mm (the
// obstacle 3 particles thick), the width cut to 4 dp, maxCo 0.5, to 0.26 s,
// no laminar viscous stress (viscosity none: water's mu = 1e-3 Pa s is about
// 400 times below the artificial viscosity's beta1 c0 h / 10 at this dp, and
// its velocity-gradient pass is 40 % of the step), one thread; then
// crackSample. Measured (FP32, CPU, 2026-12-21): the first springs break at
// 0.16 s, when the water has just hit (the paper: damage near the fixed end
// from about 0.2 s), and by 0.26 s the root crack is 0.0228 m long (0.0229 m
// before the water was sorted apart from the walls; 0.0194 m with the
// tutorial's laminar stress; 0.0168 m without the solid-wall
// contact), past the obstacle's 0.012 m thickness (the paper: a crack at
// 0.22 s, broken through by 0.25 s). The bands fail a solid that does
// not fracture, one that cracks before the water reaches it, and a crack
// that stops short of the thickness or shatters the obstacle.
// The tutorial breaks its springs on the particles' strain (springStrain
// particleStrain, since 2026-12-22); this copy keeps the spring's own
// elongation: at 3 particles across the obstacle the particles' strain stays
// below 0.09 through 0.36 s (no spring broke; CPU, one thread, 2026-12-22),
// so the copy would not test fracture at all.
#include "regressionCase.H"
#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <string>

using namespace sph;
using namespace sph::regression;

TEST(BreakingObstacle, CoarseObstacleCracksAtItsRootAfterTheImpact)
{
    const std::string c = solvedTutorial("breakingObstacle", "breakingObstacleCoarse",
                                         {{"system/blockParticlesDict", "dp", "0.004"},
                                          {"system/blockParticlesDict", "W", "0.016"},
                                          {"system/crackSampleDict", "crack/origin", "(0.286 0.008 0)"},
                                          {"system/sphSchemes", "viscosity/type", "none"},
                                          {"system/sphSchemes", "solid/springStrain/type", "elongation"},
                                          {"system/controlDict", "maxCo", "0.5"},
                                          {"system/controlDict", "endTime", "0.26"}},
                                         {SPH_CRACKSAMPLE_EXE});
    const auto summary = readKeyValueLines(c + "/postProcessing/crackSample/0/crackSample.summary");
    ASSERT_TRUE(summary.count("initiationTime") && summary.count("finalCrackLength"));
    ASSERT_NE(summary.at("initiationTime"), "none") << "no spring broke by 0.26 s";
    const double initiation = std::stod(summary.at("initiationTime"));
    const double length = std::stod(summary.at("finalCrackLength"));
    std::printf("first broken springs at %.3f s, crack %.4f m long at 0.26 s (thickness 0.012 m)\n", initiation,
                length);
    EXPECT_GT(initiation, 0.13);  // the water reaches the obstacle at about 0.15 s
    EXPECT_LT(initiation, 0.23);
    EXPECT_GT(length, 0.010);
    EXPECT_LT(length, 0.030);
    std::filesystem::remove_all(c);
}
