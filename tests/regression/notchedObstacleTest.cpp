// The pre-notched obstacle (tutorials/notchedObstacle, the paper's section
// 5.6: failure strain 0.01, a pre-crack 8 mm deep 25 mm above the floor),
// coarse and narrow enough for CI: dp = 5 mm (the obstacle 6 particles
// thick, the pre-crack 2 particles deep), a slice 4 dp wide that is periodic
// across its width (no side walls, as the periodic slice at the tutorial's
// dp that meets both of the paper's times, docs/validation.md), maxCo 0.5,
// no laminar viscous stress (as in the other coupled CI variants), one
// thread, to 0.175 s; then crackSample. Measured on this slice (CPU,
// 2026-12-22, nineteenth session): springs at the pre-crack break from
// 0.15 s, crack growth (crackSample's initiation) from 0.16 s (the paper:
// about 0.162 s), 0.0097 m of the 0.022 m ligament at 0.16 s; as the
// ligament parts (0.19 s) the solid's energy audit stops the run, so the
// test ends before that. The bands fail an obstacle that cracks before the
// water has loaded it or not at all, and one that shatters (a crack surface
// of several straight cuts, or many pieces).
#include "regressionCase.H"
#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <string>

using namespace sph;
using namespace sph::regression;

TEST(NotchedObstacle, CoarseSliceCracksFromThePreCrackWhenThePapersDoes)
{
    const std::string c = solvedTutorial("notchedObstacle", "notchedObstacleCoarse",
                                         {{"system/blockParticlesDict", "dp", "0.005"},
                                          {"system/blockParticlesDict", "B", "0.02"},
                                          {"system/blockParticlesDict", "domain/min", "(-0.02 0 -0.02)"},
                                          {"system/blockParticlesDict", "domain/max", "(0.62 0.02 0.6)"},
                                          {"system/blockParticlesDict", "domain/periodic", "(y)"},
                                          {"system/crackSampleDict", "crack/origin", "(0.308 0.01 0.0225)"},
                                          {"system/sphSchemes", "viscosity/type", "none"},
                                          {"system/controlDict", "maxCo", "0.5"},
                                          {"system/controlDict", "endTime", "0.175"}},
                                         {SPH_CRACKSAMPLE_EXE});
    const auto summary = readKeyValueLines(c + "/postProcessing/crackSample/0/crackSample.summary");
    ASSERT_TRUE(summary.count("initiationTime") && summary.count("finalCrackLength") &&
                summary.count("finalCrackArea") && summary.count("finalFragments"));
    ASSERT_NE(summary.at("initiationTime"), "none") << "the pre-crack did not grow by 0.175 s";
    const double initiation = std::stod(summary.at("initiationTime"));
    const double length = std::stod(summary.at("finalCrackLength"));
    const double area = std::stod(summary.at("finalCrackArea"));
    const int pieces = std::stoi(summary.at("finalFragments"));
    const double straightCut = 0.022 * 0.02;  // the ligament across the slice's width
    std::printf("crack growth from %.4f s (paper about 0.162 s), %.4f m of the 0.022 m ligament at 0.175 s; "
                "crack surface %.3g m^2 (%.2f straight cuts), %d piece(s)\n",
                initiation, length, area, area / straightCut, pieces);
    EXPECT_GT(initiation, 0.13);
    EXPECT_LT(initiation, 0.175);
    EXPECT_GT(length, 0.005);          // the crack has grown (the measure stops at the far face)
    EXPECT_LT(area, 3 * straightCut);  // one crack, not a shattered obstacle
    EXPECT_LE(pieces, 2);
    std::filesystem::remove_all(c);
}
