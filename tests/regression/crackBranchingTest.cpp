// Coarse crack-branching plate (tutorials/crackBranching3D at dp = 1 mm, the
// first 40 us) through sphFsiFoam and crackSample as a user runs them: the
// crack starts at the notch tip in the time window of the paper's coarse
// runs and the damage stays on the crack line instead of spreading through
// the plate (which it did without hourglass control: 81% of the particles
// damaged at 100 us).
#include "regressionCase.H"
#include "caseIO/stateFile.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace sph;
using namespace sph::regression;

TEST(CrackBranching, CoarsePlateCracksAtTheNotchTip)
{
    const double dp = 1e-3, H = 0.04, notchTip = 0.05;
    const std::string c = solvedTutorial("crackBranching3D", "crackBranching",
                                         {{"system/blockParticlesDict", "dp", "0.001"},
                                          {"system/controlDict", "endTime", "4e-05"}},
                                         {SPH_CRACKSAMPLE_EXE});

    // measured: initiation at 14 us (2026-12-15; the paper: 22 us at dp = 0.5 mm, 14 us at 0.25 mm)
    const auto summary = readKeyValueLines(c + "/postProcessing/crackSample/0/crackSample.summary");
    ASSERT_TRUE(summary.count("initiationTime"));
    ASSERT_NE(summary.at("initiationTime"), "none");
    const double initiation = std::stod(summary.at("initiationTime"));
    std::printf("initiation at %g s\n", initiation);
    EXPECT_GE(initiation, 1e-5);
    EXPECT_LE(initiation, 3e-5);

    // at 40 us: a crack of a few percent of the particles, on the notch line, ahead of the tip
    const ParticleFields f = readState(latestStatePath(c));
    const std::size_t n = f.count();
    const real* D = f.get<real>(fieldName::damage);
    const real* x = f.get<real>(fieldName::position);
    std::size_t damaged = 0, nearLine = 0, ahead = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!(D[i] > 0)) continue;
        ++damaged;
        if (std::abs(x[n + i] - H / 2) < 4 * dp) ++nearLine;
        if (x[i] > notchTip - dp) ++ahead;
    }
    std::printf("40 us: %zu of %zu particles damaged, %zu within 4 dp of the notch line, %zu ahead of its tip\n",
                damaged, n, nearLine, ahead);
    EXPECT_GT(damaged, 20u);
    EXPECT_LT(double(damaged) / double(n), 0.03);          // measured 1.1 % (174 particles)
    EXPECT_GT(double(nearLine) / double(damaged), 0.8);
    EXPECT_GT(double(ahead) / double(damaged), 0.9);
    std::filesystem::remove_all(c);
}
