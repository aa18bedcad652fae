// The stream compaction of the device fields and the health check with
// domain removal on the CUDA backend (the CPU bodies are in
// tests/applications/stabilityTest.cpp): kept order and every field, and the
// same fault and removal counts as the CPU engine.
#include "../unit/sphCore/coreParticleFields.H"
#include "solver/particleEngine.H"
#include "sphCore/cudaExec.cuh"
#include "sphCore/deviceFields.H"
#include "../unit/sphCore/compactionCheck.H"
#include <gtest/gtest.h>
#include <cstring>
#include <limits>
#include <random>

using namespace sph;

namespace
{
// fluid particles on a grid in [0, 1]^3, ids reversed; some outside the box
ParticleFields boxScene(std::size_t n)
{
    ParticleFields f = test::coreParticleFields(n);
    real* p = f.get<real>(fieldName::position);
    real* rho = f.get<real>(fieldName::density);
    real* m = f.get<real>(fieldName::mass);
    std::int8_t* kind = f.get<std::int8_t>(fieldName::kind);
    std::int64_t* id = f.get<std::int64_t>(fieldName::id);
    for (std::size_t i = 0; i < n; ++i)
    {
        p[i] = real(0.05 + 0.9 * double(i % 10) / 10);
        p[n + i] = real(0.05 + 0.9 * double((i / 10) % 10) / 10);
        // every 7th particle starts below the box
        p[2 * n + i] = i % 7 == 3 ? real(-0.1) : real(0.05 + 0.9 * double(i / 100) / double(n / 100 + 1));
        rho[i] = 1000;
        m[i] = 1;
        kind[i] = std::int8_t(i % 11 == 5 ? ParticleKind::wall : ParticleKind::fluid);
        id[i] = std::int64_t(n - 1 - i);
    }
    return f;
}

SolverSettings freeFallSettings()
{
    SolverSettings s;
    s.dp = 0.05;
    s.gravity = Vec3T<double>(0, 0, -10);
    s.domainMin = Vec3T<double>(0, 0, 0);
    s.domainMax = Vec3T<double>(1, 1, 1);
    s.fluidModel = FluidModel::freeFall;
    Material water;
    water.name = "water";
    water.isFluid = true;
    water.c0 = 10;
    s.materials.push_back(water);
    s.fluidMaterial = 0;
    return s;
}
}

TEST(GpuCompaction, randomKeepFlagsKeepOrderAndEveryField)
{
    std::mt19937 rng(20260214);
    for (std::size_t n : {1u, 1000u, 100000u})
        for (double p : {0.0, 0.5, 0.97, 1.0})
        {
            SCOPED_TRACE("n = " + std::to_string(n) + ", keep probability " + std::to_string(p));
            const ParticleFields host = test::randomFields(n, rng);
            std::bernoulli_distribution b(p);
            std::vector<std::uint32_t> keep(n);
            for (auto& k : keep) k = b(rng) ? 1u : 0u;
            test::expectCompaction<CudaExec>(host, keep);
        }
}

TEST(GpuCompaction, removalAndHealthCheckMatchTheCpu)
{
    const std::size_t n = 5000;
    ParticleFields f = boxScene(n);
    const SolverSettings s = freeFallSettings();
    auto gpu = makeCudaEngine(s, f);
    auto cpu = makeHostEngine(s, f);
    for (int k = 0; k < 3; ++k)
    {
        gpu->step(1e-3);
        cpu->step(1e-3);
    }
    EXPECT_EQ(gpu->particleCount(), cpu->particleCount());
    EXPECT_LT(gpu->particleCount(), n);
    const RemovedParticles rg = gpu->takeRemoved(), rc = cpu->takeRemoved();
    for (int k = 0; k < numParticleKinds; ++k) EXPECT_EQ(rg.byKind[k], rc.byKind[k]) << k;
    EXPECT_GT(rg.byKind[int(ParticleKind::fluid)], 0u);
    EXPECT_GT(rg.byKind[int(ParticleKind::wall)], 0u);
    EXPECT_FALSE(gpu->fault().has_value());
    EXPECT_EQ(gpu->maxSpeed(), cpu->maxSpeed());

    // a NaN density and a runaway speed: the lowest id is named on both backends
    ParticleFields bad = boxScene(n);
    bad.get<real>(fieldName::density)[n - 1 - 1234] = std::numeric_limits<real>::quiet_NaN();  // id 1234
    bad.get<real>(fieldName::velocity)[n - 1 - 987] = real(2000);                              // id 987
    const auto fg = makeCudaEngine(s, bad)->fault();
    const auto fc = makeHostEngine(s, bad)->fault();
    ASSERT_TRUE(fg.has_value());
    ASSERT_TRUE(fc.has_value());
    EXPECT_EQ(fg->id, 987);
    EXPECT_EQ(fg->field, FaultField::speed);
    EXPECT_EQ(fg->id, fc->id);
    EXPECT_EQ(fg->position.x, fc->position.x);
    EXPECT_EQ(fg->velocity.x, 2000.0);
}
