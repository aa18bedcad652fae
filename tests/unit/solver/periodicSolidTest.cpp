// A solid across a periodic face (sphCore/minimumImage.H): its springs join
// the nearest images, so a slab periodic along x and y is laterally infinite.
// Hand-made lattices through ParticleEngine::step on the CPU backend.
#include "shearedSlab.H"
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

using namespace sph;
using namespace sph::test;

namespace
{
using Slab = ShearedSlab;
}

// A uniform in-plane shear stress sigma_xy = tau holds the slab in
// equilibrium when it is laterally infinite: its free faces z = const carry
// sigma.e_z = 0. Every particle, those next to the periodic faces too, must
// keep S = S0 and stay at rest. Cut at the faces (no period) the slab's side
// faces carry sigma.e_x = tau e_y, unload, and S changes there by a large
// fraction of tau within the same time.
TEST(PeriodicSolid, InPlaneShearOfALaterallyInfiniteSlabIsInEquilibrium)
{
    const Slab slab;
    const ParticleFields periodic = slab.run(makeHostEngine, true), cut = slab.run(makeHostEngine, false);
    double speed = 0;
    for (std::size_t i = 0; i < periodic.count(); ++i)
        speed = std::max(speed, norm(vectorAt(periodic, fieldName::velocity, i)));
    const double tau = slab.tau(), dS = slab.largestStressChange(periodic), dSCut = slab.largestStressChange(cut);
    std::printf("periodic slab: max|S - S0| %.3g tau, max|v| %.3g of tau/(rho c_s); cut at the faces: %.3g tau\n",
                dS / tau, speed / slab.velocityScale(), dSCut / tau);
    EXPECT_LT(dS, 0.01 * tau);
    EXPECT_LT(speed, 0.01 * slab.velocityScale());
    EXPECT_GT(dSCut, 0.1 * tau);  // the test sees the seam
}

// A rigid translation along a periodic axis carries the slab across the
// periodic face (solids are not wrapped; their springs take the nearest
// image whatever the positions): no stress, no density change, no spring
// breaks, the velocity kept.
TEST(PeriodicSolid, TranslationAcrossThePeriodicFaceCreatesNoStress)
{
    Slab slab;
    slab.material.failureStrain = 0.01;
    const Material& m = slab.material;
    const SolverSettings s = slab.settings(true);
    ParticleFields f = slab.initial(false);
    const double dt = solidTimeStep(s);
    const int steps = 200;
    const Vec3T<double> v0(1.5 * Slab::dp / (steps * dt), 0, 0);  // 1.5 dp to +x over the run
    for (std::size_t i = 0; i < f.count(); ++i) setVelocity(f, i, v0);
    auto engine = runSteps(s, f, dt, steps);
    ASSERT_FALSE(engine->fault());
    const ParticleFields out = downloadById(*engine);
    const double roundOff = sizeof(real) == 4 ? 1e-5 : 1e-12;
    double dv = 0, S = 0, dRho = 0, beyond = 0;
    for (std::size_t i = 0; i < out.count(); ++i)
    {
        dv = std::max(dv, norm(vectorAt(out, fieldName::velocity, i) - v0));
        S = std::max(S, frobenius(tensorAt(out, fieldName::deviatoricStress, i)));
        dRho = std::max(dRho, std::abs(double(out.get<real>(fieldName::density)[i]) - m.rho0));
        beyond = std::max(beyond, vectorAt(out, fieldName::position, i).x - Slab::nx * Slab::dp);
        EXPECT_EQ(out.get<std::int32_t>(fieldName::brokenSpringMask)[i], 0) << "particle " << i;
    }
    std::printf("translation across the face: %.2f dp beyond it, max|v-v0| %.3g, max|S| %.3g Pa, max|rho-rho0| %.3g\n",
                beyond / Slab::dp, dv, S, dRho);
    EXPECT_GT(beyond, 0.9 * Slab::dp);  // the front layer crossed the face
    EXPECT_LT(dv, roundOff * elastic(m).longitudinalWaveSpeed());
    EXPECT_LT(S, roundOff * m.E);
    EXPECT_LT(dRho, roundOff * m.rho0);
}
