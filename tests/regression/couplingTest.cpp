// The fluid-structure coupling of the paper's section 4 on small cases of
// tests/regression/cases, run with the real executables:
//   submergedBlock  a block held fixed under water at rest must feel
//                   Archimedes' force rho g V (within 2 %);
//   elasticLayer    a water column at rest on an elastic layer: the water
//                   stays at rest and the layer's top sinks by its static
//                   compression.
// Both are periodic along x and y: laterally infinite, without side walls.
#include "regressionCase.H"
#include "caseIO/stateFile.H"
#include "caseIO/timeDirectories.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace sph;
using namespace sph::regression;

namespace
{
constexpr double rhoWater = 1000, g = 9.81;

// the written states after t = 0, in time order
std::vector<std::pair<double, ParticleFields>> writtenStates(const std::string& caseDir)
{
    std::vector<std::pair<double, ParticleFields>> states;
    for (const auto& [t, name] : listTimes(caseDir))
        if (t > 0) states.emplace_back(t, readState(stateFilePath(caseDir, name)));
    return states;
}

}

// tests/regression/cases/submergedBlock: a block 0.04 x 0.04 x 0.03 m (8 x 8 x 6
// particles, twice as dense as water) clamped whole, its top 0.04 m under the
// surface of water at rest, water on all its sides (a cell of 14 x 14 dp
// periodic along x and y); no water particle may get into it. The sum of the
// fluidForce field over the block is the water's force, eq. (24). Measured
// (FP32, dp = 5 mm, h = 1.5 dp, 2026-12-21), states every 0.01 s to 0.06 s:
// F_z = 0.4646-0.4774 N against rho g V = 0.4709 N (mean -0.3 %), |F_x|,
// |F_y| < 2e-5 N (in the walled tank of 20 x 16 dp to 0.1 s: 0.4660-0.4750 N,
// mean +0.1 %; 3.7 times the run time). The bounds:
// the mean within 2 % (the target), each state within 3 % (the
// column's acoustic ringing), the horizontal force below 1 % of rho g V. With
// the structure's own mass in eqs. (23)-(24) instead of rho_a V_a the force
// would be twice as large; with a wrong sign it would point down.
TEST(Coupling, SubmergedBlockFeelsArchimedesForce)
{
    const std::string c = solvedTestCase("submergedBlock", "submergedBlock");
    const double V = 0.04 * 0.04 * 0.03, archimedes = rhoWater * g * V;
    double sum = 0;
    int states = 0;
    for (const auto& [t, s] : writtenStates(c))
    {
        const std::size_t n = s.count();
        ASSERT_TRUE(s.has(fieldName::fluidForce));
        const real* F = s.get<real>(fieldName::fluidForce);
        const real* x = s.get<real>(fieldName::position);
        const std::int8_t* kind = s.get<std::int8_t>(fieldName::kind);
        double Fx = 0, Fy = 0, Fz = 0;
        int inside = 0;  // water particles in the block (its box less half a spacing)
        for (std::size_t i = 0; i < n; ++i)
        {
            if (kind[i] == std::int8_t(ParticleKind::fluid))
                inside += x[i] > 0.0325 && x[i] < 0.0675 && x[n + i] > 0.0225 && x[n + i] < 0.0575 &&
                          x[2 * n + i] > 0.0325 && x[2 * n + i] < 0.0575;
            if (kind[i] != std::int8_t(ParticleKind::solid)) continue;
            Fx += F[i];
            Fy += F[n + i];
            Fz += F[2 * n + i];
        }
        std::printf("t %.3f  F (%.4g %.4g %.5g) N, rho g V %.5g N\n", t, Fx, Fy, Fz, archimedes);
        EXPECT_NEAR(Fz, archimedes, 0.03 * archimedes) << "t = " << t;
        EXPECT_LT(std::hypot(Fx, Fy), 0.01 * archimedes) << "t = " << t;
        EXPECT_EQ(inside, 0) << "water particles inside the block at t = " << t;
        sum += Fz;
        ++states;
    }
    ASSERT_GE(states, 5);
    EXPECT_NEAR(sum / states, archimedes, 0.02 * archimedes);
    std::filesystem::remove_all(c);
}

namespace
{
struct LayerResult
{
    double topSink = 0;    // mean z-displacement of the layer's top particles, averaged over the states
    double analytic = 0;   // the static value there
    double fluidSpeed = 0; // largest water speed of the last state
};

// tests/regression/cases/elasticLayer with the given form of eq. (22)
LayerResult elasticLayer(const std::string& momentumForm)
{
    const std::string c = copyTestCase("elasticLayer", "elasticLayer-" + momentumForm);
    // merged into the solid dictionary of the defaults the file includes
    std::ofstream(c + "/system/sphSchemes", std::ios::app) << "\nsolid { momentum { type " << momentumForm << "; } }\n";
    const RunResult b = runOnCase(SPH_BLOCKPARTICLES_EXE, c);
    EXPECT_EQ(b.exitCode, 0) << b.output;
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    // uniaxial stress (nu = 0) under the water's pressure p = rho_w g H and the
    // layer's own weight, fixed at z = 0 (the clamped part below):
    //   u_z(z) = -[p z + rho_s g (T z - z^2 / 2)] / E
    constexpr double dp = 0.005, H = 0.1, T = 0.02, E = 2e5, rhoLayer = 1000;
    const double zTop = T - dp / 2;
    LayerResult res;
    res.analytic = -(rhoWater * g * H * zTop + rhoLayer * g * (T * zTop - zTop * zTop / 2)) / E;
    int states = 0;
    for (const auto& [t, s] : writtenStates(c))
    {
        if (t < 0.03 - 1e-9) continue;  // the first ringing of the sudden load
        const std::size_t n = s.count();
        const real* x = s.get<real>(fieldName::position);
        const real* X = s.get<real>(fieldName::referencePosition);
        const real* v = s.get<real>(fieldName::velocity);
        const std::int8_t* kind = s.get<std::int8_t>(fieldName::kind);
        double sum = 0, speed = 0;
        int count = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            if (kind[i] == std::int8_t(ParticleKind::fluid))
            {
                speed = std::max(speed, std::sqrt(double(v[i]) * v[i] + double(v[n + i]) * v[n + i] +
                                                  double(v[2 * n + i]) * v[2 * n + i]));
                EXPECT_GT(x[2 * n + i], T - dp / 2) << "a water particle went into the layer at t = " << t;
            }
            // every top particle: the layer is periodic along x and y
            if (kind[i] != std::int8_t(ParticleKind::solid) || std::abs(X[2 * n + i] - zTop) > 1e-3 * dp) continue;
            sum += x[2 * n + i] - X[2 * n + i];
            ++count;
        }
        EXPECT_EQ(count, 32) << "t = " << t;
        res.topSink += sum / count;
        res.fluidSpeed = speed;
        ++states;
    }
    EXPECT_GE(states, 5);
    res.topSink /= states;
    std::printf("momentum %s: top of the layer sinks %.4g m, static value %.4g m (ratio %.3f); water speed %.3g m/s\n",
                momentumForm.c_str(), res.topSink, res.analytic, res.topSink / res.analytic, res.fluidSpeed);
    std::filesystem::remove_all(c);
    return res;
}
}

// tests/regression/cases/elasticLayer: water 0.1 m deep on a layer 0.02 m
// thick (4 particles, E = 2e5 Pa, nu = 0), a cell of 8 x 4 dp periodic along
// x and y (the layer's springs join across the periodic faces), states every
// 0.01 s from 0.03 to 0.1 s. The water must stay at rest (below 2 % of
// sqrt(g H) = 1 m/s) and above the layer (no water particle below the
// centres of its top particles), and the layer's top (all 32 particles)
// sink by the static compression. Measured (FP32, dp = 5 mm, 2026-12-21;
// in the walled tank of 20 x 12 dp before, the middle 8 x 4 particles):
//   momentum conservative: 1.13 x the static value, water speed 0.005 m/s
//     (walled: 1.14 x; the odd-even ripple of the layers' strains and the
//     soft junction with the clamped part);
//   momentum paper (eq. 22 with B_i on both stress terms, the default): 0.72 x,
//     water speed 0.016 m/s (walled: 0.69 x, 0.013 m/s).
//     The paper's form is not momentum conserving where B_i != B_j: at the
//     loaded surface part of the water's load is lost (solid/solidMomentum.H).
// The bounds: 0.85-1.3 for the conservative form, 0.55-0.85 for the paper's
// (a load that is not transmitted at all, or twice, fails both).
TEST(Coupling, ElasticLayerUnderWaterSinksByItsStaticCompressionConservativeForm)
{
    const LayerResult r = elasticLayer("conservative");
    EXPECT_GT(r.topSink / r.analytic, 0.85);
    EXPECT_LT(r.topSink / r.analytic, 1.3);
    EXPECT_LT(r.fluidSpeed, 0.02);
}

TEST(Coupling, ElasticLayerUnderWaterLosesPartOfTheLoadWithThePapersForm)
{
    const LayerResult r = elasticLayer("paper");
    EXPECT_GT(r.topSink / r.analytic, 0.55);
    EXPECT_LT(r.topSink / r.analytic, 0.85);
    EXPECT_LT(r.fluidSpeed, 0.02);
}
