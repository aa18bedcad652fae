// Predictor-corrector of Algorithm 1.
#include "integration/predictorCorrector.H"
#include "fluidTestUtils.H"
#include <gtest/gtest.h>

using namespace sph;
using sph::test::roundOff;

// constant acceleration and density rate: one step is exact,
// x = x0 + v0 dt + a dt^2/2, v = v0 + a dt, rho = rho0 + rho_dot dt
TEST(PredictorCorrector, ExactForConstantRates)
{
    const real dt = real(0.01);
    const FluidPredictorCorrector pc{dt};
    const FluidState s0{Vec3(1, 2, 3), Vec3(real(0.5), -1, 2), 1000};
    const Vec3 a(0, 0, real(-9.81));
    const real rhoDot = 40;
    const FluidState predicted = pc.predict(s0, a, rhoDot);
    EXPECT_NEAR(predicted.position.x, 1 + 0.005 * 0.5, 10 * roundOff);
    EXPECT_NEAR(predicted.velocity.z, 2 - 0.005 * 9.81, 10 * roundOff);
    EXPECT_NEAR(predicted.density, 1000 + 0.005 * 40, 1000 * roundOff);
    const FluidState corrected = pc.correct(s0, a, rhoDot);  // rates at n+1/2 equal those at n
    const FluidState s1 = pc.finish(corrected, s0);
    EXPECT_NEAR(s1.position.x, 1 + 0.5 * 0.01, 10 * roundOff);
    EXPECT_NEAR(s1.position.y, 2 - 0.01, 10 * roundOff);
    EXPECT_NEAR(s1.position.z, 3 + 2 * 0.01 - 0.5 * 9.81 * 1e-4, 10 * roundOff);
    EXPECT_NEAR(s1.velocity.z, 2 - 9.81 * 0.01, 10 * roundOff);
    EXPECT_NEAR(s1.velocity.x, 0.5, 10 * roundOff);
    EXPECT_NEAR(s1.density, 1000 + 40 * 0.01, 1000 * roundOff);
}

TEST(PredictorCorrector, HalfStepAndExtrapolation)
{
    EXPECT_NEAR(HalfStep{real(0.2)}(real(1), real(3)), 1.3, 10 * roundOff);
    const Vec3 y = HalfStep{real(0.2)}(Vec3(1, 0, 0), Vec3(0, 10, 0));
    EXPECT_NEAR(y.y, 1.0, 10 * roundOff);
    EXPECT_EQ(y.x, real(1));
    EXPECT_EQ(FinalExtrapolation()(real(3), real(1)), real(5));
}

// harmonic oscillator a = -x: second-order accurate (error ratio 4 when halving dt)
TEST(PredictorCorrector, SecondOrderForHarmonicOscillator)
{
    auto errorAtOne = [](int steps) {
        const double dt = 1.0 / steps;
        const FluidPredictorCorrectorT<double> pc{dt};
        FluidStateT<double> s{Vec3T<double>(1, 0, 0), Vec3T<double>(0, 0, 0), 1000};
        for (int n = 0; n < steps; ++n)
        {
            const FluidStateT<double> half = pc.predict(s, s.position * -1.0, 0);
            const FluidStateT<double> corr = pc.correct(s, half.position * -1.0, 0);
            s = pc.finish(corr, s);
        }
        return std::abs(s.position.x - std::cos(1.0));
    };
    const double e1 = errorAtOne(50), e2 = errorAtOne(100);
    EXPECT_LT(e1, 1e-3);
    EXPECT_NEAR(e1 / e2, 4.0, 0.3);
}
