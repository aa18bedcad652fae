// The fluid-structure coupling of the paper's section 4 in the engine (CPU
// backend): a block of water thrown at a block of structure particles, no
// gravity and no walls. Eqs. (23)-(24) are equal and opposite pair by pair, so
// the total momentum of water and structure must stay what it was; the
// structure's own forces are switched off (E of 1 Pa, no artificial viscosity,
// pressure or hourglass control) because the corrected-gradient solid alone is
// not exactly conservative (solidEngineTest.cpp).
#include "couplingScene.H"
#include <gtest/gtest.h>
#include <cstdio>

using namespace sph;
using namespace sph::test;
using namespace sph::test::coupling;


// Momentum exchanged between the water and the structure sums to zero: after
// 40 steps the structure has taken a good part of the water's momentum, and the
// total has changed only by round-off.
TEST(CouplingEngine, MomentumExchangedBetweenWaterAndStructureSumsToZero)
{
    const SolverSettings s = coupledSettings();
    const ParticleFields f = waterAndStructure();
    const PhaseSplit before = splitByPhase(f);
    const double dt = 0.25 * s.h() / c0;
    auto engine = runSteps(s, f, dt, 40);
    ASSERT_FALSE(engine->fault());
    const PhaseSplit after = splitByPhase(downloadById(*engine));
    const Vec3T<double> total0 = before.water.linear + before.structure.linear;
    const Vec3T<double> total = after.water.linear + after.structure.linear;
    const double scale = before.water.momentumScale;
    std::printf("structure took %.3g of the water's momentum; |P - P0| / P0 = %.3g\n",
                after.structure.linear.x / total0.x, norm(total - total0) / scale);
    // the structure is pushed along +x, and visibly
    EXPECT_GT(after.structure.linear.x, 0.05 * total0.x);
    EXPECT_LT(std::abs(after.structure.linear.y) + std::abs(after.structure.linear.z), 1e-3 * total0.x);
    // sum m v is conserved to round-off (single precision: ~1e-7 per operation)
    EXPECT_LT(norm(total - total0), (sizeof(real) == 4 ? 1e-4 : 1e-10) * scale);
}

// The fluidForce field is the force of eq. (24), the one that moves the
// structure: Algorithm 1 gives v^{n+1} = v^n + dt a^{n+1/2}, so over one step
// the structure's momentum (its own forces are off here) changes by dt times
// the force of the corrector's evaluation, the fluidForce written last.
TEST(CouplingEngine, FluidForceFieldIsTheForceOnTheStructure)
{
    const SolverSettings s = coupledSettings();
    const double dt = 0.25 * s.h() / c0;
    auto engine = runSteps(s, waterAndStructure(), dt, 3);
    ASSERT_FALSE(engine->fault());
    const PhaseSplit a = splitByPhase(downloadById(*engine));
    engine->step(dt);
    const PhaseSplit b = splitByPhase(downloadById(*engine));
    const Vec3T<double> rate = (b.structure.linear - a.structure.linear) * (1 / dt);
    std::printf("d(sum m v)/dt of the structure %.5g N, fluidForce of the corrector %.5g N\n", rate.x,
                b.fluidForce.x);
    ASSERT_GT(b.fluidForce.x, 0);  // the water pushes the structure along +x
    EXPECT_NEAR(rate.x, b.fluidForce.x, 1e-3 * b.fluidForce.x);
}

// A scene without water allocates no coupling field; one with water and
// structure has both.
TEST(CouplingEngine, CouplingFieldsOnlyInScenesWithWaterAndStructure)
{
    SolverSettings solidOnly = coupledSettings();
    ParticleFields f = solidBlock(side, side, side, dp, Vec3T<double>(0, 0, 0), rhoStructure);
    for (std::size_t i = 0; i < f.count(); ++i) f.get<std::int32_t>(fieldName::material)[i] = 1;
    ParticleFields out;
    runSteps(solidOnly, f, 1e-5, 1)->download(out);
    EXPECT_FALSE(out.has(fieldName::fluidForce));
    EXPECT_FALSE(out.has(fieldName::structureAcceleration));
    runSteps(coupledSettings(), waterAndStructure(), 1e-5, 1)->download(out);
    EXPECT_TRUE(out.has(fieldName::fluidForce));
    EXPECT_TRUE(out.has(fieldName::structureAcceleration));
}
