// The acoustic limit's sound speed (system/controlDict courantSoundSpeed,
// timeControl.H) on tests/regression/cases/loneDrop: one water particle
// (c0 = 3 m/s) dropped from 0.405 m lands on the floor at about 2.8 m/s and
// is thrown back up by the floor's generalized-wall pressure. The squeeze
// raises its density, and with it the Tait sound speed c(rho) = c0
// (rho/rho0)^3 (taitEos.H): the bounce is a stiffening spring.
//   - courantSoundSpeed local, maxCo 0.5: the step follows c(rho) through
//     the bounce; the drop's energy per unit mass g z + |v|^2/2 at 0.5 s,
//     on its way back up, is its start value within 1 % (measured,
//     2026-12-20, FP32: +0.01 %);
//   - courantSoundSpeed reference (c0, the paper's CFL), maxCo 0.5: the
//     step at the deepest squeeze is 1.72e-3 s, the local run's shortest
//     6.7e-4 s (measured), the drop comes back
//     faster than it landed, and the fluid's energy audit stops the run
//     (measured: at t = 0.45 s, step 293; after the bounce the drop's
//     energy was 13 % above its start). At maxCo 0.25 it runs (+0.6 %, 624
//     steps); local at maxCo 0.5 takes 327.
#include "regressionCase.H"
#include "caseIO/stateFile.H"
#include "sphCore/hostDevice.H"
#include "sphCore/particleFields.H"
#include "sphCore/particleKind.H"
#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

using namespace sph;
using namespace sph::regression;

namespace
{
constexpr double g = 9.81;

struct Drop
{
    double z = 0, energy = 0;  // height [m], g z + |v|^2/2 [J/kg]
};

Drop dropOf(const ParticleFields& f)
{
    const std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    const real* x = f.get<real>(fieldName::position);
    const real* v = f.get<real>(fieldName::velocity);
    const std::size_t n = f.count();
    for (std::size_t i = 0; i < n; ++i)
        if (kind[i] == std::int8_t(ParticleKind::fluid))
        {
            const double vx = v[i], vy = v[n + i], vz = v[2 * n + i];
            return {x[2 * n + i], g * x[2 * n + i] + 0.5 * (vx * vx + vy * vy + vz * vz)};
        }
    throw std::runtime_error("no water particle in the state");
}
}

TEST(LoneDrop, LocalSoundSpeedBouncesWithoutGainingEnergy)
{
    const std::string c = solvedTestCase("loneDrop", "loneDrop-local",
                                         {{"system/controlDict", "courantSoundSpeed", "local"}});
    const Drop start = dropOf(readState(c + "/0/particles.h5"));
    const Drop end = dropOf(readState(latestStatePath(c)));
    std::printf("start z %.4f m, E %.4f J/kg; at 0.5 s z %.4f m, E %.4f J/kg (%+.2f %%)\n", start.z, start.energy,
                end.z, end.energy, 100 * (end.energy / start.energy - 1));
    EXPECT_GT(end.z, 0.3);  // it bounced: on the floor it would be below 2h = 0.03 m
    EXPECT_NEAR(end.energy / start.energy, 1.0, 0.01);
    std::filesystem::remove_all(c);
}

TEST(LoneDrop, ReferenceSoundSpeedGainsEnergyInTheBounce)
{
    const std::string c = copyTestCase("loneDrop", "loneDrop-reference");
    ASSERT_EQ(runOnCase(SPH_BLOCKPARTICLES_EXE, c).exitCode, 0);
    const RunResult r = runOnCase(SPH_SPHFSIFOAM_EXE, c, "-device cpu");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("the fluid gains energy from nowhere"), std::string::npos) << r.output;
    std::filesystem::remove_all(c);
}
