// Solid sub-cycling in the engine (CPU backend; sphSchemes solid { subCycling
// { type heldFluidForce; } }, SphEngine::subCycleSolid): the water steps at its
// own limit and the structure takes k steps of its own inside each half step,
// the water's force held. On the hand-made scene of couplingScene.H:
//   - the exchanged momentum still sums to zero (the held forces give the
//     structure the water's impulse, HeldFluidForce);
//   - with a structure 10 times faster than the water's sound (c_L = 200 m/s,
//     c0 = 20 m/s) the sub-cycled run at the water's step follows the
//     single-step run at the structure's step, and without enough sub-steps
//     it blows up;
//   - with a failure strain the impact breaks about as many springs either way.
#include "couplingScene.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

using namespace sph;
using namespace sph::test;
using namespace sph::test::coupling;

namespace
{
// the coupled scene with a stiff, damped structure: c_L = sqrt(E / rho) = 200 m/s (nu = 0)
SolverSettings stiffStructure(bool subCycled)
{
    SolverSettings s = coupledSettings();
    s.materials[1] = solidMaterial(200.0 * 200.0 * rhoStructure, 0.0, rhoStructure);
    s.solid.beta1 = s.solid.beta2 = 1.5;
    s.solid.gamma = 0.25;
    s.solid.momentum = SolidMomentumForm::conservative;
    s.solid.subCycling = subCycled;
    return s;
}

// broken springs of the structure (bits of brokenSpringMask)
long brokenSprings(const ParticleFields& f)
{
    long n = 0;
    for (std::size_t i = 0; i < f.count(); ++i)
        n += __builtin_popcount(std::uint32_t(f.get<std::int32_t>(fieldName::brokenSpringMask)[i]));
    return n;
}

std::unique_ptr<ParticleEngine> run(const SolverSettings& s, double dt, int steps, int subSteps)
{
    auto engine = makeHostEngine(s, waterAndStructure());
    engine->setSolidSubSteps(subSteps);
    for (int k = 0; k < steps && !engine->fault(); ++k) engine->step(dt);
    return engine;
}

constexpr double speed = 200.0;  // the stiff structure's c_L
}

// The held forces give the structure exactly the impulse the water loses:
// after 40 sub-cycled steps (3 sub-steps per half step) the total momentum has
// changed by round-off only, while the structure took a visible part of it.
TEST(SolidSubCycling, MomentumExchangedStillSumsToZero)
{
    SolverSettings s = coupledSettings();
    s.solid.subCycling = true;
    const double dt = 0.25 * s.h() / c0;
    auto engine = run(s, dt, 40, 3);
    ASSERT_FALSE(engine->fault());
    const PhaseSplit after = splitByPhase(downloadById(*engine));
    const PhaseSplit before = splitByPhase(waterAndStructure());
    const Vec3T<double> total0 = before.water.linear + before.structure.linear;
    const Vec3T<double> total = after.water.linear + after.structure.linear;
    std::printf("structure took %.3g of the momentum; |P - P0| / P0 = %.3g\n", after.structure.linear.x / total0.x,
                norm(total - total0) / total0.x);
    EXPECT_GT(after.structure.linear.x, 0.05 * total0.x);
    EXPECT_LT(norm(total - total0), (sizeof(real) == 4 ? 1e-4 : 1e-10) * total0.x);
}

// A structure whose own limit is 10 times below the water's: the sub-cycled
// run at the water's step (k from the solid's limit) follows the single-step
// run at the structure's step (Algorithm 1 for all, the paper's scheme) in
// the structure's momentum and stress after 6.5 ms; with a single sub-step
// (the solid at 5 times its limit) it blows up.
TEST(SolidSubCycling, FollowsTheSingleStepSchemeAndNeedsItsSubSteps)
{
    const SolverSettings single = stiffStructure(false), sub = stiffStructure(true);
    const double dtWater = 0.25 * single.h() / (c0 + approach);
    const double dtSolid = 0.25 * single.h() / (speed + approach);
    const int ratio = int(std::ceil(dtWater / dtSolid));
    const int steps = 40;
    auto reference = run(single, dtWater / ratio, steps * ratio, 1);
    ASSERT_FALSE(reference->fault());
    const int k = int(std::ceil(0.5 * dtWater / dtSolid));
    auto subCycled = run(sub, dtWater, steps, k);
    ASSERT_FALSE(subCycled->fault());
    const PhaseSplit a = splitByPhase(downloadById(*reference));
    const PhaseSplit b = splitByPhase(downloadById(*subCycled));
    std::printf("single step (dt %.3g s x %d): P_x %.6g, max |S| %.6g Pa\n", dtWater / ratio, steps * ratio,
                a.structure.linear.x, a.maxStress);
    std::printf("sub-cycled (dt %.3g s x %d, %d sub-steps per half): P_x %.6g, max |S| %.6g Pa\n", dtWater, steps, k,
                b.structure.linear.x, b.maxStress);
    EXPECT_NEAR(b.structure.linear.x, a.structure.linear.x, 0.02 * a.structure.linear.x);
    EXPECT_NEAR(b.maxStress, a.maxStress, 0.1 * a.maxStress);
    auto tooFew = run(sub, dtWater, steps, 1);
    EXPECT_TRUE(tooFew->fault().has_value()) << "one sub-step at 5 times the solid's limit stayed stable";
}

// Fracture inside the sub-steps (SolidModel::breakSprings after each): with
// a failure strain of 1e-5 (the peak strain of the impact is about 1.5e-5)
// the single step breaks 1380 spring ends, the same at half its step 1548,
// the sub-cycled run 1338 (FP32, 2026-12-15): the two schemes agree within
// the single step's own dependence on its step; the bound is 15 %. Nearer
// the threshold the count is chaotic (failure strain 1.5e-5: 1238 at the
// solid's step, 0 at half of it).
TEST(SolidSubCycling, BreaksAboutAsManySpringsAsTheSingleStepScheme)
{
    SolverSettings single = stiffStructure(false), sub = stiffStructure(true);
    for (SolverSettings* s : {&single, &sub}) s->materials[1].failureStrain = 1e-5;
    const double dtWater = 0.25 * single.h() / (c0 + approach);
    const double dtSolid = 0.25 * single.h() / (speed + approach);
    const int ratio = int(std::ceil(dtWater / dtSolid)), steps = 40;
    auto reference = run(single, dtWater / ratio, steps * ratio, 1);
    auto subCycled = run(sub, dtWater, steps, int(std::ceil(0.5 * dtWater / dtSolid)));
    ASSERT_FALSE(reference->fault());
    ASSERT_FALSE(subCycled->fault());
    const long a = brokenSprings(downloadById(*reference)), b = brokenSprings(downloadById(*subCycled));
    std::printf("broken springs: single step %ld, sub-cycled %ld\n", a, b);
    EXPECT_GT(a, 20);
    EXPECT_NEAR(double(b), double(a), 0.15 * double(a));
}
