// The CPU tests' bodies run on the CUDA backend (label gpu: run by bin/gpuCheck
// on the GPU machine, never in CI).
#include "sphCore/cudaExec.cuh"
#include "sphCore/hostExec.H"
#include "../unit/sphCore/neighbourSearchCheck.H"
#include "../unit/solver/freeFallCheck.H"
#include "../unit/solver/shearedSlab.H"
#include <gtest/gtest.h>
#include <cstdio>

using namespace sph;

TEST(Gpu, DeviceIsPresent)
{
    ASSERT_TRUE(CudaExec::available()) << "no CUDA device";
    std::printf("GPU: %s\n", CudaExec::description().c_str());
}

TEST(Gpu, NeighbourSearchMatchesBruteForce)
{
    const double box = 1.0, radius = 0.05;
    const ParticleFields f = test::randomParticles(20000, box, 5);
    const auto brute = test::bruteForce(f, radius);
    for (int reach : {1, 2, 3})  // cellsPerSupport
    {
        SCOPED_TRACE(reach);
        const auto grid = test::gridSearch<CudaExec>(f, box, radius, reach);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < brute.count.size(); ++i)
            if (brute.count[i] != grid.count[i] || brute.idSum[i] != grid.idSum[i]) ++mismatches;
        EXPECT_EQ(mismatches, 0u);
    }
}

TEST(Gpu, PeriodicNeighbourSearchMatchesBruteForce)
{
    // a period of 2.2 radii along y, and along all three axes
    const double box = 0.2, radius = 0.09;
    const ParticleFields f = test::randomParticles(1200, box, 13);
    for (unsigned periodic : {2u, 7u})
    {
        const auto brute = test::bruteForce(f, radius, periodic, box);
        const auto grid = test::gridSearch<CudaExec>(f, box, radius, 2, periodic);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < brute.count.size(); ++i)
            if (brute.count[i] != grid.count[i] || brute.idSum[i] != grid.idSum[i]) ++mismatches;
        EXPECT_EQ(mismatches, 0u) << "periodic mask " << periodic;
    }
}

TEST(Gpu, LeadingNeighbourSearchMatchesBruteForce)
{
    // the grid sorted with kind 1 first in each cell; bounded and periodic
    const double box = 0.3, radius = 0.05;
    const ParticleFields f = test::randomParticles(2500, box, 17, 3);
    for (unsigned periodic : {0u, 5u})
    {
        const auto brute = test::bruteForce(f, radius, periodic, box, 1);
        const auto grid = test::gridSearch<CudaExec>(f, box, radius, 2, periodic, 1);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < brute.count.size(); ++i)
            if (brute.count[i] != grid.count[i] || brute.idSum[i] != grid.idSum[i]) ++mismatches;
        EXPECT_EQ(mismatches, 0u) << "periodic mask " << periodic;
    }
}

TEST(Gpu, PeriodicFreeFallWrapsLikeTheCpu)
{
    const auto g = test::runFreeFall(makeCudaEngine, true);
    const double tol = sizeof(real) == 4 ? 2e-4 : 1e-10;
    EXPECT_GT(g.wrapped, 10u);
    EXPECT_LT(g.maxPositionError, tol);
    EXPECT_EQ(g.maxWallMotion, 0.0);
}

// the sheared slab across periodic faces (tests/unit/solver/periodicSolidTest.cpp):
// in equilibrium on the GPU too, with the CPU's stresses
TEST(Gpu, PeriodicSolidSlabHoldsItsShearLikeTheCpu)
{
    const test::ShearedSlab slab;
    const ParticleFields g = slab.run(makeCudaEngine, true), c = slab.run(makeHostEngine, true);
    double d = 0;
    for (std::size_t i = 0; i < g.count(); ++i)
        d = std::max(d, test::frobenius(test::tensorAt(g, fieldName::deviatoricStress, i) -
                                        test::tensorAt(c, fieldName::deviatoricStress, i)));
    std::printf("periodic slab: gpu max|S - S0| %.3g tau, max|S_gpu - S_cpu| %.3g tau\n",
                slab.largestStressChange(g) / slab.tau(), d / slab.tau());
    EXPECT_LT(slab.largestStressChange(g), 0.01 * slab.tau());
    EXPECT_LT(d, 1e-3 * slab.tau());
}

TEST(Gpu, FreeFallMatchesAnalyticAndCpu)
{
    const auto g = test::runFreeFall(makeCudaEngine);
    const auto c = test::runFreeFall(makeHostEngine);
    const double tol = sizeof(real) == 4 ? 2e-4 : 1e-10;
    std::printf("free fall: gpu position error %.3e velocity error %.3e; cpu %.3e %.3e\n",
                g.maxPositionError, g.maxVelocityError, c.maxPositionError, c.maxVelocityError);
    EXPECT_LT(g.maxPositionError, tol);
    EXPECT_LT(g.maxVelocityError, tol);
    EXPECT_EQ(g.maxWallMotion, 0.0);
}
