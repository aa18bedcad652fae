// Device-memory estimate, stable time step and report tables of a generated case.
#include "particleGeneration/caseSummary.H"
#include "particleGeneration/generateParticles.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace sph;

namespace
{
BlockParticlesSpec waterAndGate()
{
    BlockParticlesSpec s;
    s.dp = 0.1;
    s.domain = Box{Point(-1, -1, -1), Point(2, 2, 2)};
    s.gravity = Point(0, 0, -9.81);
    s.materials.push_back(MaterialSpec{"water", MaterialType::fluid, 1000, 20, 1e-3, 0, 0, {}});
    s.materials.push_back(MaterialSpec{"rubber", MaterialType::solid, 1100, 0, 0, 12e6, 0.45, {}});
    s.fluids.push_back(FluidBlockSpec{"column", Box{Point(0, 0, 0), Point(1, 0.5, 0.3)}, "water", {}, {}});
    return s;
}
}

TEST(CaseSummary, deviceMemoryEstimateCountsFieldsAndGrid)
{
    const GeneratedCase g = generateParticles(waterAndGate());
    const DeviceMemoryEstimate m = estimateDeviceMemory(g);
    EXPECT_EQ(m.particles, 150u);
    // position, velocity (3 real each), density, pressure, mass (real), kind (1), body, material, tag (4), id (8)
    EXPECT_EQ(m.fieldBytesPerParticle, 9 * sizeof(real) + 21);
    EXPECT_EQ(m.cells, 12u * 12u * 12u);  // ceil(3 / 0.26) per axis
    EXPECT_EQ(m.total(), 150 * (9 * sizeof(real) + 21 + 16) + 1728 * 8);
}

TEST(CaseSummary, stableTimeStepOfFluidOnly)
{
    const BlockParticlesSpec s = waterAndGate();
    const StableTimeStep dt = stableTimeStep(s, generateParticles(s));
    EXPECT_DOUBLE_EQ(dt.cMax, 20);
    EXPECT_DOUBLE_EQ(dt.acoustic, 0.25 * 0.13 / 20);
    EXPECT_DOUBLE_EQ(dt.viscous, 0.125 * 0.13 * 0.13 * 1000 / 1e-3);
    EXPECT_DOUBLE_EQ(dt.bodyForce, 0.25 * std::sqrt(0.13 / 9.81));
    EXPECT_DOUBLE_EQ(dt.limit(), dt.acoustic);
}

TEST(CaseSummary, solidPWaveSpeedRaisesCmax)
{
    BlockParticlesSpec s = waterAndGate();
    SolidBlockSpec gate;
    gate.name = "gate";
    gate.box = Box{Point(1, 0, 0), Point(1.2, 0.5, 0.3)};
    gate.material = "rubber";
    s.solids.push_back(gate);
    const StableTimeStep dt = stableTimeStep(s, generateParticles(s));
    const double c = std::sqrt(12e6 * 0.55 / (1.45 * 0.1 * 1100));  // about 203 m/s
    EXPECT_NEAR(dt.cMax, c, 1e-9 * c);
    EXPECT_NEAR(dt.acoustic, 0.25 * 0.13 / c, 1e-12);
}

TEST(CaseSummary, tablesListKindsBodiesAndWarnings)
{
    BlockParticlesSpec s = waterAndGate();
    s.voids.push_back(VoidSpec{"nothing", Box{Point(1.5, 1.5, 1.5), Point(1.6, 1.6, 1.6)}, {}});
    const std::string t = particleTables(generateParticles(s));
    EXPECT_NE(t.find("    fluid             150"), std::string::npos) << t;
    EXPECT_NE(t.find("    solid               0"), std::string::npos) << t;
    EXPECT_NE(t.find("column"), std::string::npos) << t;
    EXPECT_NE(t.find("--> Warning: void 'nothing' removes no particle"), std::string::npos) << t;
}
