// The rubber gate of Antoci et al. (2007) (tutorials/rubberGate, the paper's
// section 5.3), coarse and narrow enough for CI: dp = 2.5 mm (the gate 2
// particles thick), a slice 4 dp wide that is periodic across its width (no
// side walls), the domain to x = 0.25 m, the first 0.04 s, maxCo 0.5, no
// laminar viscous stress (viscosity none: water's mu = 1e-3 Pa s is about
// 200 times below the artificial viscosity's beta1 c0 h / 10 here), one
// thread, the tutorial's schemes otherwise (conservative momentum form,
// solid sub-cycling): 11 476 particles, 505 steps. Both changes together
// (2026-12-21) moved the free end by at most 0.01 mm at 0.01-0.04 s.
// Checked on the written states:
//   - the free end (the gate particle nearest the middle of its lower edge)
//     moves downstream and a little up, by about what the experiment shows at
//     0.04 s: 11.7 mm horizontally (linear between its frames at 0.0024 s and
//     0.0436 s). Measured (FP32, 2026-12-21): 13.7 mm, up 1.5 mm since the
//     gate's springs join across the periodic faces (15.1 mm, up 2.0 mm, 1 010
//     steps, with free faces at the seam before); the same slice between
//     side walls (52 882 particles, the CI variant until then) gave 14.2 mm,
//     up 1.7 mm. The band 7-18 mm fails a
//     gate that does not move, moves the wrong way or twice as far;
//   - no water particle crosses the gate: none lies inside the gate or
//     downstream of it above its free end (the count).
#include "regressionCase.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace sph;
using namespace sph::regression;

namespace
{
constexpr double dp = 0.0025, width = 4 * dp;
constexpr double gateX = 0.1, gateThickness = 0.005;

// replaces the one occurrence of `from` in the file by `to` (the entries set
// here are variables that the file's #remove drops, so setEntry cannot)
void replaceOnce(const std::string& file, const std::string& from, const std::string& to)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const std::size_t at = s.find(from);
    ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << file;
    s.replace(at, from.size(), to);
    std::ofstream(file) << s;
}

struct Vec
{
    double x, y, z;
};
Vec positionOf(const ParticleFields& f, std::size_t i)
{
    const real* x = f.get<real>(fieldName::position);
    const std::size_t n = f.count();
    return {x[i], x[n + i], x[2 * n + i]};
}

std::size_t indexOfId(const ParticleFields& f, std::int64_t id)
{
    const std::int64_t* ids = f.get<std::int64_t>(fieldName::id);
    for (std::size_t i = 0; i < f.count(); ++i)
        if (ids[i] == id) return i;
    return f.count();
}

// water particles inside the gate or downstream of it above its free end
// (zEnd): for each water particle, the unclamped gate particles within dp of
// its height give the gate's faces there
std::size_t crossed(const ParticleFields& f, double zEnd)
{
    const std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    const std::int32_t* tag = f.get<std::int32_t>(fieldName::tag);
    std::vector<Vec> gate, water;
    for (std::size_t i = 0; i < f.count(); ++i)
    {
        if (kind[i] == std::int8_t(ParticleKind::solid) && !(tag[i] & tagClamped)) gate.push_back(positionOf(f, i));
        if (kind[i] == std::int8_t(ParticleKind::fluid)) water.push_back(positionOf(f, i));
    }
    std::size_t count = 0;
    for (const Vec& w : water)
    {
        if (w.z < zEnd + dp) continue;  // under the free end: the way out
        double faceUp = std::numeric_limits<double>::infinity(), faceDown = -faceUp;
        for (const Vec& p : gate)
            if (std::abs(p.z - w.z) < dp)
            {
                faceUp = std::min(faceUp, p.x);
                faceDown = std::max(faceDown, p.x);
            }
        if (faceDown >= faceUp && w.x > faceUp) ++count;  // inside or beyond the gate at its height
    }
    return count;
}
}

TEST(RubberGate, CoarseGateOpensLikeTheExperimentAndHoldsTheWater)
{
    const std::string c = copyTutorial("rubberGate", "rubberGateCoarse");
    const std::string blocks = c + "/system/blockParticlesDict";
    replaceOnce(blocks, "dp      0.001;", "dp      0.0025;");
    replaceOnce(blocks, "W       0.05;", "W       0.01;");
    // the slice periodic across its width: no side walls (domain { periodic (y); })
    replaceOnce(blocks, "min (-0.01 -0.01 -0.01);", "min (-0.01 0 -0.01);");
    replaceOnce(blocks, "max (0.5 #eval{ $W + 0.01 } 0.2);", "max (0.25 $W 0.2);\n    periodic (y);");
    setEntry(c + "/system/controlDict", "endTime", "0.04");
    setEntry(c + "/system/controlDict", "writeInterval", "0.01");
    setEntry(c + "/system/controlDict", "maxCo", "0.5");
    setEntry(c + "/system/sphSchemes", "viscosity/type", "none");
    const RunResult b = runOnCase(SPH_BLOCKPARTICLES_EXE, c);
    ASSERT_EQ(b.exitCode, 0) << b.output;
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ASSERT_NE(r.output.find("Solid sub-cycling"), std::string::npos) << r.output;

    // the free end at t = 0: the gate particle nearest (gateX + l/2, W/2, 0)
    const ParticleFields f0 = readState(c + "/0/particles.h5");
    const std::int8_t* kind = f0.get<std::int8_t>(fieldName::kind);
    std::size_t end = f0.count();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < f0.count(); ++i)
    {
        if (kind[i] != std::int8_t(ParticleKind::solid)) continue;
        const Vec p = positionOf(f0, i);
        const double d = std::hypot(p.x - (gateX + gateThickness / 2), p.y - width / 2, p.z);
        if (d < best) best = d, end = i;
    }
    ASSERT_LT(end, f0.count());
    const std::int64_t endId = f0.get<std::int64_t>(fieldName::id)[end];
    const Vec x0 = positionOf(f0, end);

    double dx = 0, dz = 0, previous = 0;
    int states = 0;
    for (const auto& [t, name] : listTimes(c))
    {
        if (t <= 0) continue;
        const ParticleFields f = readState(stateFilePath(c, name));
        const std::size_t i = indexOfId(f, endId);
        ASSERT_LT(i, f.count()) << "the free end left the state at t = " << t;
        const Vec x = positionOf(f, i);
        dx = x.x - x0.x;
        dz = x.z - x0.z;
        const std::size_t n = crossed(f, x.z);
        std::printf("t = %.3f s: free end dx = %.5f m, dz = %.5f m; water across the gate: %zu\n", t, dx, dz, n);
        EXPECT_EQ(n, 0u) << "water particles crossed the gate at t = " << t;
        EXPECT_GE(dx, previous - 1e-4) << "the free end went back upstream at t = " << t;
        previous = dx;
        ++states;
    }
    EXPECT_EQ(states, 4);
    EXPECT_GT(dx, 0.007);
    EXPECT_LT(dx, 0.018);
    EXPECT_GT(dz, 0);
    EXPECT_LT(dz, 0.005);
    std::filesystem::remove_all(c);
}
